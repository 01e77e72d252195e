#include "autograsp/perception/contour/mesh_contour.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <set>

#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/perception/contour/test/mug_fixture.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

pc::CameraIntrinsics Camera() { return pc::testing::Camera640x480(); }

// X_CO for a camera at p_OC looking at target_O, image "up" (-y_C) towards up_O.
ag::Pose LookAt(const Eigen::Vector3d& p_OC, const Eigen::Vector3d& target_O,
                const Eigen::Vector3d& up_O) {
  const Eigen::Vector3d z = (target_O - p_OC).normalized();
  const Eigen::Vector3d x = z.cross(up_O).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R_OC;
  R_OC << x, y, z;
  return ag::MakePose(R_OC, p_OC).inverse();
}

// An axis-aligned cube of side `s` centred at the origin, one label.
pc::TriangleMesh Cube(double s) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {
    v.emplace_back((i & 1 ? 0.5 : -0.5) * s, (i & 2 ? 0.5 : -0.5) * s, (i & 4 ? 0.5 : -0.5) * s);
  }
  // Quads CCW from outside: -x, +x, -y, +y, -z, +z.
  const int q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::array<int32_t, 3>> t;
  for (const auto& f : q) {
    t.push_back({f[0], f[1], f[2]});
    t.push_back({f[0], f[2], f[3]});
  }
  auto m = pc::BuildTriangleMesh(v, t, {}, {}, "cube");
  if (!m.ok()) throw std::runtime_error(m.status().ToString());
  return m.value();
}

using autograsp::perception::testing::Mug;
using autograsp::perception::testing::MugLut;

double AngleDiff(double a, double b) { return std::abs(ag::WrapAngle(a - b)); }

TEST(MeshContour, CubeFaceOnIsASquareWithOutwardNormals) {
  const pc::TriangleMesh cube = Cube(0.1);
  const auto lut = pc::EdgeLut::Build(cube).value();
  const ag::Pose X_CO = LookAt({0, 0, 0.5}, {0, 0, 0}, {0, 1, 0});
  // The +z face at depth 0.45 m: half side 500 px * 0.05 / 0.45.
  const double half = 500 * 0.05 / 0.45;
  auto r = pc::RasterizeContour(cube, lut, Camera(), X_CO);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 4u);  // one midpoint per silhouette edge of the +z face
  for (const auto& p : r.value()) {
    const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
    EXPECT_NEAR(d.norm(), half, 1e-9);  // edge midpoints
    EXPECT_LT(std::min(std::abs(d.x()), std::abs(d.y())), 1e-9);
    EXPECT_LT(AngleDiff(p.normal_angle_rad, std::atan2(d.y(), d.x())), 1e-6) << "outward";
  }
  // Points every <= 5 px: 23 per edge, all on the square's border.
  pc::RasterOptions dense;
  dense.point_spacing_px = 5;
  auto rd = pc::RasterizeContour(cube, lut, Camera(), X_CO, dense);
  ASSERT_TRUE(rd.ok());
  ASSERT_EQ(rd->size(), 4u * 23u);
  for (const auto& p : rd.value()) {
    const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
    EXPECT_NEAR(std::max(std::abs(d.x()), std::abs(d.y())), half, 1e-9);
    EXPECT_LE(std::min(std::abs(d.x()), std::abs(d.y())), half + 1e-9);
    const double outward = std::abs(d.x()) > std::abs(d.y()) ? (d.x() > 0 ? 0 : M_PI)
                                                             : (d.y() > 0 ? M_PI / 2 : -M_PI / 2);
    EXPECT_LT(AngleDiff(p.normal_angle_rad, outward), 1e-6);
  }
  // Brute force agrees.
  auto bf = pc::RasterizeContourBruteForce(cube, Camera(), X_CO, dense);
  ASSERT_TRUE(bf.ok());
  EXPECT_EQ(bf->size(), rd->size());
}

