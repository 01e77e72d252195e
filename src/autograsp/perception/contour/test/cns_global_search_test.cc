// Pieces of the global search with known answers: label selection, the
// half-resolution CNS, z-buffer hidden-line removal, option checks. The search
// on rendered scenes is tested in eval/test/mug_detect_test.cc.
#include "autograsp/perception/contour/cns_global_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_tracker.h"
#include "autograsp/perception/contour/mesh_contour.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/perception/contour/test/mug_fixture.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

// Adds an axis-aligned box (half sizes h, centre c, CCW from outside) with `label`.
void AddBox(const Eigen::Vector3d& c, const Eigen::Vector3d& h, int label,
            std::vector<Eigen::Vector3d>* v, std::vector<std::array<int32_t, 3>>* t,
            std::vector<int32_t>* labels) {
  const int base = static_cast<int>(v->size());
  for (int i = 0; i < 8; ++i) {
    v->push_back(c + Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(),
                                     i & 4 ? h.z() : -h.z()));
  }
  const int q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : q) {
    t->push_back({base + f[0], base + f[1], base + f[2]});
    t->push_back({base + f[0], base + f[2], base + f[3]});
    labels->push_back(label);
    labels->push_back(label);
  }
}

// Two boxes: "front" (label 0) at z = -0.05 hides the middle of a wider
// "back" box (label 1) at z = +0.05 from a camera on the -z axis.
pc::TriangleMesh TwoBoxes() {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int32_t, 3>> t;
  std::vector<int32_t> labels;
  AddBox({0, 0, -0.05}, {0.02, 0.02, 0.01}, 0, &v, &t, &labels);
  AddBox({0, 0, 0.05}, {0.06, 0.01, 0.01}, 1, &v, &t, &labels);
  auto m = pc::BuildTriangleMesh(v, t, labels, {"front", "back"}, "two boxes");
  if (!m.ok()) throw std::runtime_error(m.status().ToString());
  return m.value();
}

pc::CameraIntrinsics Camera() { return pc::testing::Camera640x480(); }

// The camera 0.5 m in front of the boxes (on -z, looking along +z): X_CO.
ag::Pose Front() { return ag::Translation(ag::Vec3(0, 0, 0.5)); }

TEST(MeshLabels, WithoutAndOnlySplitTheTriangles) {
  const pc::TriangleMesh m = TwoBoxes();
  auto front = pc::MeshWithOnlyLabel(m, "front");
  auto rest = pc::MeshWithoutLabel(m, "front");
  ASSERT_TRUE(front.ok()) << front.status().ToString();
  ASSERT_TRUE(rest.ok()) << rest.status().ToString();
  EXPECT_EQ(front->triangles.size(), 12u);
  EXPECT_EQ(rest->triangles.size(), 12u);
  EXPECT_EQ(front->vertices.size(), 8u);  // unused vertices dropped
  EXPECT_EQ(rest->label_names, m.label_names);
  for (const auto& p : rest->vertices) EXPECT_GT(p.z(), 0.0);
  EXPECT_EQ(pc::MeshWithoutLabel(m, "handle").status().code(), ag::StatusCode::kNotFound);
  auto only = pc::MeshWithOnlyLabel(*front, "front");
  ASSERT_TRUE(only.ok());
  EXPECT_EQ(pc::MeshWithoutLabel(*front, "front").status().code(), ag::StatusCode::kInvalidInput);
}

TEST(HalveCnsImage, AveragesTwoByTwoBlocksAndKeepsBordersZero) {
  pc::CnsImage cns;
  cns.width = 8;
  cns.height = 6;
  cns.stride = 2 * (cns.width + 2 * pc::CnsImage::kPad);
  cns.data.assign(static_cast<size_t>(cns.height + 2 * pc::CnsImage::kPad) * cns.stride, 0);
  for (int v = 0; v < cns.height; ++v) {
    for (int u = 0; u < cns.width; ++u) {
      cns.at(u, v)[0] = static_cast<int8_t>(10 * u - 30);  // x: a ramp along u
      cns.at(u, v)[1] = static_cast<int8_t>(-v);           // y: a ramp along v
    }
  }
  const pc::CnsImage half = pc::HalveCnsImage(cns);
  ASSERT_EQ(half.width, 4);
  ASSERT_EQ(half.height, 3);
  // Pixel (1, 1) averages u in {2, 3}, v in {2, 3}: x = mean(-10, 0) = -5, y = -2.5 -> -2 (ties
  // up).
  EXPECT_EQ(half.at(1, 1)[0], -5);
  EXPECT_EQ(half.at(1, 1)[1], -2);
  EXPECT_EQ(half.at(2, 1)[0], 15);  // u in {4, 5}: mean(10, 20)
  for (int u = 0; u < half.width; ++u) {
    EXPECT_EQ(half.at(u, 0)[0], 0);
    EXPECT_EQ(half.at(u, half.height - 1)[0], 0);
  }
  EXPECT_EQ(half.at(0, 1)[0], 0);
  EXPECT_EQ(half.at(half.width - 1, 1)[1], 0);
}

