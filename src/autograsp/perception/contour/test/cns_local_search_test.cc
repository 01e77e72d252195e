#include "autograsp/perception/contour/cns_local_search.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "autograsp/common/rng.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/test/mug_fixture.h"
#include "autograsp/perception/contour/test/render_mesh.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

using autograsp::perception::testing::Mug;
using autograsp::perception::testing::MugLut;
using autograsp::perception::testing::Render;

pc::CameraIntrinsics Camera() {
  pc::CameraIntrinsics c;
  c.K << 540, 0, 319.5, 0, 540, 239.5, 0, 0, 1;
  c.width = 640;
  c.height = 480;
  return c;
}

// Right camera 6 cm to the right of the left one, parallel (Nao-like head).
const ag::Pose kX_LR = ag::Translation(ag::Vec3(0.06, 0, 0));

// X_LO for a left camera at p_OC looking at target_O with image "up" towards +z_O.
ag::Pose LookAt(const ag::Vec3& p_OC, const ag::Vec3& target_O) {
  const ag::Vec3 z = (target_O - p_OC).normalized();
  const ag::Vec3 x = z.cross(ag::Vec3::UnitZ()).normalized();
  const ag::Vec3 y = z.cross(x);
  ag::Mat3 R_OC;
  R_OC << x, y, z;
  return ag::MakePose(R_OC, p_OC).inverse();
}

// The true pose: the camera 0.39 m from the mug, looking down 40 degrees.
ag::Pose TruePose() { return LookAt(ag::Vec3(-0.28, 0.10, 0.30), ag::Vec3(0, 0, 0.05)); }

struct Pair {
  pc::CnsImage left, right;
};

const Pair& Images() {
  static const Pair p = [] {
    const ag::Pose X_LO = TruePose();
    Pair q;
    q.left = pc::ComputeCnsImage(Render(Mug(), Camera(), X_LO)).value();
    q.right = pc::ComputeCnsImage(Render(Mug(), Camera(), kX_LR.inverse() * X_LO)).value();
    return q;
  }();
  return p;
}

// Rotates X_LO by `angle` about `axis` (frame O) through the mug's centre and
// shifts it by `d_L` (frame L).
ag::Pose Perturb(const ag::Pose& X_LO, const ag::Vec3& axis, double angle, const ag::Vec3& d_L) {
  const ag::Vec3 c(0.016, 0, 0.0475);
  return ag::Translation(d_L) * X_LO * ag::Translation(c) *
         ag::Pose(Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix()) *
         ag::Translation(-c);
}

double AxisErrorDeg(const ag::Pose& a, const ag::Pose& b) {
  const double c = std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

double CentreErrorM(const ag::Pose& a, const ag::Pose& b) {
  const ag::Vec3 c(0.016, 0, 0.0475);
  return (a * c - b * c).norm();
}

ag::Result<pc::LocalSearchResult> Refine(const ag::Pose& X0, const pc::LocalSearchOptions& o = {}) {
  return pc::RefinePose(Mug(), MugLut(), Camera(), Camera(), kX_LR, Images().left, Images().right,
                        X0, o);
}

}  // namespace

TEST(CnsLocalSearch, TruePoseScoresHigh) {
  auto s = pc::StereoContourScore(Mug(), MugLut(), Camera(), Camera(), kX_LR, Images().left,
                                  Images().right, TruePose());
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_GT(*s, 0.4);
}

// Starts `angle_deg` (random axis) and `offset_m` (random direction) off the truth.
int ConvergedOutOf(int tries, double angle_deg, double offset_m, const pc::LocalSearchOptions& o,
                   uint64_t seed) {
  ag::Rng rng(seed);
  int converged = 0;
  for (int i = 0; i < tries; ++i) {
    const ag::Vec3 axis(rng.Normal(), rng.Normal(), rng.Normal());
    const ag::Vec3 dir = ag::Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    const ag::Pose X0 = Perturb(TruePose(), axis, angle_deg * M_PI / 180, offset_m * dir);
    auto r = Refine(X0, o);
    if (!r.ok()) {
      ADD_FAILURE() << r.status().ToString();
      return 0;
    }
    EXPECT_GE(r->score, r->initial_score);
    EXPECT_GT(r->evaluations, 0);
    EXPECT_GT(r->rounds, 0);
    if (CentreErrorM(r->X_LO, TruePose()) < 0.003 && AxisErrorDeg(r->X_LO, TruePose()) < 3) {
      ++converged;
      EXPECT_GT(r->score, 0.8 * *pc::StereoContourScore(Mug(), MugLut(), Camera(), Camera(), kX_LR,
                                                        Images().left, Images().right, TruePose()));
    }
  }
  return converged;
}