TEST(MeshContour, NormalAnglesFollowTheCameraRoll) {
  // The face-on cube with the camera rolled by phi: edge normals at phi + k pi/2
  // (to the accuracy of the polynomial atan2, 1e-7 rad), for all octants.
  const pc::TriangleMesh cube = Cube(0.1);
  const auto lut = pc::EdgeLut::Build(cube).value();
  for (int i = 0; i < 360; ++i) {
    const double phi = -M_PI + (i + 0.37) * (2 * M_PI / 360);
    const ag::Pose X_CO = LookAt({0, 0, 0.5}, {0, 0, 0}, {-std::sin(phi), std::cos(phi), 0});
    auto r = pc::RasterizeContour(cube, lut, Camera(), X_CO);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->size(), 4u);
    for (const auto& p : r.value()) {
      const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
      EXPECT_LT(AngleDiff(p.normal_angle_rad, std::atan2(d.y(), d.x())), 2e-7) << "phi " << phi;
      EXPECT_LE(std::abs(p.normal_angle_rad), M_PI);
    }
  }
}

TEST(MeshContour, BoundaryEdgesOfAnOpenSquareFromBothSides) {
  // One open square (two triangles, normal +z): its 4 boundary edges are
  // always contour edges, normals pointing away from the square, seen from
  // the front or from behind; the diagonal never is.
  auto sq = pc::ParseObjMesh(
      "v -0.05 -0.05 0\nv 0.05 -0.05 0\nv 0.05 0.05 0\nv -0.05 0.05 0\nf 1 2 3 4\n", "square.obj");
  ASSERT_TRUE(sq.ok());
  const auto lut = pc::EdgeLut::Build(sq.value()).value();
  for (double z : {0.5, -0.5}) {
    const ag::Pose X_CO = LookAt({0, 0, z}, {0, 0, 0}, {0, 1, 0});
    auto r = pc::RasterizeContour(sq.value(), lut, Camera(), X_CO);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->size(), 4u) << "z " << z;
    for (const auto& p : r.value()) {
      const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
      EXPECT_NEAR(d.norm(), 500 * 0.05 / 0.5, 1e-9);
      EXPECT_LT(AngleDiff(p.normal_angle_rad, std::atan2(d.y(), d.x())), 1e-6) << "z " << z;
    }
  }
}

TEST(MeshContour, CubeFromACornerIsAHexagon) {
  const pc::TriangleMesh cube = Cube(0.1);
  const auto lut = pc::EdgeLut::Build(cube).value();
  const Eigen::Vector3d p_OC(0.3, 0.35, 0.4);
  const auto edges = pc::FindContourEdges(cube, &lut, p_OC);
  ASSERT_EQ(edges.size(), 6u);
  // The hexagon: the cube edges touching neither the nearest corner (+,+,+ = 7)
  // nor the farthest (-,-,- = 0).
  for (int32_t i : edges) {
    const auto& e = cube.edges[i];
    EXPECT_NE(e.v[0], 0);
    EXPECT_NE(e.v[1], 7);
    const int diff = e.v[0] ^ e.v[1];
    EXPECT_TRUE(diff == 1 || diff == 2 || diff == 4) << "not a cube edge (a face diagonal)";
  }
  const ag::Pose X_CO = LookAt(p_OC, {0, 0, 0}, {0, 0, 1});
  auto r = pc::RasterizeContour(cube, lut, Camera(), X_CO);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 6u);
  const Eigen::Vector2d centre(320, 240);  // the cube centre is on the optical axis
  for (const auto& p : r.value()) {
    const Eigen::Vector2d n(std::cos(p.normal_angle_rad), std::sin(p.normal_angle_rad));
    EXPECT_GT(n.dot((p.px - centre).normalized()), 0.5) << "normal must point outward";
  }
}

