#include "autograsp/planning/rrt_connect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/common/rng.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/planning/ompl_planner.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::planning {
namespace {

/// A point in the unit square with a wall at x in [0.48, 0.52] whose only
/// opening (when `gap`) is y in [0.70, 0.72]: a narrow passage 2 % of the
/// width. With `dims` > 2 the further joints are free (in [0, 1]).
class MazeChecker : public ConfigurationChecker {
 public:
  explicit MazeChecker(bool gap, int dims = 2)
      : gap_(gap), lo_(Eigen::VectorXd::Zero(dims)), hi_(Eigen::VectorXd::Ones(dims)) {}
  int dof() const override { return static_cast<int>(lo_.size()); }
  const Eigen::VectorXd& lower() const override { return lo_; }
  const Eigen::VectorXd& upper() const override { return hi_; }
  bool InWall(const Eigen::VectorXd& q) const {
    const bool in_x = q[0] >= 0.48 && q[0] <= 0.52;
    const bool in_gap = gap_ && q[1] >= 0.70 && q[1] <= 0.72;
    return in_x && !in_gap;
  }
  bool StateValid(const Eigen::VectorXd& q) const override {
    ++states_checked_;
    return (q.array() >= 0).all() && (q.array() <= 1).all() && !InWall(q);
  }
  int SegmentStates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override {
    return static_cast<int>(std::ceil((b - a).norm() / 0.001));
  }
  bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override {
    const int steps = SegmentStates(a, b) + 1;
    for (int i = 1; i < steps; ++i) {
      if (!StateValid(a + (b - a) * (static_cast<double>(i) / steps))) return false;
    }
    return true;
  }
  std::string DescribeInvalid(const Eigen::VectorXd& q) const override {
    return StateValid(q) ? "" : "in the wall";
  }

 private:
  bool gap_;
  Eigen::VectorXd lo_, hi_;
};

TEST(RrtConnectTest, FindsTheMazesNarrowPassage) {
  const MazeChecker maze(true);
  const Eigen::Vector2d start(0.1, 0.1), goal(0.9, 0.1);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    RrtConnectOptions o;
    o.range_rad = 0.1;
    o.seed = seed;
    // The node budget bounds the search; the wall-clock one must not decide
    // a test's outcome (a sanitizer build is several times slower).
    o.time_budget_s = 60;
    auto plan = PlanRrtConnect(maze, start, goal, o);
    ASSERT_TRUE(plan.ok()) << plan.status().ToString();
    const auto& w = plan->waypoints;
    EXPECT_TRUE(w.front().isApprox(start));
    EXPECT_TRUE(w.back().isApprox(goal));
    bool through_gap = false;
    for (size_t i = 1; i < w.size(); ++i) {
      EXPECT_TRUE(maze.StateValid(w[i]));
      EXPECT_TRUE(maze.MotionValid(w[i - 1], w[i]));
      if ((w[i - 1][0] - 0.5) * (w[i][0] - 0.5) <= 0) {
        const double t = (0.5 - w[i - 1][0]) / (w[i][0] - w[i - 1][0]);
        const double y = w[i - 1][1] + t * (w[i][1] - w[i - 1][1]);
        through_gap = through_gap || (y >= 0.70 && y <= 0.72);
      }
    }
    EXPECT_TRUE(through_gap);
    // The shortest path bends at the gap: 2 hypot(0.4, 0.6) = 1.44. Shortcutting
    // brings the tree's path near it.
    const double shortest = 2 * std::hypot(0.4, 0.6);
    EXPECT_GE(plan->length_rad, shortest - 1e-9);
    EXPECT_LE(plan->length_rad, 1.3 * shortest) << "seed " << seed;
  }
}

TEST(RrtConnectTest, AClosedMazeTimesOutWithAReason) {
  const MazeChecker maze(false);
  RrtConnectOptions o;
  o.time_budget_s = 0.05;
  o.range_rad = 0.1;
  auto plan = PlanRrtConnect(maze, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.1), o);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().code(), StatusCode::kTimeout);
  EXPECT_NE(plan.status().message().find("nodes grown"), std::string::npos);
  auto bad = PlanRrtConnect(maze, Eigen::Vector2d(0.5, 0.1), Eigen::Vector2d(0.9, 0.1), o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(bad.status().message().find("the start is invalid: in the wall"), std::string::npos);
}