TEST(CnsLocalSearch, ConvergesFromSmallOffsets) {
  pc::LocalSearchOptions o;
  o.raster.point_spacing_px = 2;
  o.initial_window_px = 64;
  EXPECT_GE(ConvergedOutOf(12, 8, 0.012, o, 7), 11);
}

TEST(CnsLocalSearch, ConvergesFromSmallOffsetsWithThePapersSettings) {
  // Edge midpoints only, no initial translation window: the 8x8 blocks alone
  // (+-4 px), so the start is nearer: 5 degrees and 4 mm (~6 px).
  EXPECT_GE(ConvergedOutOf(12, 5, 0.004, pc::LocalSearchOptions{}, 7), 11);
}

TEST(CnsLocalSearch, AlreadyAtTheTruthStaysThere) {
  auto r = Refine(TruePose());
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_LT(CentreErrorM(r->X_LO, TruePose()), 0.002);
  EXPECT_LT(AxisErrorDeg(r->X_LO, TruePose()), 2.0);
  EXPECT_TRUE(r->converged);
}

TEST(CnsLocalSearch, FarOffPoseDoesNotClaimAHighScore) {
  auto truth = pc::StereoContourScore(Mug(), MugLut(), Camera(), Camera(), kX_LR, Images().left,
                                      Images().right, TruePose());
  ASSERT_TRUE(truth.ok());
  // Moved 0.2 m sideways (into the empty background) and tipped over.
  const ag::Pose X0 = Perturb(TruePose(), ag::Vec3::UnitX(), M_PI / 2, ag::Vec3(0.2, 0.05, 0));
  auto r = Refine(X0);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_LT(r->score, 0.5 * *truth);
  EXPECT_GT(CentreErrorM(r->X_LO, TruePose()), 0.05);
}

TEST(CnsLocalSearch, RejectsBadOptionsAndInputs) {
  pc::LocalSearchOptions o;
  EXPECT_TRUE(o.Check().ok());
  o.max_rounds = 0;
  EXPECT_EQ(o.Check().code(), ag::StatusCode::kInvalidInput);
  o = {};
  o.target_step_px = 0;
  EXPECT_FALSE(o.Check().ok());
  o.target_step_px = std::nan("");
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.min_step_fraction = 1.5;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.raster.skip_outside_image = false;
  EXPECT_FALSE(o.Check().ok());
  o.raster.skip_outside_image = true;
  o.raster.point_spacing_px = -1;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.max_rounds = 0;
  EXPECT_EQ(Refine(TruePose(), o).status().code(), ag::StatusCode::kInvalidInput);

  pc::CameraIntrinsics small = Camera();
  small.width = 320;
  EXPECT_FALSE(pc::RefinePose(Mug(), MugLut(), small, Camera(), kX_LR, Images().left,
                              Images().right, TruePose())
                   .ok());
  ag::Pose behind = TruePose();
  behind.translation().z() = -1;
  EXPECT_FALSE(Refine(behind).ok());
  ag::Pose nan_pose = TruePose();
  nan_pose.translation().x() = std::nan("");
  EXPECT_FALSE(Refine(nan_pose).ok());
  auto cube = pc::BuildTriangleMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                    {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, {}, {});
  ASSERT_TRUE(cube.ok()) << cube.status().ToString();
  EXPECT_FALSE(pc::RefinePose(cube.value(), MugLut(), Camera(), Camera(), kX_LR, Images().left,
                              Images().right, TruePose())
                   .ok())
      << "LUT of another mesh";
}