TEST(MeshContour, LutEqualsBruteForceForRandomMugPoses) {
  const pc::TriangleMesh& mug = Mug();
  const pc::EdgeLut& lut = MugLut();
  EXPECT_LT(lut.mean_candidates(), 0.5 * mug.edges.size()) << "the table must prune";
  pc::EdgeLutOptions coarse_options;
  coarse_options.cells_per_face = 3;
  coarse_options.distance_bins = 1;
  coarse_options.min_camera_distance_m = 0.3;
  const auto coarse = pc::EdgeLut::Build(mug, coarse_options).value();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1), dist(0.1, 1.5);
  pc::RasterOptions all;
  all.skip_outside_image = false;
  int nonempty = 0, near_fallback = 0;
  for (int k = 0; k < 200; ++k) {
    Eigen::Vector3d dir(u(rng), u(rng), u(rng)), up(u(rng), u(rng), u(rng));
    while (dir.norm() < 0.1) dir = {u(rng), u(rng), u(rng)};
    const Eigen::Vector3d target =
        Eigen::Vector3d(0.01, 0, 0.05) + 0.03 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p_OC = target + dir.normalized() * dist(rng);
    if (p_OC.norm() < 0.15) ++near_fallback;
    const ag::Pose X_CO = LookAt(p_OC, target, up);
    const auto brute = pc::FindContourEdges(mug, nullptr, p_OC);
    ASSERT_EQ(pc::FindContourEdges(mug, &lut, p_OC), brute) << "pose " << k;
    ASSERT_EQ(pc::FindContourEdges(mug, &coarse, p_OC), brute) << "pose " << k;
    for (const auto& opt : {pc::RasterOptions{}, all}) {
      auto a = pc::RasterizeContour(mug, lut, Camera(), X_CO, opt);
      auto b = pc::RasterizeContourBruteForce(mug, Camera(), X_CO, opt);
      ASSERT_TRUE(a.ok() && b.ok());
      ASSERT_EQ(a->size(), b->size()) << "pose " << k;
      for (size_t i = 0; i < a->size(); ++i) {
        ASSERT_EQ((*a)[i].px, (*b)[i].px);
        ASSERT_EQ((*a)[i].normal_angle_rad, (*b)[i].normal_angle_rad);
      }
      if (!a->empty()) ++nonempty;
    }
  }
  EXPECT_GT(nonempty, 200);     // most poses see the mug
  EXPECT_GT(near_fallback, 0);  // some cameras nearer than the table covers
  // Many more camera positions, edge sets only, including cell and bin borders.
  for (int k = 0; k < 20000; ++k) {
    Eigen::Vector3d p_OC(u(rng), u(rng), u(rng));
    if (k % 4 == 0) p_OC.x() = p_OC.y();  // cube-map cell borders (diagonals)
    p_OC = p_OC.normalized() * (k % 2 == 0 ? dist(rng) : 0.15 * 4.0 / (1 + k % 4));
    ASSERT_EQ(pc::FindContourEdges(mug, &lut, p_OC), pc::FindContourEdges(mug, nullptr, p_OC))
        << "p_OC " << p_OC.transpose();
  }
}

// Indices of mug edges between the rim and the body's outer (out = true) or inner wall.
std::set<int32_t> RimEdges(const pc::TriangleMesh& m, bool outer) {
  const int rim = m.LabelIndex("rim");
  std::set<int32_t> s;
  for (size_t i = 0; i < m.edges.size(); ++i) {
    const auto& e = m.edges[i];
    if ((m.labels[e.face[0]] == rim) == (m.labels[e.face[1]] == rim)) continue;
    const double r = m.vertices[e.v[0]].head<2>().norm();
    if ((r > 0.038) == outer) s.insert(static_cast<int32_t>(i));
  }
  return s;
}

TEST(MeshContour, MugRimFromAboveIsInTheContour) {
  const pc::TriangleMesh& mug = Mug();
  const std::set<int32_t> outer = RimEdges(mug, true), inner = RimEdges(mug, false);
  ASSERT_EQ(outer.size(), 64u);
  ASSERT_EQ(inner.size(), 64u);
  const Eigen::Vector3d p_OC(0, 0, 0.5);
  const auto with = pc::FindContourEdges(mug, &MugLut(), p_OC, true);
  const auto without = pc::FindContourEdges(mug, &MugLut(), p_OC, false);
  const std::set<int32_t> w(with.begin(), with.end()), wo(without.begin(), without.end());
  for (int32_t e : outer) EXPECT_TRUE(w.count(e) && wo.count(e)) << "outer rim: silhouette";
  for (int32_t e : inner) {
    EXPECT_TRUE(w.count(e)) << "inner rim: a label edge (rim vs front-facing inner wall)";
    EXPECT_FALSE(wo.count(e)) << "inner rim is not a silhouette from straight above";
  }
  // In the image: circles of the chord-midpoint radii at depth 0.5 - 0.095 m.
  const ag::Pose X_CO = LookAt(p_OC, {0, 0, 0}, {1, 0, 0});
  auto r = pc::RasterizeContour(mug, MugLut(), Camera(), X_CO);
  ASSERT_TRUE(r.ok());
  const double c = std::cos(M_PI / 64), depth = 0.5 - 0.095;
  const double r_out = 500 * 0.040 * c / depth, r_in = 500 * 0.036 * c / depth;
  int n_out = 0, n_in = 0;
  for (const auto& p : r.value()) {
    const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
    // OBJ coordinates have 6 decimals (1e-6 m: ~1e-3 px, ~3e-4 rad on 3.9 mm edges).
    if (std::abs(d.norm() - r_out) < 0.01) {
      ++n_out;
      EXPECT_LT(AngleDiff(p.normal_angle_rad, std::atan2(d.y(), d.x())), 2e-3) << "outward";
    }
    if (std::abs(d.norm() - r_in) < 0.01) {
      ++n_in;
      // A label edge: towards the face of the larger label, the rim (body 0 < rim 1).
      EXPECT_LT(AngleDiff(p.normal_angle_rad, std::atan2(d.y(), d.x())), 2e-3);
    }
  }
  EXPECT_EQ(n_out, 64);
  EXPECT_EQ(n_in, 64);
}

