// Tests of TransitPath: the straight line when the hand clears every
// obstacle, up-across-down over one it would hit (checked point by point
// against HandOverlaps along the returned path), obstacles at the ends left
// out, bad input.
#include "autograsp/planning/transit_path.h"

#include <gtest/gtest.h>

namespace autograsp::planning {
namespace {

Pose At(double x, double y, double z) { return Translation(Vec3(x, y, z)); }

TransitObstacle Column(const std::string& name, double x, double y, double height) {
  return {name, Vec3(x, y, height / 2), 0.04, height};
}

/// How many samples of the path (every 5 ms) have the hand overlapping an obstacle.
int OverlapCount(const CartesianPath& path, const std::vector<TransitObstacle>& obstacles,
                 const TransitOptions& o) {
  int overlaps = 0;
  for (double t = 0; t <= path.duration_s(); t += 0.005) {
    const Vec3 p = path.PoseAt(t).translation();
    for (const TransitObstacle& ob : obstacles) overlaps += HandOverlaps(p, ob, o) ? 1 : 0;
  }
  return overlaps;
}

TEST(TransitPath, StraightLineWhenTheHandClearsEverything) {
  const std::vector<TransitObstacle> obstacles{Column("low", 0.5, 0.0, 0.05),
                                               Column("aside", 0.5, 0.5, 0.4)};
  Result<TransitPlan> plan = TransitPath("move", At(0.3, 0, 0.2), At(0.7, 0, 0.2), obstacles);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  EXPECT_TRUE(plan->avoided.empty());
  ASSERT_EQ(plan->path.segments().size(), 1u);
  EXPECT_EQ(plan->path.segments()[0].name, "move");
  EXPECT_EQ(OverlapCount(plan->path, obstacles, {}), 0);
}

TEST(TransitPath, GoesOverATallObstacleInTheWayAndNeverThroughIt) {
  const TransitOptions o;
  const std::vector<TransitObstacle> obstacles{Column("tall", 0.5, 0.02, 0.3),
                                               Column("low", 0.6, -0.03, 0.1)};
  const Pose start = At(0.3, 0, 0.2), goal = At(0.75, 0, 0.15);
  // The straight line would hit both.
  int straight_hits = 0;
  for (int k = 0; k <= 100; ++k) {
    const Vec3 p = start.translation() + (goal.translation() - start.translation()) * k / 100.0;
    for (const TransitObstacle& ob : obstacles) straight_hits += HandOverlaps(p, ob, o) ? 1 : 0;
  }
  ASSERT_GT(straight_hits, 0);
  Result<TransitPlan> plan = TransitPath("move", start, goal, obstacles, o);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  EXPECT_EQ(plan->avoided, (std::vector<std::string>{"tall", "low"}));
  // Over the tallest: G's lowest point of the hand above its top + clearance.
  EXPECT_NEAR(plan->via_height_m, 0.3 + o.clearance_m + o.hand_below_m + 1e-3, 1e-12);
  ASSERT_EQ(plan->path.segments().size(), 3u);
  EXPECT_EQ(plan->path.segments()[0].name, "move_up");
  EXPECT_EQ(plan->path.segments()[1].name, "move_across");
  EXPECT_EQ(plan->path.segments()[2].name, "move_down");
  EXPECT_TRUE(plan->path.end_pose().isApprox(goal, 1e-12));
  EXPECT_EQ(OverlapCount(plan->path, obstacles, o), 0);
}

TEST(TransitPath, ObstaclesAtTheStartOrGoalAreLeftOut) {
  // The goal is a pre-grasp right over an item: the item is not in the way.
  const std::vector<TransitObstacle> obstacles{Column("item", 0.7, 0, 0.3)};
  Result<TransitPlan> plan = TransitPath("move", At(0.3, 0, 0.2), At(0.7, 0, 0.2), obstacles);
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->avoided.empty());
}

TEST(TransitPath, BadInputIsAnError) {
  TransitOptions o;
  o.hand_radius_m = -1;
  EXPECT_EQ(TransitPath("m", At(0, 0, 0), At(1, 0, 0), {}, o).status().code(),
            StatusCode::kInvalidInput);
  Pose nan = At(0, 0, 0);
  nan.translation().x() = std::nan("");
  EXPECT_EQ(TransitPath("m", nan, At(1, 0, 0), {}).status().code(), StatusCode::kInvalidInput);
  TransitObstacle bad = Column("bad", 0.5, 0, 0.2);
  bad.p_center.y() = std::nan("");
  Result<TransitPlan> r = TransitPath("m", At(0, 0, 0.1), At(1, 0, 0.1), {bad});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("bad"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::planning
