// The mug scenes' head mount errors: each scene a new, seeded head instance.
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace autograsp::sim::scenarios {
namespace {

TEST(MugClutterScene, EachSceneIsANewHeadInstance) {
  ClutterSceneOptions o;
  auto world = MugClutterScene::Create(o);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  const Vec3 up = (*world)->nominal_up_L();
  ASSERT_TRUE((*world)->Render(5).ok());
  const Pose e5 = (*world)->head_mount_error();
  const Vec3 true_up5 = (*world)->left_camera().X_WC.linear().transpose() * Vec3::UnitZ();
  ASSERT_TRUE((*world)->Render(6).ok());
  const Pose e6 = (*world)->head_mount_error();
  ASSERT_TRUE((*world)->Render(5).ok());
  EXPECT_TRUE((*world)->head_mount_error().isApprox(e5, 0)) << "seeded";
  EXPECT_FALSE(e5.isApprox(e6, 1e-9)) << "a new instance per scene";
  EXPECT_TRUE((*world)->nominal_up_L().isApprox(up, 0)) << "the nominal mount does not move";
  // The true "up" differs from the nominal one by about the mount error's
  // rotation (sigma 0.5 deg per axis), and the error is within 5 sigma.
  const double up_error_deg = std::acos(std::clamp(true_up5.dot(up), -1.0, 1.0)) * 180 / M_PI;
  EXPECT_GT(up_error_deg, 0.0);
  EXPECT_LT(up_error_deg, 4.5);
  EXPECT_LT(e5.translation().norm(), 0.03);
  // Sigmas 0: the nominal head.
  o.head_mount_position_sigma_m = 0;
  o.head_mount_rotation_sigma_rad = 0;
  auto ideal = MugClutterScene::Create(o);
  ASSERT_TRUE(ideal.ok());
  ASSERT_TRUE((*ideal)->Render(5).ok());
  EXPECT_TRUE((*ideal)->head_mount_error().isApprox(Pose::Identity(), 0));
  o.head_mount_rotation_sigma_rad = -1;
  EXPECT_EQ(MugClutterScene::Create(o).status().code(), StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace autograsp::sim::scenarios