TEST(MeshContour, MugFromTheSideShowsTheBodySilhouette) {
  const pc::TriangleMesh& mug = Mug();
  const double D = 0.5, R = 0.04;
  const ag::Pose X_CO = LookAt({-D, 0, 0.0475}, {0, 0, 0.0475}, {0, 0, 1});
  auto r = pc::RasterizeContour(mug, MugLut(), Camera(), X_CO);
  ASSERT_TRUE(r.ok());
  // Tangent lines of a cylinder from distance D: |u - cx| = f R / sqrt(D^2 - R^2).
  const double du = 500 * R / std::sqrt(D * D - R * R);
  int left = 0, right = 0;
  for (const auto& p : r.value()) {
    const double d = p.px.x() - 320;
    // Midpoints of the vertical wall edges (z = 0.012 ... 0.083 m, |v - cy| <= 39 px),
    // not of the rim and bottom ellipses (|v - cy| ~ 51 px).
    if (std::abs(std::abs(d) - du) > 0.5 || std::abs(p.px.y() - 240) > 45) continue;
    if (d > 0) {
      ++right;
      EXPECT_LT(AngleDiff(p.normal_angle_rad, 0), 0.05);
    } else {
      ++left;
      EXPECT_LT(AngleDiff(p.normal_angle_rad, M_PI), 0.05);
    }
  }
  EXPECT_GE(left, 4);  // four wall segments along the height
  EXPECT_GE(right, 4);
}

TEST(MeshContour, SkipsPointsOutsideTheImageAndChecksInputs) {
  const pc::TriangleMesh cube = Cube(0.1);
  const auto lut = pc::EdgeLut::Build(cube).value();
  // Shift the cube so its square straddles the left image border (u = 0).
  const ag::Pose X_CO = ag::Translation({-0.288, 0, 0}) * LookAt({0, 0, 0.5}, {0, 0, 0}, {0, 1, 0});
  pc::RasterOptions dense;
  dense.point_spacing_px = 5;
  auto in = pc::RasterizeContour(cube, lut, Camera(), X_CO, dense);
  dense.skip_outside_image = false;
  auto all = pc::RasterizeContour(cube, lut, Camera(), X_CO, dense);
  ASSERT_TRUE(in.ok() && all.ok());
  EXPECT_LT(in->size(), all->size());
  EXPECT_GT(in->size(), 0u);
  for (const auto& p : in.value()) EXPECT_GE(p.px.x(), 0);

  pc::RasterOptions bad;
  bad.point_spacing_px = -1;
  EXPECT_EQ(pc::RasterizeContour(cube, lut, Camera(), X_CO, bad).status().code(),
            ag::StatusCode::kInvalidInput);
  pc::CameraIntrinsics no_size = Camera();
  no_size.width = 0;
  EXPECT_FALSE(pc::RasterizeContour(cube, lut, no_size, X_CO).ok());
  EXPECT_FALSE(pc::RasterizeContour(Mug(), lut, Camera(), X_CO).ok()) << "LUT of another mesh";
  pc::EdgeLutOptions lo;
  lo.cells_per_face = 0;
  EXPECT_FALSE(pc::EdgeLut::Build(cube, lo).ok());
  EXPECT_THROW(pc::FindContourEdges(Mug(), &lut, {0, 0, 1}), std::invalid_argument);
}

