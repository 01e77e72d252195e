// The rasterizer's AVX2 kernels against their scalar forms
// (mesh_contour_internal.h), on the mug's faces and on random edge batches
// of every length mod 4, with and without spacing, distortion, angles and
// image clipping, including edges nearer than the minimum depth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_contour_internal.h"
#include "autograsp/perception/contour/test/mug_fixture.h"

namespace pc = autograsp::perception;
namespace in = autograsp::perception::internal;

namespace {

TEST(MeshContourKernels, FacingAvx2EqualsScalar) {
  if (!pc::CnsHaveAvx2()) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar kernel runs";
  const pc::FacePlanes& planes = pc::testing::MugLut().face_planes();
  const size_t n = planes.offset.size();
  ASSERT_EQ(n % 4, 0u) << "the mug's face count; the tail is tested below";
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    const double p[3] = {u(rng), u(rng), 0.05 + u(rng)};
    std::vector<uint8_t> a(n + 8, 7), b(n + 8, 7);
    in::FacingScalar(planes, p, a.data());
    in::FacingAvx2(planes, p, b.data());
    ASSERT_EQ(a, b) << "camera " << k;
    int front = 0;
    for (size_t t = 0; t < n; ++t) front += a[t];
    EXPECT_GT(front, 0);
    EXPECT_LT(front, static_cast<int>(n));
    EXPECT_EQ(a[n], 7) << "nothing written past the faces";
  }
  // A face count that is not a multiple of 4.
  pc::FacePlanes five = planes;
  for (auto* v : {&five.nx, &five.ny, &five.nz, &five.offset}) v->resize(5);
  const double p[3] = {0.3, -0.2, 0.4};
  std::vector<uint8_t> a(5), b(5);
  in::FacingScalar(five, p, a.data());
  in::FacingAvx2(five, p, b.data());
  EXPECT_EQ(a, b);
}

void ExpectSamePoints(const std::vector<pc::MeshContourPoint>& a,
                      const std::vector<pc::MeshContourPoint>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    // Bit-identical in the default build; 1e-9 allows for FMA contraction.
    EXPECT_NEAR(a[i].px.x(), b[i].px.x(), 1e-9) << what << " point " << i;
    EXPECT_NEAR(a[i].px.y(), b[i].px.y(), 1e-9) << what << " point " << i;
    EXPECT_NEAR(a[i].normal_angle_rad, b[i].normal_angle_rad, 1e-9) << what << " point " << i;
    EXPECT_NEAR(a[i].normal.x(), b[i].normal.x(), 1e-9) << what << " point " << i;
    EXPECT_NEAR(a[i].normal.y(), b[i].normal.y(), 1e-9) << what << " point " << i;
    EXPECT_NEAR(a[i].inv_depth_per_m, b[i].inv_depth_per_m, 1e-9) << what << " point " << i;
  }
}

