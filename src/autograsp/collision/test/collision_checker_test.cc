#include "autograsp/collision/collision_checker.h"

#include <gtest/gtest.h>

#include <limits>

#include "autograsp/collision/fcl_reference.h"
#include "autograsp/collision/test/collision_test_util.h"
#include "autograsp/common/check.h"

namespace autograsp::collision {
namespace {

using testing::PandaArm;
using testing::PandaModel;
using testing::RandomObstacles;
using testing::RandomQ;

/// The Panda-like model with its shoulder pair allowed: link 1's and link 3's
/// capsules overlap once joint 2 passes about 1 rad, which the real shoulder's
/// shape allows over the whole range (docs/collision.md).
RobotCollisionModel Panda(double padding_m = 0) {
  CollisionModelOptions o;
  o.allowed_body_pairs = {{"link1", "link3"}};
  o.padding_m = padding_m;
  auto m = RobotCollisionModel::Create(PandaModel(), PandaArm(), o);
  if (!m.ok()) throw std::runtime_error(m.status().ToString());
  return *m;
}

Eigen::VectorXd Home() {
  Eigen::VectorXd q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}

TEST(CollisionCheckerTest, KnownAnswersAtHome) {
  const RobotCollisionModel model = Panda();
  const Vec3 p_tcp = PandaArm().ForwardKinematics(Home()).translation();
  auto far = CollisionChecker::Create(
      model, {MakeBox("far", Translation(Vec3(0, 0.8, 0.3)), Vec3(0.1, 0.1, 0.1))});
  ASSERT_TRUE(far.ok());
  EXPECT_FALSE(far->InCollision(Home()));
  EXPECT_GT(far->Clearance(Home()), 0);
  EXPECT_EQ(far->DescribeCollision(Home()), "");
  auto at_hand = CollisionChecker::Create(model, {MakeSphere("ball", p_tcp, 0.02)});
  ASSERT_TRUE(at_hand.ok());
  EXPECT_TRUE(at_hand->InCollision(Home()));
  EXPECT_EQ(at_hand->DescribeCollision(Home()), "link 'link7' meets obstacle 'ball'");
  uint8_t out[2];
  const Eigen::VectorXd q = Home();
  std::vector<double> two(q.data(), q.data() + 7);
  two.insert(two.end(), q.data(), q.data() + 7);
  two[7] = std::numeric_limits<double>::quiet_NaN();
  far->InCollisionBatch(two.data(), 2, out);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 1);  // a NaN joint counts as a collision
  EXPECT_TRUE(far->InCollision(Eigen::VectorXd::Constant(7, std::nan(""))));
  EXPECT_THROW(far->InCollision(Eigen::VectorXd::Zero(6)), UsageError);
}

TEST(CollisionCheckerTest, ATableUnderTheBaseIsLeftOutOfTheRootLinkOnly) {
  const RobotCollisionModel model = Panda();
  // The base stands on the table top (z = 0); its capsule reaches 3 cm below.
  auto c = CollisionChecker::Create(
      model, {MakeBox("table", Translation(Vec3(0.4, 0, -0.05)), Vec3(1.2, 1.2, 0.1))});
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->root_contacts(), std::vector<std::string>{"table"});
  EXPECT_FALSE(c->InCollision(Home()));
  // A configuration with the hand 10 cm under the table top meets the table.
  Rng rng(4);
  Eigen::VectorXd down = RandomQ(PandaArm(), &rng);
  while (PandaArm().ForwardKinematics(down).translation().z() > -0.1)
    down = RandomQ(PandaArm(), &rng);
  EXPECT_TRUE(c->InCollision(down));
  EXPECT_NE(c->DescribeCollision(down).find("meets obstacle 'table'"), std::string::npos)
      << c->DescribeCollision(down);
}

TEST(CollisionCheckerTest, BadObstacleIsNamed) {
  auto c = CollisionChecker::Create(Panda(), {MakeSphere("pebble", Vec3(std::nan(""), 0, 0), 0.1)});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("obstacle 'pebble'"), std::string::npos);
}

