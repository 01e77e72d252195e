// The verification score and its pose refinement on a rendered mug at a known
// pose: the true pose verifies high, a perturbed start is refined back to it,
// and the global search finds the handle's side of the body.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/test/mug_fixture.h"
#include "autograsp/perception/contour/test/render_mesh.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

pc::StereoRig Rig() {
  pc::StereoRig rig;
  rig.left.K << 540, 0, 319.5, 0, 540, 239.5, 0, 0, 1;
  rig.left.width = 640;
  rig.left.height = 480;
  rig.right = rig.left;
  rig.X_LR = ag::Translation(ag::Vec3(0.06, 0, 0));  // parallel, 6 cm (Nao-like)
  return rig;
}

// Up in the left camera: the camera looks 40 deg down at the table.
ag::Vec3 UpL() {
  const double a = 40 * M_PI / 180;
  return ag::Vec3(0, -std::cos(a), -std::sin(a));
}

// The mug upright (z_O along UpL), its centre at c_L, turned by yaw about its axis.
ag::Pose TruePose(const pc::CnsObjectModel& m, const ag::Vec3& c_L, double yaw) {
  const ag::Vec3 z = UpL();
  const ag::Vec3 x = ag::Vec3::UnitX();  // perpendicular to z (UpL has no x)
  ag::Mat3 R;
  R << x, z.cross(x), z;
  R = R * ag::RotZ(yaw);
  return ag::MakePose(R, c_L - R * m.centre_O);
}

const pc::CnsObjectModel& Model() {
  static const pc::CnsObjectModel m =
      pc::CnsObjectModel::Build(pc::testing::Mug(), "handle").value();
  return m;
}

struct Pair {
  pc::CnsImage left, right;
};

Pair Images(const ag::Pose& X_LO) {
  const pc::StereoRig rig = Rig();
  Pair p;
  p.left = pc::ComputeCnsImage(pc::testing::Render(Model().full, rig.left, X_LO)).value();
  p.right =
      pc::ComputeCnsImage(pc::testing::Render(Model().full, rig.right, rig.X_LR.inverse() * X_LO))
          .value();
  return p;
}

double CentreErrorM(const ag::Pose& a, const ag::Pose& b) {
  return (a * Model().centre_O - b * Model().centre_O).norm();
}

double Verified(const Pair& p, const ag::Pose& X_LO) {
  const pc::GlobalSearchOptions o;
  return pc::VerifiedStereoScore(Model(), Rig(), p.left, p.right, X_LO, o.verify_raster,
                                 o.verify_score)
      .value();
}

// The pose moved by (du, dv) px in the left image, dz along the ray, and
// turned by angle about axis_O through the centre.
ag::Pose Perturb(const ag::Pose& X_LO, double du, double dv, double dz, const ag::Vec3& axis_O,
                 double angle) {
  const ag::Vec3& c = Model().centre_O;
  ag::Pose X = X_LO * ag::Translation(c) *
               ag::Pose(Eigen::AngleAxisd(angle, axis_O.normalized()).toRotationMatrix()) *
               ag::Translation(-c);
  const ag::Vec3 c_L = X * c;
  const ag::Vec3 moved(c_L.x() + du * c_L.z() / 540, c_L.y() + dv * c_L.z() / 540, c_L.z());
  X = ag::Translation(moved - c_L) * X;
  return ag::Translation(moved.normalized() * dz) * X;
}

}  // namespace

TEST(VerifiedStereoScore, TruePoseScoresHighAndAPoseOffScoresLower) {
  const ag::Pose X = TruePose(Model(), ag::Vec3(0.02, 0.03, 0.42), 1.2);
  const Pair p = Images(X);
  const double truth = Verified(p, X);
  EXPECT_GT(truth, 0.65);
  EXPECT_LT(Verified(p, Perturb(X, 3, -2, 0, ag::Vec3::UnitX(), 0)), truth - 0.1);
  EXPECT_LT(Verified(p, Perturb(X, 0, 0, 0, ag::Vec3::UnitX(), 4 * M_PI / 180)), truth);
}

// The CNS of image rows [v0, v1) zeroed: a flat occluder over them.
void Blank(pc::CnsImage* cns, int v0, int v1) {
  for (int v = std::max(0, v0); v < std::min(cns->height, v1); ++v) {
    for (int u = 0; u < cns->width; ++u) {
      cns->at(u, v)[0] = 0;
      cns->at(u, v)[1] = 0;
    }
  }
}

