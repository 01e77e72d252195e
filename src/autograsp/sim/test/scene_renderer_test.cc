#include "autograsp/sim/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ag = autograsp;
namespace sim = autograsp::sim;

namespace {

const std::string kScene = std::string(AUTOGRASP_SOURCE_DIR) + "/models/scenes/mug_stereo.xml";

// Gray level (mean of RGB) of pixel (u, v).
double Gray(const ag::robot::CameraImage& im, int u, int v) {
  const size_t i = (static_cast<size_t>(v) * im.width + u) * 3;
  return (im.rgb[i] + im.rgb[i + 1] + im.rgb[i + 2]) / 3.0;
}

// Pixel of world point p_W in camera t.
Eigen::Vector2d Project(const sim::CameraTruth& t, const ag::Vec3& p_W) {
  const ag::Vec3 p_C = t.X_WC.inverse() * p_W;
  return {t.fx * p_C.x() / p_C.z() + t.cx, t.fy * p_C.y() / p_C.z() + t.cy};
}

}  // namespace

TEST(SceneRenderer, StereoCamerasAreParallelAndSixCentimetresApart) {
  auto r = sim::SceneRenderer::Create(kScene, 640, 480);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  auto l = (*r)->Camera("left");
  auto rt = (*r)->Camera("right");
  ASSERT_TRUE(l.ok() && rt.ok());
  const ag::Pose X_LR = l->X_WC.inverse() * rt->X_WC;
  EXPECT_NEAR(X_LR.translation().x(), 0.06, 1e-6) << "right camera to the right (+x optical)";
  EXPECT_NEAR(X_LR.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(X_LR.translation().z(), 0.0, 1e-6);
  EXPECT_LT(ag::RotationAngle(ag::Mat3::Identity(), X_LR.linear()), 1e-6);
  // Optical z looks down at the table: its world z component is negative.
  EXPECT_LT(l->X_WC.linear().col(2).z(), -0.5);
  EXPECT_NEAR(l->fx, 240 / std::tan(0.5 * 47.6 * M_PI / 180), 1e-6);
  // The table origin is about 0.4 m in front of the left camera.
  const ag::Vec3 p_L = l->X_WC.inverse() * ag::Vec3(0, 0, 0.05);
  EXPECT_GT(p_L.z(), 0.3);
  EXPECT_LT(p_L.z(), 0.5);
}

TEST(SceneRenderer, RendersTheMugWhereItIsPlaced) {
  auto r = sim::SceneRenderer::Create(kScene, 640, 480);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  sim::SceneRenderer& s = **r;
  auto l = s.Camera("left").value();
  for (const double y : {0.0, 0.05}) {
    ASSERT_TRUE(s.SetFreeBodyPose("mug", ag::Translation(ag::Vec3(0, y, 0))).ok());
    auto img = s.Render("left");
    ASSERT_TRUE(img.ok()) << img.status().ToString();
    ASSERT_EQ(img->width, 640);
    ASSERT_EQ(img->height, 480);
    ASSERT_EQ(img->rgb.size(), 640u * 480u * 3u);
    EXPECT_TRUE(img->depth_m.empty());
    // The outer wall facing the camera (mid-height, radius 0.04 towards it) is
    // the bright mug; a table point 0.12 m beside the mug is the dark table.
    const ag::Vec3 towards =
        (l.X_WC.translation() - ag::Vec3(0, y, 0)).cwiseProduct(ag::Vec3(1, 1, 0)).normalized();
    const Eigen::Vector2d wall = Project(l, ag::Vec3(0, y, 0.04) + 0.038 * towards);
    const Eigen::Vector2d table = Project(l, ag::Vec3(0, y - 0.12, 0));
    ASSERT_TRUE(wall.x() > 0 && wall.x() < 640 && wall.y() > 0 && wall.y() < 480);
    ASSERT_TRUE(table.x() > 0 && table.x() < 640 && table.y() > 0 && table.y() < 480);
    const double g_wall = Gray(*img, static_cast<int>(wall.x()), static_cast<int>(wall.y()));
    const double g_table = Gray(*img, static_cast<int>(table.x()), static_cast<int>(table.y()));
    EXPECT_GT(g_wall, g_table + 40) << "y = " << y;
  }
}

TEST(SceneRenderer, ReportsBadInputs) {
  EXPECT_FALSE(sim::SceneRenderer::Create("/nonexistent/scene.xml", 640, 480).ok());
  EXPECT_FALSE(sim::SceneRenderer::Create(kScene, 0, 480).ok());
  EXPECT_FALSE(sim::SceneRenderer::Create(kScene, 1280, 960).ok()) << "beyond offwidth";
  auto r = sim::SceneRenderer::Create(kScene, 640, 480);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)->Render("nope").status().code(), ag::StatusCode::kNotFound);
  EXPECT_EQ((*r)->Camera("nope").status().code(), ag::StatusCode::kNotFound);
  EXPECT_EQ((*r)->SetFreeBodyPose("nope", ag::Pose::Identity()).code(), ag::StatusCode::kNotFound);
  EXPECT_EQ((*r)->SetFreeBodyPose("head", ag::Pose::Identity()).code(),
            ag::StatusCode::kInvalidInput)
      << "no free joint";
  ag::Pose bad = ag::Pose::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_FALSE((*r)->SetFreeBodyPose("mug", bad).ok());
}

TEST(SceneRenderer, BodyMountMovesTheCamerasOnIt) {
  auto r = sim::SceneRenderer::Create(kScene, 640, 480);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  auto head = (*r)->BodyMount("head");
  ASSERT_TRUE(head.ok()) << head.status().ToString();
  // The scene file's head: pos -0.31 0 0.30, no rotation.
  EXPECT_TRUE(head->translation().isApprox(ag::Vec3(-0.31, 0, 0.30), 1e-12));
  auto l0 = (*r)->Camera("left");
  ASSERT_TRUE(l0.ok());
  // Move the head by E in its own frame: the camera's pose in W follows as
  // X_WH E X_HC, with X_HC = X_WH^-1 X_WC unchanged.
  const ag::Pose E = ag::MakePose(ag::RotZ(0.02) * ag::RotX(-0.01), ag::Vec3(0.004, -0.002, 0.003));
  ASSERT_TRUE((*r)->SetBodyMount("head", *head * E).ok());
  auto l1 = (*r)->Camera("left");
  ASSERT_TRUE(l1.ok());
  const ag::Pose expected = *head * E * (head->inverse() * l0->X_WC);
  EXPECT_LT((l1->X_WC.translation() - expected.translation()).norm(), 1e-9);
  EXPECT_LT(ag::RotationAngle(l1->X_WC.linear(), expected.linear()), 1e-9);
  auto back = (*r)->BodyMount("head");
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->isApprox(*head * E, 1e-9));
  // Only bodies without joints have a fixed mount.
  EXPECT_EQ((*r)->SetBodyMount("mug", *head).code(), ag::StatusCode::kInvalidInput);
  EXPECT_EQ((*r)->SetBodyMount("nope", *head).code(), ag::StatusCode::kNotFound);
  EXPECT_EQ((*r)->BodyMount("world").status().code(), ag::StatusCode::kInvalidInput);
  ag::Pose bad = *head;
  bad.translation().x() = std::nan("");
  EXPECT_EQ((*r)->SetBodyMount("head", bad).code(), ag::StatusCode::kInvalidInput);
}
