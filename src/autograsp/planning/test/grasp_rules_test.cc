// Grasp rules matched to a reachability map (paper 000, IV-C) on maps built
// by hand, where the right answer is known: the one cell and direction that
// fit a rule's cone, the better cell of two, the shoulder pose that brings the
// rule's hand position into the map.
#include "autograsp/planning/grasp_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/planning/sphere_directions.h"

namespace autograsp::planning {
namespace {

/// A 10 x 10 x 10 map of 2 cm cells centred on S's origin, empty, with the
/// 64-point spiral as its directions.
ReachabilityMap EmptyMap() {
  ReachabilityMap map;
  map.chain = "arm";
  map.options.num_directions = 64;
  map.options.well_min_directions = 3;
  map.options.less_well_min_directions = 2;
  ReachGrid& g = map.grid;
  g.nx = g.ny = g.nz = 10;
  g.cell_m = 0.02;
  g.origin_S = Vec3::Constant(-0.1);
  g.cells.assign(1000, DirectionSet{});
  g.directions_S = SaffKuijlaarsSpiral(64);
  map.ClassifyCells();
  return map;
}

int CellAt(const ReachabilityMap& map, const Vec3& p_S) {
  std::array<int, 3> ijk;
  EXPECT_TRUE(map.grid.CellOf(p_S, &ijk));
  return map.grid.Index(ijk[0], ijk[1], ijk[2]);
}

TEST(MugGraspRules, SideGraspsAwayFromTheHandleAndTheHandle) {
  const auto rules = MugGraspRules(0.04, 0.1, 0.01, 0.025);
  ASSERT_EQ(rules.size(), 10u);  // 60, 90, ..., 300 degrees and the handle
  for (const GraspRule& r : rules) {
    EXPECT_TRUE(r.Check().ok()) << r.name;
    EXPECT_NEAR(r.p_O.z(), 0.05, 1e-12) << r.name;
    EXPECT_NEAR(r.d_O.norm(), 1, 1e-12);
    if (r.name == "handle") {
      EXPECT_TRUE(r.p_O.isApprox(Vec3(0.065, 0, 0.05)));
      EXPECT_TRUE(r.d_O.isApprox(-Vec3::UnitX()));
    } else {
      // On a circle of radius + clearance, the lower arm pointing at the axis.
      EXPECT_NEAR(r.p_O.head<2>().norm(), 0.05, 1e-12) << r.name;
      EXPECT_NEAR(r.d_O.dot(-r.p_O.head<2>().normalized().homogeneous()), 1, 1e-9) << r.name;
      EXPECT_GT(std::acos(r.p_O.x() / 0.05), M_PI / 4 - 1e-9) << r.name;  // clear of the handle
    }
  }
}

TEST(MatchGraspRules, PicksTheCellAndDirectionInTheRulesCone) {
  ReachabilityMap map = EmptyMap();
  GraspRule rule;
  rule.name = "r";
  rule.p_O = Vec3(0.03, 0, 0);
  rule.d_O = -Vec3::UnitX();
  rule.max_angle_rad = 0.5;
  const std::vector<ShoulderPose> at_origin = {{"stand", Eigen::VectorXd(), Pose::Identity()}};
  const Pose X_B_O = Translation(Vec3(0.01, 0.01, 0.01));
  const int cell = CellAt(map, Vec3(0.04, 0.01, 0.01));
  // Only a direction outside the cone: no match.
  const SphereDirections dirs(64);
  map.grid.cells[cell].set(dirs.Nearest(Vec3::UnitX()));
  map.ClassifyCells();
  auto none = MatchGraspRules(map, at_origin, {rule}, X_B_O);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNoSolution);
  // One inside: that one.
  const int inside = dirs.Nearest(Vec3(-1, 0.2, 0));
  map.grid.cells[cell].set(inside);
  map.ClassifyCells();
  auto m = MatchGraspRules(map, at_origin, {rule}, X_B_O);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_EQ(m->cell, cell);
  EXPECT_EQ(m->direction, inside);
  EXPECT_TRUE(m->p_S.isApprox(Vec3(0.04, 0.01, 0.01)));
  EXPECT_NEAR(m->angle_rad, std::acos(dirs.point(inside).dot(-Vec3::UnitX())), 1e-12);
  EXPECT_EQ(m->quality, ReachQuality::kLessWell);  // two directions
}

TEST(MatchGraspRules, PrefersTheBetterCellAndFindsThePoseThatReachesIt) {
  ReachabilityMap map = EmptyMap();
  const SphereDirections dirs(64);
  GraspRule left{"left", Vec3(0, 0.05, 0), -Vec3::UnitY(), 0.6};
  GraspRule right{"right", Vec3(0, -0.05, 0), Vec3::UnitY(), 0.6};
  // The left rule's cell is reached badly, the right one's well.
  const int lc = CellAt(map, Vec3(0, 0.05, 0) + Vec3(0.001, 0.001, 0.001));
  const int rc = CellAt(map, Vec3(0, -0.05, 0) + Vec3(0.001, 0.001, 0.001));
  map.grid.cells[lc].set(dirs.Nearest(-Vec3::UnitY()));
  for (const Vec3& d : {Vec3(0, 1, 0), Vec3(0.5, 1, 0), Vec3(-0.5, 1, 0)})
    map.grid.cells[rc].set(dirs.Nearest(d));
  ASSERT_EQ(map.grid.cells[rc].count(), 3);
  map.ClassifyCells();
  const Pose X_B_O = Translation(Vec3(0.001, 0.001, 0.001));
  const std::vector<ShoulderPose> one = {{"stand", Eigen::VectorXd(), Pose::Identity()}};
  auto m = MatchGraspRules(map, one, {left, right}, X_B_O);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->rule, 1);
  EXPECT_EQ(m->quality, ReachQuality::kWell);
  // The object 0.3 m away: out of the map at the first pose, in it at a
  // second pose whose shoulder sits 0.3 m along x.
  const Pose far = Translation(Vec3(0.301, 0.001, 0.001));
  const std::vector<ShoulderPose> two = {
      {"stand", Eigen::VectorXd(), Pose::Identity()},
      {"moved", Eigen::VectorXd(), Translation(Vec3(0.3, 0, 0))}};
  auto moved = MatchGraspRules(map, two, {left, right}, far);
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved->pose, 1);
  EXPECT_EQ(moved->rule, 1);
  EXPECT_FALSE(MatchGraspRules(map, one, {left, right}, far).ok());
  // Bad input.
  Pose nan = X_B_O;
  nan.translation().x() = NAN;
  EXPECT_EQ(MatchGraspRules(map, one, {left}, nan).status().code(), StatusCode::kInvalidInput);
  GraspRule zero = left;
  zero.d_O = Vec3::Zero();
  EXPECT_EQ(MatchGraspRules(map, one, {zero}, X_B_O).status().code(), StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace autograsp::planning