TEST(DepthBuffer, HoldsTheNearestFrontFace) {
  const pc::TriangleMesh m = TwoBoxes();
  auto buf = pc::RenderDepthBuffer(m, Camera(), Front(), 0, 0, 640, 480);
  ASSERT_TRUE(buf.ok()) << buf.status().ToString();
  // The centre ray meets the front box's near face at z = 0.5 - 0.06.
  EXPECT_NEAR(buf->At(320, 240), 0.44, 1e-4);
  // 0.05 m to the side (25 px at 0.5 m... at z 0.54: u = 320 + 500 * 0.05 / 0.54): the back box.
  EXPECT_NEAR(buf->At(366, 240), 0.54, 1e-4);
  EXPECT_TRUE(std::isinf(buf->At(320, 100)));  // nothing there
  EXPECT_TRUE(std::isinf(buf->At(-5, 240)));   // outside the rectangle
  EXPECT_FALSE(pc::RenderDepthBuffer(m, Camera(), Front(), 0, 0, 0, 10).ok());
}

TEST(HiddenLineRemoval, DropsOnlyTheBackBoxPointsBehindTheFrontBox) {
  const pc::TriangleMesh m = TwoBoxes();
  auto lut = pc::EdgeLut::Build(m);
  ASSERT_TRUE(lut.ok());
  pc::RasterOptions all;
  all.point_spacing_px = 1;
  pc::RasterOptions visible = all;
  visible.remove_hidden = true;
  auto a = pc::RasterizeContour(m, *lut, Camera(), Front(), all);
  auto b = pc::RasterizeContour(m, *lut, Camera(), Front(), visible);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_LT(b->size(), a->size());
  // The front box spans |u - 320|, |v - 240| <= 500 * 0.02 / 0.44 = 22.7 px; the back
  // box's long edges (y = +-0.01 at z 0.54, v = 240 +- 9.3) cross behind it.
  int hidden_expected = 0;
  for (const auto& p : *a) {
    const bool behind =
        std::abs(p.px.x() - 320) < 22 && std::abs(p.px.y() - 240) < 22 && p.depth_m() > 0.5;
    hidden_expected += behind ? 1 : 0;
  }
  EXPECT_GT(hidden_expected, 10);
  EXPECT_NEAR(static_cast<double>(a->size() - b->size()), hidden_expected, 4);
  for (const auto& p : *b) {
    const bool behind =
        std::abs(p.px.x() - 320) < 21 && std::abs(p.px.y() - 240) < 21 && p.depth_m() > 0.5;
    EXPECT_FALSE(behind) << p.px.transpose();
  }
}

TEST(MeshContourPoint, DepthIsPerspectiveCorrectAndNormalIsUnit) {
  const pc::TriangleMesh m = TwoBoxes();
  pc::RasterOptions o;
  o.point_spacing_px = 2;
  auto pts = pc::RasterizeContourBruteForce(m, Camera(), Front(), o);
  ASSERT_TRUE(pts.ok());
  for (const auto& p : *pts) {
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(p.normal.y(), p.normal.x()), p.normal_angle_rad, 1e-6);
    // Every contour edge of the boxes lies at one of the four face depths.
    const double z = p.depth_m();
    const double d =
        std::min({std::abs(z - 0.44), std::abs(z - 0.46), std::abs(z - 0.54), std::abs(z - 0.56)});
    EXPECT_LT(d, 0.0201) << z;
  }
}