TEST(RrtConnectTest, ShortcuttingStraightensAFreeZigzag) {
  const MazeChecker maze(true);
  std::vector<Eigen::VectorXd> w;
  for (int i = 0; i <= 10; ++i) w.push_back(Eigen::Vector2d(0.05 + 0.03 * i, i % 2 ? 0.3 : 0.1));
  const double before = PathLength(w);
  ShortcutPath(maze, &w, 200, 3);
  EXPECT_EQ(w.size(), 2u);
  EXPECT_LT(PathLength(w), before);
}

TEST(RrtConnectTest, PartialShortcutsBelowTheMinimumGainAreNotTaken) {
  // A detour through the wall's opening (x 0.48-0.52 at y 0.70-0.72) with
  // slack on both sides: the greedy pass keeps the corners near the opening,
  // random partial shortcuts then shorten the approach to them. With a
  // minimum gain no single shortcut can reach, the result is the greedy one.
  const MazeChecker maze(true);
  std::vector<Eigen::VectorXd> detour;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.1, 0.1}, {0.1, 0.9}, {0.3, 0.71}, {0.5, 0.71}, {0.7, 0.71}, {0.9, 0.9}, {0.9, 0.1}}) {
    detour.push_back(Eigen::Vector2d(x, y));
  }
  std::vector<Eigen::VectorXd> greedy = detour, strict = detour, loose = detour;
  ShortcutPath(maze, &greedy, 0, 5);
  ShortcutPath(maze, &strict, 200, 5, 0.99);
  ShortcutPath(maze, &loose, 200, 5, 0.0);
  ASSERT_EQ(strict.size(), greedy.size());
  for (size_t i = 0; i < greedy.size(); ++i) EXPECT_EQ(strict[i], greedy[i]);
  EXPECT_LT(PathLength(loose), PathLength(greedy) - 0.01);
  for (size_t i = 0; i + 1 < loose.size(); ++i)
    EXPECT_TRUE(maze.MotionValid(loose[i], loose[i + 1]));
}

const robot::RobotModel& Panda() {
  static const robot::RobotModel m =
      robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                  "/models/robots/panda_like/model.xml")
          .value();
  return m;
}

collision::RobotCollisionModel PandaCollision() {
  const auto arm = robot::ArmKinematics::Create(Panda(), "base", "tcp").value();
  collision::CollisionModelOptions o;
  o.allowed_body_pairs = {{"link1", "link3"}};  // docs/collision.md
  return collision::RobotCollisionModel::Create(Panda(), arm, o).value();
}

/// The reach bound against forward kinematics: no sphere centre moves more
/// than sum_j reach_j |dq_j| for a small joint step.
TEST(ArmConfigurationCheckerTest, ReachBoundsTheSpheresMotion) {
  const collision::RobotCollisionModel model = PandaCollision();
  auto checker = collision::CollisionChecker::Create(model, {}).value();
  auto arm_checker = ArmConfigurationChecker::Create(checker).value();
  Rng rng(8);
  for (int t = 0; t < 200; ++t) {
    Eigen::VectorXd q(7), dq(7);
    for (int j = 0; j < 7; ++j) {
      q[j] = rng.Uniform(arm_checker.lower()[j], arm_checker.upper()[j]);
      dq[j] = rng.Normal(1e-4);
    }
    std::vector<Pose> Xa, Xb;
    model.LinkFrames(q, &Xa);
    model.LinkFrames(q + dq, &Xb);
    double moved = 0;
    for (size_t l = 0; l < model.links().size(); ++l) {
      for (const collision::Sphere& s : model.links()[l].spheres)
        moved = std::max(moved, (Xa[l] * s.center - Xb[l] * s.center).norm());
    }
    EXPECT_LE(moved, dq.cwiseAbs().dot(arm_checker.reach_m()) * (1 + 1e-3));
  }
  // A 1 rad turn of joint 1 at 5 mm resolution needs reach_1 / 5 mm states.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(7), b = a;
  b[0] = 1;
  EXPECT_EQ(arm_checker.SegmentStates(a, b),
            static_cast<int>(std::ceil(arm_checker.reach_m()[0] / 0.005)) - 1);
}