// The mug's centre row in the left image (the right one is the same: the
// rig is parallel with a horizontal baseline).
int CentreRow(const ag::Pose& X_LO) {
  const ag::Vec3 c = X_LO * Model().centre_O;
  return static_cast<int>(std::lround(540 * c.y() / c.z() + 239.5));
}

TEST(VerifiedStereoScore, HiddenFromBelowForgivesAnOccluderInFrontOnly) {
  const ag::Pose X = TruePose(Model(), ag::Vec3(0.0, 0.0, 0.42), 0.8);
  const Pair clear = Images(X);
  pc::VerifyScoreOptions plain;
  plain.drop_sectors = 0;
  pc::VerifyScoreOptions below = plain;
  below.max_hidden_below = 0.6;
  below.hidden_below_penalty = 0;
  const auto score = [&](const Pair& p, const pc::VerifyScoreOptions& o) {
    return pc::VerifiedStereoScore(Model(), Rig(), p.left, p.right, X,
                                   pc::GlobalSearchOptions{}.verify_raster, o)
        .value();
  };
  const double truth = score(clear, plain);
  ASSERT_GT(truth, 0.55);
  // Without occlusion the two agree to within what the best cut of a few
  // weak lowest points gains.
  EXPECT_GE(score(clear, below), truth);
  EXPECT_LT(score(clear, below), truth + 0.05);
  // The image below the mug's centre row blanked, as a box in front of it
  // would: the plain mean falls, the hidden-from-below score keeps most of it.
  const int row = CentreRow(X);
  Pair low = clear;
  Blank(&low.left, row + 5, 480);
  Blank(&low.right, row + 5, 480);
  const double low_plain = score(low, plain), low_below = score(low, below);
  EXPECT_LT(low_plain, truth - 0.12);  // measured 0.445 against 0.627
  EXPECT_GT(low_below, truth - 0.04);  // 0.616
  // The same share hidden from above is not what the rule forgives.
  Pair high = clear;
  Blank(&high.left, 0, row - 5);
  Blank(&high.right, 0, row - 5);
  EXPECT_LT(score(high, below), score(high, plain) + 0.05);
  EXPECT_LT(score(high, below), truth - 0.12);
  // The penalty takes the share hidden off again.
  below.hidden_below_penalty = 1;
  EXPECT_LT(score(low, below), low_below);
}

TEST(VerifyScoreOptions, ChecksItsFields) {
  EXPECT_TRUE(pc::VerifyScoreOptions{}.Check().ok());
  pc::VerifyScoreOptions o;
  o.sectors = 0;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.max_hidden_below = 0.95;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.max_hidden_below = std::nan("");
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.hidden_below_penalty = -1;
  EXPECT_NE(o.Check().message().find("hidden_below_penalty"), std::string::npos);
  pc::GlobalSearchOptions g;
  g.verify_score.max_hidden_below = 1;
  EXPECT_FALSE(g.Check().ok());
}

TEST(RefineVerifiedPose, ConvergesBackFromASmallPerturbation) {
  const ag::Pose X = TruePose(Model(), ag::Vec3(-0.03, 0.02, 0.40), 0.6);
  const Pair p = Images(X);
  const double truth = Verified(p, X);
  pc::VerifyRefineOptions o;
  o.max_evaluations = 300;
  o.initial_step_px = 1;
  o.min_step_px = 0.25;
  const pc::GlobalSearchOptions g;
  int converged = 0;
  const double offsets[4][4] = {
      {1.5, -1, 0.003, 1.5}, {-1.5, 1, -0.003, -1.5}, {1, 1.5, 0.002, 2}, {-1, -1.5, -0.002, -2}};
  for (const auto& d : offsets) {
    const ag::Pose X0 = Perturb(X, d[0], d[1], d[2], ag::Vec3(1, 1, 0), d[3] * M_PI / 180);
    auto r = pc::RefineVerifiedPose(Model(), Rig(), p.left, p.right, X0, g.verify_raster,
                                    g.verify_score, o);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_GE(r->score, r->initial_score);
    EXPECT_NEAR(r->score, Verified(p, r->X_LO), 1e-12) << "the score of the returned pose";
    EXPECT_GT(r->evaluations, 0);
    EXPECT_LE(r->evaluations, o.max_evaluations);
    const double e0 = CentreErrorM(X0, X), e1 = CentreErrorM(r->X_LO, X);
    if (e1 < 0.5 * e0 && e1 < 0.0015 && r->score > truth - 0.05) ++converged;
  }
  EXPECT_GE(converged, 3);
}

