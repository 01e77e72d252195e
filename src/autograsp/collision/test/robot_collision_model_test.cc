#include "autograsp/collision/robot_collision_model.h"

#include <gtest/gtest.h>

#include "autograsp/collision/test/collision_test_util.h"

namespace autograsp::collision {
namespace {

using testing::PandaArm;
using testing::PandaModel;

TEST(RobotCollisionModelTest, PandaLikeLinksAreCoveredByTheirGeoms) {
  auto m = RobotCollisionModel::Create(PandaModel(), PandaArm());
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  ASSERT_EQ(m->links().size(), 8u);  // root + 7 joints
  EXPECT_EQ(m->links()[0].name, "base");
  EXPECT_EQ(m->links()[3].name, "link3");
  for (size_t k = 0; k < m->links().size(); ++k) EXPECT_FALSE(m->links()[k].spheres.empty()) << k;
  // The hand and fingers ride on joint 7; the visual stereo rig has no geoms.
  const auto& hand = m->links()[7].bodies;
  EXPECT_NE(std::find(hand.begin(), hand.end(), "left_finger"), hand.end());
  for (const LinkGeom& g : m->geoms()) EXPECT_NE(g.name.rfind("rig_", 0), 0u) << g.name;
  // Every geom's sphere (padding 0) lies within its link's bound and every
  // sampled point of the geom within some sphere of its link.
  for (const LinkGeom& g : m->geoms()) {
    const auto& L = m->links()[g.link];
    std::vector<Sphere> in_geom_frame;
    for (const Sphere& s : L.spheres)
      in_geom_frame.push_back({g.X_LG.inverse() * s.center, s.radius_m});
    EXPECT_LE(UncoveredDistance(g.shape, in_geom_frame, 2000, 1), 1e-12) << g.name;
  }
  for (const auto& L : m->links()) {
    for (const Sphere& s : L.spheres)
      EXPECT_LE((s.center - L.bound.center).norm() + s.radius_m, L.bound.radius_m + 1e-12);
  }
  EXPECT_LT(m->max_overshoot_m(), 0.035);
}

TEST(RobotCollisionModelTest, SelfPairsSkipNeighboursAndAllowedPairs) {
  auto m = RobotCollisionModel::Create(PandaModel(), PandaArm());
  ASSERT_TRUE(m.ok());
  for (const auto& [a, b] : m->self_pairs()) EXPECT_GE(b - a, 2);
  EXPECT_EQ(m->self_pairs().size(), 21u);  // 8 links: 28 pairs minus 7 neighbours
  CollisionModelOptions o;
  o.allowed_body_pairs = {{"link3", "link1"}};
  auto allowed = RobotCollisionModel::Create(PandaModel(), PandaArm(), o);
  ASSERT_TRUE(allowed.ok());
  EXPECT_EQ(allowed->self_pairs().size(), 20u);
  o.allowed_body_pairs = {{"link3", "ghost"}};
  auto bad = RobotCollisionModel::Create(PandaModel(), PandaArm(), o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("unknown body 'ghost'"), std::string::npos);
}

TEST(RobotCollisionModelTest, FingerBoxIsSweptOverItsSlideRange) {
  auto swept = RobotCollisionModel::Create(PandaModel(), PandaArm());
  CollisionModelOptions o;
  o.sweep_finger_slides = false;
  auto fixed = RobotCollisionModel::Create(PandaModel(), PandaArm(), o);
  ASSERT_TRUE(swept.ok() && fixed.ok());
  const robot::RobotModel& model = PandaModel();
  // The left pad at the finger's open limit (0.04 m along hand y), in link 7's frame.
  const auto& placement = PandaArm().body_placements()[model.FindBody("left_finger")];
  const robot::Joint& j = model.joint("finger_left_joint");
  const Pose X_L_pad_open = placement.X_JF * Translation(j.axis_B * j.upper);
  // Just inside the pad's outer corner (the corner itself is on a cell sphere's surface).
  const Vec3 outer_corner = X_L_pad_open * Vec3(0.0100, 0.0175, 0.0535);
  auto covered = [&](const RobotCollisionModel& m) {
    for (const Sphere& s : m.links()[7].spheres)
      if ((s.center - outer_corner).norm() <= s.radius_m) return true;
    return false;
  };
  EXPECT_TRUE(covered(*swept));
  EXPECT_FALSE(covered(*fixed));  // at ref the finger is closed, 4 cm further in
}

TEST(RobotCollisionModelTest, MeshGeomOnALinkIsRejected) {
  auto model = robot::RobotModel::ParseMjcfString(R"(<mujoco><compiler angle="radian"/>
  <worldbody><body name="base"><body name="l1"><joint name="j1" axis="0 0 1"/>
    <geom name="shell" type="mesh" mesh="shell"/><site name="tip"/></body></body></worldbody>
  </mujoco>)",
                                                  ".", "arm.xml");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  auto arm = robot::ArmKinematics::Create(*model, "base", "tip");
  ASSERT_TRUE(arm.ok());
  auto m = RobotCollisionModel::Create(*model, *arm);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("arm.xml:3: <geom name=\"shell\">: type mesh"),
            std::string::npos)
      << m.status().message();
}

}  // namespace
}  // namespace autograsp::collision