TEST(MeshContour, DistortionMovesPointsAsTheModelSays) {
  const pc::TriangleMesh cube = Cube(0.1);
  const auto lut = pc::EdgeLut::Build(cube).value();
  const ag::Pose X_CO = LookAt({0, 0, 0.5}, {0, 0, 0}, {0, 1, 0});
  pc::CameraIntrinsics cam = Camera();
  pc::RasterOptions opt;
  opt.apply_distortion = true;
  auto ideal = pc::RasterizeContour(cube, lut, cam, X_CO, opt);
  cam.dist[0] = 0.2;  // k1: radial, r_d = r (1 + k1 r^2)
  auto barrel = pc::RasterizeContour(cube, lut, cam, X_CO, opt);
  ASSERT_TRUE(ideal.ok() && barrel.ok());
  ASSERT_EQ(ideal->size(), 4u);
  ASSERT_EQ(barrel->size(), 4u);
  // Endpoints (corners, normalized radius^2 = 2 (0.05/0.45)^2) move by 1 + k1 r^2.
  const double x = 0.05 / 0.45, s = 1 + 0.2 * 2 * x * x;
  for (const auto& p : barrel.value()) {
    const Eigen::Vector2d d = p.px - Eigen::Vector2d(320, 240);
    EXPECT_NEAR(d.norm(), 500 * x * s, 1e-9);
  }
}

TEST(MeshContour, AnEdgeProjectingFarOutsideCostsOnlyItsVisiblePoints) {
  // One triangle in the camera frame; C just beyond min_depth_m (1 mm) and
  // 10 m to the side: edges AC and BC project ~5e6 px long.
  auto tri = pc::BuildTriangleMesh({{0, 0, 0.5}, {0.05, 0, 0.5}, {10, 0.2, 0.00105}}, {{0, 1, 2}},
                                   {}, {}, "triangle");
  ASSERT_TRUE(tri.ok()) << tri.status().ToString();
  const ag::Pose X_CO = ag::Pose::Identity();
  pc::RasterOptions o;
  o.point_spacing_px = 2;
  auto in = pc::RasterizeContourBruteForce(*tri, Camera(), X_CO, o);
  ASSERT_TRUE(in.ok()) << in.status().ToString();
  // The points the unclipped rule gives: every (k + 1/2) / count of every
  // edge, kept if inside the image.
  const auto project = [](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(500 * p.x() / p.z() + 320, 500 * p.y() / p.z() + 240);
  };
  size_t expected = 0;
  for (const auto& e : tri->edges) {
    const Eigen::Vector2d a = project(tri->vertices[e.v[0]]), b = project(tri->vertices[e.v[1]]);
    const double count = std::max(1.0, std::ceil((b - a).norm() / 2));
    for (double k = 0; k < count; ++k) {
      const Eigen::Vector2d q = a + (b - a) * ((k + 0.5) / count);
      expected += (q.x() >= 0 && q.y() >= 0 && q.x() < 640 && q.y() < 480) ? 1 : 0;
    }
  }
  EXPECT_EQ(in->size(), expected);
  EXPECT_GT(expected, 100u);
  for (const auto& p : *in) EXPECT_TRUE(p.px.x() >= 0 && p.px.x() < 640) << p.px.x();
  // Kept outside the image: only within 640 px of it, not millions of points.
  o.skip_outside_image = false;
  auto all = pc::RasterizeContourBruteForce(*tri, Camera(), X_CO, o);
  ASSERT_TRUE(all.ok());
  EXPECT_GT(all->size(), in->size());
  EXPECT_LT(all->size(), 3000u);
  for (const auto& p : *all) {
    EXPECT_TRUE(p.px.x() >= -640 && p.px.x() < 1280 && p.px.y() >= -640 && p.px.y() < 1120);
  }
  // Spacing, skipping and hidden-line removal need an image size.
  pc::CameraIntrinsics no_size = Camera();
  no_size.width = 0;
  EXPECT_FALSE(pc::RasterizeContourBruteForce(*tri, no_size, X_CO, o).ok());
  o.point_spacing_px = 0;
  EXPECT_TRUE(pc::RasterizeContourBruteForce(*tri, no_size, X_CO, o).ok()) << "midpoints need none";
  o.remove_hidden = true;
  EXPECT_FALSE(pc::RasterizeContourBruteForce(*tri, no_size, X_CO, o).ok());
}

}  // namespace