TEST(RefineVerifiedPose, OffLeavesThePoseAndChecksItsOptions) {
  const ag::Pose X = TruePose(Model(), ag::Vec3(0, 0.02, 0.45), 0);
  const Pair p = Images(X);
  const pc::GlobalSearchOptions g;
  const ag::Pose X0 = Perturb(X, 2, 0, 0, ag::Vec3::UnitX(), 0);
  auto r = pc::RefineVerifiedPose(Model(), Rig(), p.left, p.right, X0, g.verify_raster,
                                  g.verify_score, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->evaluations, 0);
  EXPECT_TRUE(r->X_LO.isApprox(X0));
  EXPECT_DOUBLE_EQ(r->score, r->initial_score);
  pc::VerifyRefineOptions o;
  o.max_evaluations = -1;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.min_step_px = 2 * o.initial_step_px;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.rounds_per_step = 0;
  EXPECT_FALSE(o.Check().ok());
  pc::GlobalSearchOptions go;
  go.yaw_verify_hypotheses = go.yaw_hypotheses + 1;
  EXPECT_FALSE(go.Check().ok());
  go = {};
  go.yaw_verify_separation_deg = -1;
  EXPECT_FALSE(go.Check().ok());
  pc::VerifyScoreOptions all_dropped;
  all_dropped.drop_sectors = all_dropped.sectors;
  EXPECT_FALSE(
      pc::RefineVerifiedPose(Model(), Rig(), p.left, p.right, X0, g.verify_raster, all_dropped, {})
          .ok());
}

// The handle beside the body (seen in profile, turned up to 30 deg towards
// or away from the cameras), on either side: the search finds the mug and
// the handle's angle. (Turned further away, the body hides the handle and
// its angle cannot be told.)
TEST(GlobalSearch, FindsTheMugAndTheHandleSide) {
  for (double yaw_deg : {0.0, 30.0, 150.0, 200.0}) {
    const ag::Pose X = TruePose(Model(), ag::Vec3(0.03, 0.04, 0.42), yaw_deg * M_PI / 180);
    const Pair p = Images(X);
    auto r = pc::GlobalSearch(Model(), Rig(), p.left, p.right, UpL());
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_LT(CentreErrorM(r->best.X_LO, X), 0.005) << "yaw " << yaw_deg;
    EXPECT_GT(r->best.score, 0.65) << "yaw " << yaw_deg;
    EXPECT_GE(r->best.score, r->best.unrefined_score - 1e-12);
    // The handle's direction in the image plane (x_O of the truth vs found).
    const double c = r->best.X_LO.linear().col(0).dot(X.linear().col(0));
    EXPECT_GT(c, std::cos(20 * M_PI / 180)) << "yaw " << yaw_deg;
  }
}

// Two grid distances only (0.25 and 0.65 m) and the mug between them: the
// bisections add hypotheses at the distances between, whose coarse response
// (of the contour at the mug's own scale) is higher.
TEST(GlobalSearch, DistanceBisectionsMatchTheScaleBetweenGridDistances) {
  const ag::Pose X = TruePose(Model(), ag::Vec3(0.01, 0.0, 0.38), 0.5);
  const Pair p = Images(X);
  pc::GlobalSearchOptions o;
  o.distance_steps = 2;
  o.distance_bisections = 0;
  auto r0 = pc::GlobalSearch(Model(), Rig(), p.left, p.right, UpL(), o);
  o.distance_bisections = 4;
  auto r4 = pc::GlobalSearch(Model(), Rig(), p.left, p.right, UpL(), o);
  ASSERT_TRUE(r0.ok()) << r0.status().ToString();
  ASSERT_TRUE(r4.ok()) << r4.status().ToString();
  EXPECT_EQ(r0->coarse_contours, 2 * r0->patches);
  // Per patch at most two local maxima (a tie), each 2 hypotheses a bisection.
  EXPECT_GT(r4->coarse_contours, r0->coarse_contours);
  EXPECT_LE(r4->coarse_contours, r0->coarse_contours + r0->patches * 2 * 2 * 4);
  const auto best_coarse = [](const pc::GlobalSearchResult& r) {
    double best = 0;
    for (const auto& c : r.candidates) best = std::max(best, c.coarse_score);
    return best;
  };
  EXPECT_GT(best_coarse(*r4), best_coarse(*r0) + 0.02);
  EXPECT_LT(CentreErrorM(r4->best.X_LO, X), 0.01);
  o.distance_bisections = 9;
  EXPECT_FALSE(o.Check().ok());
}