TEST(MeshContourKernels, EmitAvx2EqualsScalar) {
  if (!pc::CnsHaveAvx2()) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar kernel runs";
  const pc::TriangleMesh& mug = pc::testing::Mug();
  const int nv = static_cast<int>(mug.vertices.size());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> vertex(0, nv - 1), bit(0, 1);
  int points = 0, near_skipped = 0;
  for (int k = 0; k < 400; ++k) {
    // A camera 0.05-0.6 m from the mug (some vertices nearer than min_depth_m)
    // looking at it with a random roll.
    const Eigen::Vector3d target(0.01, 0, 0.05);
    const Eigen::Vector3d p_OC =
        target + Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * (0.05 + 0.55 * (k % 8) / 7);
    const Eigen::Vector3d z = (target - p_OC).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    Eigen::Matrix3d R_OC;
    R_OC << x, z.cross(x), z;
    const Eigen::Matrix3d R_CO = R_OC.transpose();
    const Eigen::Vector3d p_CO = -(R_CO * p_OC);
    in::ContourKernelParams p;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) p.R[3 * i + j] = R_CO(i, j);
      p.t[i] = p_CO[i];
    }
    p.fx = 500 + 20 * u(rng);
    p.fy = 480 + 20 * u(rng);
    p.skew = (k % 3 == 0) ? 0.5 * u(rng) : 0.0;
    p.cx = 320 + 5 * u(rng);
    p.cy = 240 + 5 * u(rng);
    p.distort = k % 5 == 0;
    for (double& d : p.dist) d = 0.05 * u(rng);
    p.min_depth_m = 0.04;
    // The image, or the image widened by 640 px (skip_outside_image false).
    const bool skip = bit(rng);
    p.bounded = true;
    p.u_min = skip ? 0 : -640;
    p.v_min = skip ? 0 : -640;
    p.u_max = skip ? 640 : 1280;
    p.v_max = skip ? 480 : 1120;
    p.normal_angles = bit(rng);
    p.spacing_px = (k % 4 == 0) ? 0.0 : (k % 4) * 1.5;
    const size_t n = 1 + k % 67;  // every length mod 4
    std::vector<int32_t> va(n), vb(n);
    std::vector<uint8_t> want(n);
    for (size_t i = 0; i < n; ++i) {
      va[i] = vertex(rng);
      vb[i] = (i % 3 == 0) ? (va[i] + 1) % nv : vertex(rng);  // short and long edges
      want[i] = static_cast<uint8_t>(bit(rng));
    }
    const in::SelectedEdges edges{va.data(), vb.data(), want.data(), n};
    std::vector<pc::MeshContourPoint> a(3), b(3);  // appends after existing points
    in::EmitContourPointsScalar(p, mug.vertices[0].data(), edges, &a);
    in::EmitContourPointsAvx2(p, mug.vertices[0].data(), edges, &b);
    ExpectSamePoints(a, b, "case " + std::to_string(k));
    points += static_cast<int>(a.size()) - 3;
    if (p.spacing_px == 0 && !skip && a.size() - 3 < n) ++near_skipped;
  }
  EXPECT_GT(points, 2000);
  EXPECT_GT(near_skipped, 0) << "some edges must be nearer than min_depth_m";
}

TEST(MeshContourKernels, DecisionTableFollowsTheContourRule) {
  const auto& table = in::ContourDecisionTable();
  for (int i = 0; i < 256; ++i) {
    const bool boundary = i & pc::EdgeRecord::kBoundary;
    const bool differ = i & pc::EdgeRecord::kLabelsDiffer;
    const bool f0 = (i >> in::kFacing0Shift) & 1, f1 = (i >> in::kFacing1Shift) & 1;
    const bool label_edges = (i >> in::kLabelEdgesShift) & 1;
    const bool contour = boundary || f0 != f1 || (label_edges && f0 && differ);
    EXPECT_EQ((table[i] & 1) != 0, contour) << "index " << i;
  }
  // A silhouette edge whose face 0 is the front one, running v[0] -> v[1]:
  // the reference face is face 0, on the negative side of m = a x b, so the
  // normal points to the positive side (away from the object).
  const int silhouette = pc::EdgeRecord::kForward0 | (1 << in::kFacing0Shift);
  EXPECT_EQ(table[silhouette], 1 | 2);
  // Its mirror (face 0 runs v[1] -> v[0]): the other side.
  EXPECT_EQ(table[1 << in::kFacing0Shift], 1);
  // A label edge (both faces front, face 1's label larger): the normal
  // points towards face 1, which lies on the positive side of m if it runs
  // v[1] -> v[0] (forward1 unset), else on the negative side.
  const int label = pc::EdgeRecord::kLabelsDiffer | pc::EdgeRecord::kLabel1Larger |
                    (1 << in::kFacing0Shift) | (1 << in::kFacing1Shift) |
                    (1 << in::kLabelEdgesShift);
  EXPECT_EQ(table[label], 1 | 2);
  EXPECT_EQ(table[label | pc::EdgeRecord::kForward1], 1);
  EXPECT_EQ(table[label & ~(1 << in::kLabelEdgesShift)] & 1, 0) << "label edges off";
  // A boundary edge is always in the contour; its only face is the reference.
  EXPECT_EQ(table[pc::EdgeRecord::kBoundary | pc::EdgeRecord::kForward0], 1);
  EXPECT_EQ(table[pc::EdgeRecord::kBoundary | pc::EdgeRecord::kForward0 | (1 << in::kFacing0Shift)],
            1 | 2);
}

}  // namespace