/// The float batch kernels against the double reference, on random scenes
/// and configurations: the same answer wherever the reference's clearance is
/// more than 0.1 mm from zero.
TEST(CollisionCheckerTest, BatchKernelsAgreeWithTheReference) {
  const RobotCollisionModel model = Panda(0.005);
  Rng rng(21);
  int compared = 0, in_collision = 0;
  for (int scene = 0; scene < 20; ++scene) {
    auto c = CollisionChecker::Create(model, RandomObstacles(8, &rng));
    ASSERT_TRUE(c.ok());
    const int n = 203;  // not a multiple of 8: the last group is partial
    std::vector<double> q(n * 7);
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < n; ++i) {
      qs.push_back(RandomQ(PandaArm(), &rng));
      for (int j = 0; j < 7; ++j) q[i * 7 + j] = qs.back()[j];
    }
    std::vector<uint8_t> fast(n), base(n);
    c->InCollisionBatch(q.data(), n, fast.data());
    c->InCollisionBatch(q.data(), n, base.data(), CollisionChecker::Kernel::kBaseline);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(fast[i], base[i]) << "scene " << scene << " q " << i;
      const double clearance = c->Clearance(qs[i]);
      if (std::abs(clearance) < 1e-4) continue;
      ++compared;
      in_collision += clearance < 0;
      ASSERT_EQ(fast[i] != 0, clearance < 0) << "scene " << scene << " q " << i << " clearance "
                                             << clearance << ": " << c->DescribeCollision(qs[i]);
      EXPECT_EQ(c->InCollision(qs[i]), clearance < 0);
    }
  }
  EXPECT_GT(compared, 3900);
  // Both answers occur often enough to mean something.
  EXPECT_GT(in_collision, compared / 5);
  EXPECT_LT(in_collision, compared * 4 / 5);
}

/// Against FCL on the exact primitives: the spheres contain the primitives, so
/// every contact FCL finds the sphere model finds too; where only the sphere
/// model finds one, FCL's distance is within the covers' overshoot.
TEST(CollisionCheckerTest, SphereModelAgreesWithFclWithinItsOvershoot) {
  const RobotCollisionModel model = Panda();
  Rng rng(33);
  int agree = 0, total = 0, spheres_only = 0;
  for (int scene = 0; scene < 15; ++scene) {
    auto c = CollisionChecker::Create(model, RandomObstacles(8, &rng));
    ASSERT_TRUE(c.ok());
    const FclReference fcl(*c);
    for (int i = 0; i < 60; ++i) {
      const Eigen::VectorXd q = RandomQ(PandaArm(), &rng);
      const bool ours = c->InCollision(q);
      const bool theirs = fcl.InCollision(q);
      ++total;
      agree += ours == theirs;
      if (theirs) {
        EXPECT_TRUE(ours) << "scene " << scene << " q " << q.transpose();
      }
      if (ours && !theirs) {
        ++spheres_only;
        EXPECT_LE(fcl.Distance(q), model.max_overshoot_m() + 1e-6)
            << "scene " << scene << " q " << q.transpose() << ": " << c->DescribeCollision(q);
      }
    }
  }
  EXPECT_GT(agree, total * 9 / 10) << spheres_only << " contacts found by the spheres only";
}

/// A grasped item moves with the hand: a shelf board just below the item
/// meets it, not the bare arm; FCL, given the same model, agrees.
TEST(CollisionCheckerTest, AnAttachedItemMovesWithTheHandAndIsChecked) {
  const RobotCollisionModel bare = Panda();
  const Shape item = MakeBox("item", Pose::Identity(), Vec3(0.05, 0.05, 0.12)).shape;
  // The item held between the fingers, reaching 9 cm beyond the tool centre point (G z).
  auto held = bare.Attach("item", item, Translation(Vec3(0, 0, 0.03)));
  ASSERT_TRUE(held.ok()) << held.status().ToString();
  EXPECT_GT(held->num_spheres(), bare.num_spheres());
  EXPECT_EQ(held->geoms().back().name, "item");
  const Pose X_B_G = PandaArm().ForwardKinematics(Home());
  // A board whose top is 5 cm below the tool centre point, along G z.
  const Vec3 below = X_B_G * Vec3(0, 0, 0.05 + 0.01);
  const Obstacle board = MakeBox("board", MakePose(X_B_G.linear(), below), Vec3(0.3, 0.3, 0.02));
  auto without = CollisionChecker::Create(bare, {board}).value();
  auto with = CollisionChecker::Create(*held, {board}).value();
  EXPECT_FALSE(without.InCollision(Home())) << without.DescribeCollision(Home());
  EXPECT_TRUE(with.InCollision(Home()));
  uint8_t out = 0;
  const Eigen::VectorXd q = Home();
  with.InCollisionBatch(q.data(), 1, &out);
  EXPECT_EQ(out, 1);
  EXPECT_TRUE(FclReference(with).InCollision(Home()));
  EXPECT_FALSE(FclReference(without).InCollision(Home()));
  // The held item is never tested against the hand's own link or its neighbour.
  for (const auto& [a, b] : held->self_pairs()) EXPECT_LE(a, 5) << a << "-" << b;
  EXPECT_FALSE(bare.Attach("bad", item, Pose(Eigen::Matrix4d::Constant(std::nan("")))).ok());
}

}  // namespace
}  // namespace autograsp::collision