TEST(ArmConfigurationCheckerTest, PandaPlansAroundAWallAndEverySegmentHoldsAtOneMillimetre) {
  const collision::RobotCollisionModel model = PandaCollision();
  // A wall in front of the robot between a pose on its left and one on its right.
  auto checker =
      collision::CollisionChecker::Create(
          model,
          {collision::MakeBox("wall", Translation(Vec3(0.5, 0, 0.3)), Vec3(0.3, 0.04, 0.6)),
           collision::MakeBox("table", Translation(Vec3(0.5, 0, -0.02)), Vec3(1.2, 1.4, 0.04))})
          .value();
  auto coarse = ArmConfigurationChecker::Create(checker).value();
  ArmCheckOptions fine_options;
  fine_options.max_step_m = 0.001;
  fine_options.max_step_rad = 0.01;
  auto fine = ArmConfigurationChecker::Create(checker, fine_options).value();
  Eigen::VectorXd start(7), goal(7);
  start << 0.7, 0.5, 0, -1.8, 0, 2.3, 0.785;
  goal << -0.7, 0.5, 0, -1.8, 0, 2.3, 0.785;
  ASSERT_TRUE(coarse.StateValid(start)) << coarse.DescribeInvalid(start);
  ASSERT_TRUE(coarse.StateValid(goal)) << coarse.DescribeInvalid(goal);
  ASSERT_FALSE(coarse.MotionValid(start, goal));  // the straight move hits the wall
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    RrtConnectOptions o;
    o.seed = seed;
    o.time_budget_s = 60;  // as above: nodes bound it, not the clock
    auto plan = PlanRrtConnect(coarse, start, goal, o);
    ASSERT_TRUE(plan.ok()) << plan.status().ToString();
    for (size_t i = 0; i < plan->waypoints.size(); ++i) {
      EXPECT_TRUE(fine.StateValid(plan->waypoints[i])) << "seed " << seed << " waypoint " << i;
      if (i > 0) {
        EXPECT_TRUE(fine.MotionValid(plan->waypoints[i - 1], plan->waypoints[i]))
            << "seed " << seed;
      }
    }
  }
  Eigen::VectorXd into_wall = start;
  into_wall[0] = 0;
  auto bad = PlanRrtConnect(coarse, into_wall, goal);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("meets obstacle 'wall'"), std::string::npos)
      << bad.status().message();
}

TEST(OmplPlannerTest, OmplRrtConnectAndBkpieceFindTheMazesPassageThroughOurChecker) {
  const MazeChecker maze(true, 3);  // BKPIECE1 needs three joints with OMPL 1.5.2
  const Eigen::Vector3d start(0.1, 0.1, 0.5), goal(0.9, 0.1, 0.5);
  for (OmplPlannerKind kind : {OmplPlannerKind::kRrtConnect, OmplPlannerKind::kBkpiece}) {
    OmplOptions o;
    o.planner = kind;
    o.range_rad = 0.1;
    o.time_budget_s = 30;  // OMPL returns at its first exact solution
    auto plan = PlanWithOmpl(maze, start, goal, o);
    ASSERT_TRUE(plan.ok()) << plan.status().ToString();
    for (size_t i = 1; i < plan->waypoints.size(); ++i) {
      EXPECT_TRUE(maze.StateValid(plan->waypoints[i]));
      EXPECT_TRUE(maze.MotionValid(plan->waypoints[i - 1], plan->waypoints[i]));
    }
    EXPECT_TRUE(plan->waypoints.back().isApprox(goal));
  }
  const MazeChecker closed(false, 3);
  OmplOptions o;
  o.time_budget_s = 0.05;
  auto none = PlanWithOmpl(closed, start, goal, o);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kTimeout);  // never the approximate solution
  o.planner = OmplPlannerKind::kBkpiece;
  auto two =
      PlanWithOmpl(MazeChecker(true), Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.1), o);
  ASSERT_FALSE(two.ok());
  EXPECT_EQ(two.status().code(), StatusCode::kInvalidInput);
}

/// FCL's checker on the exact primitives agrees with the sphere model where
/// the sphere model is clear (its spheres contain the primitives).
TEST(FclConfigurationCheckerTest, ClearForTheSpheresMeansClearForFcl) {
  const collision::RobotCollisionModel model = PandaCollision();
  auto checker =
      collision::CollisionChecker::Create(
          model, {collision::MakeBox("wall", Translation(Vec3(0.5, 0, 0.3)), Vec3(0.3, 0.04, 0.6))})
          .value();
  auto spheres = ArmConfigurationChecker::Create(checker).value();
  auto fcl = FclConfigurationChecker::Create(checker).value();
  Rng rng(12);
  int clear = 0;
  for (int t = 0; t < 300; ++t) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = rng.Uniform(spheres.lower()[j], spheres.upper()[j]);
    if (!spheres.StateValid(q)) continue;
    ++clear;
    EXPECT_TRUE(fcl.StateValid(q)) << q.transpose();
  }
  EXPECT_GT(clear, 50);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(7), b = a;
  b[0] = 1;
  EXPECT_EQ(fcl.SegmentStates(a, b), spheres.SegmentStates(a, b));
}

}  // namespace
}  // namespace autograsp::planning