TEST(GlobalSearchOptions, ChecksItsFields) {
  EXPECT_TRUE(pc::GlobalSearchOptions{}.Check().ok());
  pc::GlobalSearchOptions o;
  o.patch_width_px = 60;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.coarse_scale = 3;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.min_distance_m = 0.8;  // above max
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.max_full_candidates = o.max_candidates + 1;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.symmetric_refine.refine_z_rotation = true;
  EXPECT_FALSE(o.Check().ok());
  o = {};
  o.verify_score.drop_sectors = o.verify_score.sectors;
  EXPECT_FALSE(o.Check().ok());
  pc::CnsTrackerOptions t;
  EXPECT_TRUE(t.Check().ok());
  t.lost_threshold = 0.9;  // above the detection threshold
  EXPECT_FALSE(t.Check().ok());
}

TEST(CnsGlobalSearch, RejectsBadInputs) {
  auto model = pc::CnsObjectModel::Build(pc::testing::Mug(), "handle");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  // The symmetric centre lies on the mug's axis, the handle sticks out along +x.
  EXPECT_NEAR(model->centre_O.x(), 0, 1e-9);
  EXPECT_NEAR(model->centre_O.y(), 0, 1e-9);
  EXPECT_GT(model->radius_m, 0.07);
  EXPECT_FALSE(pc::CnsObjectModel::Build(pc::testing::Mug(), "spout").ok());
  pc::StereoRig rig;
  rig.left = rig.right = Camera();
  rig.X_LR = ag::Translation(ag::Vec3(0.06, 0, 0));
  auto search = pc::CnsGlobalSearch::Create(&*model, rig, {});
  ASSERT_TRUE(search.ok());
  EXPECT_EQ(search->num_patches(), 100);
  pc::CnsImage small;
  small.width = 10;
  small.height = 10;
  EXPECT_FALSE(search->SearchPatches(small, small, ag::Vec3::UnitZ(), 0, 1).ok());
  pc::StereoRig bad = rig;
  bad.right.K(0, 0) = 0;
  EXPECT_FALSE(pc::CnsGlobalSearch::Create(&*model, bad, {}).ok());
  EXPECT_FALSE(pc::CnsGlobalSearch::Create(nullptr, rig, {}).ok());
}

TEST(GlobalSearch, PlausiblePosesAreUprightAndInRange) {
  auto model = pc::CnsObjectModel::Build(pc::testing::Mug(), "handle");
  ASSERT_TRUE(model.ok());
  const pc::GlobalSearchOptions o;  // 25 deg, [0.25, 0.65] m (x 0.75, x 1.25)
  const ag::Vec3 up_L(0, -1, 0);    // the table normal: image up
  // Upright: the mug's z along up_L, its centre 0.5 m ahead.
  ag::Mat3 R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const auto at = [&](const ag::Mat3& rot, double depth) {
    return ag::MakePose(rot, ag::Vec3(0, 0, depth) - rot * model->centre_O);
  };
  EXPECT_TRUE(pc::IsPlausiblePose(*model, o, at(R, 0.5), up_L));
  EXPECT_TRUE(pc::IsPlausiblePose(*model, o, at(R, 0.5), 3 * up_L)) << "any length of up";
  const ag::Mat3 tilt20 = Eigen::AngleAxisd(20 * M_PI / 180, ag::Vec3::UnitX()).toRotationMatrix();
  const ag::Mat3 tilt30 = Eigen::AngleAxisd(30 * M_PI / 180, ag::Vec3::UnitX()).toRotationMatrix();
  EXPECT_TRUE(pc::IsPlausiblePose(*model, o, at(tilt20 * R, 0.5), up_L));
  EXPECT_FALSE(pc::IsPlausiblePose(*model, o, at(tilt30 * R, 0.5), up_L));
  EXPECT_TRUE(pc::IsPlausiblePose(*model, o, at(R, 0.8), up_L));    // <= 1.25 x 0.65
  EXPECT_FALSE(pc::IsPlausiblePose(*model, o, at(R, 0.85), up_L));  // > 0.8125 m
  EXPECT_FALSE(pc::IsPlausiblePose(*model, o, at(R, 0.18), up_L));  // < 0.1875 m
}

}  // namespace
