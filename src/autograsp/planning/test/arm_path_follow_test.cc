// FollowArmPath on the nao_like right arm: a short path from the hand at home
// becomes a joint trajectory whose forward kinematics stays on the path,
// within the joint speed limits, continuously; errors on a path planned on the
// shipped reachability map (the mug's rules, A* set 1). Following the planned
// grasp paths themselves is not solved yet (docs/planning.md: 17 of 48 drawn
// like eval reach-plan follow; the rest leave the arm's joint limits or jump
// near the grasp), so no test asserts it.
#include "autograsp/planning/arm_path_follow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/planning/grasp_rules.h"
#include "autograsp/planning/reach_astar.h"
#include "autograsp/planning/shoulder_poses.h"
#include "autograsp/planning/test/nao_arm_test_util.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning {
namespace {

using testing::Arm;
using testing::Home;
using testing::Ik;
using testing::Map;
using testing::Nao;

/// The path from the hand at home to the best grasp of a mug standing on the
/// table in B (the nao_mug scene's table top is 0.032 m above the pelvis),
/// handle toward the right hand, standing: A* set 1 with the mug as the
/// obstacle and two fingers opened around it (as eval reach-plan), the end
/// waypoints replaced by the hand's and the grasp's exact positions and
/// directions. The mug is placed at the first point of a 2 cm raster over
/// eval reach-plan's region (x 0.08-0.28, y -0.26-0.04 m) that is clear of
/// the fingers at home and has a grasp and a path.
BezierPath GraspPath(GraspMatch* grasp = nullptr) {
  std::vector<ShoulderPose> stand;
  const std::vector<ShoulderPose> poses = ShoulderPoses(Nao(), Map()).value();
  for (const ShoulderPose& p : poses)
    if (p.name == "stand") stand.push_back(p);
  EXPECT_EQ(stand.size(), 1u);
  const double radius = 0.0375, height = 0.095;
  const Arm5HandState hand = Ik().Forward(Home());
  const Vec3 hand_B = stand[0].X_B_S * hand.p_S;
  ReachAStarOptions o = ReachAStarOptions::Preset(ReachCostPreset::kSet1Homogeneous);
  o.fingers.count = 2;
  o.fingers.length_m = 0.06;
  o.fingers.radius_m = 0.008;
  o.fingers.spread_m = radius + o.fingers.radius_m + 0.005;
  o.direction_reference = DirectionReference::kBlend;
  const double clear = radius + o.fingers.length_m + o.fingers.spread_m + o.fingers.radius_m;
  for (double x = 0.08; x <= 0.28 + 1e-9; x += 0.02) {
    for (double y = -0.26; y <= 0.04 + 1e-9; y += 0.02) {
      Pose X_B_O = Pose::Identity();
      X_B_O.translation() = Vec3(x, y, 0.032);
      X_B_O.linear() = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
      if ((hand_B - X_B_O.translation()).head<2>().norm() <= clear) continue;
      Result<GraspMatch> match =
          MatchGraspRules(Map(), stand, MugGraspRules(radius, height), X_B_O);
      if (!match.ok()) continue;
      const Pose X_S_O = stand[0].X_B_S.inverse() * X_B_O;
      ReachQuery query;
      query.p_hand_S = hand.p_S;
      query.d_hand_S = hand.d_S;
      query.p_grasp_S = match->p_S;
      query.d_grasp_S = match->d_S;
      Result<ReachPlan> plan = PlanReach(
          Map().grid, query, {VerticalCylinder("mug", X_S_O.translation(), height, radius)}, o);
      if (!plan.ok()) continue;
      std::vector<Vec3> p, d;
      for (const ReachWaypoint& w : plan->waypoints) {
        p.push_back(w.p_S);
        d.push_back(w.d_S);
      }
      if (p.size() < 2) continue;
      p.front() = hand.p_S;
      d.front() = hand.d_S;
      p.back() = match->p_S;
      d.back() = match->d_S;
      Result<BezierPath> path = BezierPath::Create(p, d);
      if (!path.ok()) continue;
      if (grasp) *grasp = *match;
      std::printf("mug at (%.2f, %.2f) m in B, rule %d, %zu waypoints\n", x, y, match->rule,
                  p.size());
      return *path;
    }
  }
  ADD_FAILURE() << "no mug position with a grasp and a path";
  return BezierPath::Create({hand.p_S}, {hand.d_S}).value();
}

/// Distance from p_S to the path, by a dense sampling (0.1 mm), m.
double DistanceToPath(const BezierPath& path, const Vec3& p_S) {
  double best = 1e9;
  const int n = static_cast<int>(path.length_m() / 1e-4) + 1;
  for (int i = 0; i <= n; ++i)
    best = std::min(best, (path.PositionAtArcLength(path.length_m() * i / n) - p_S).norm());
  return best;
}

// A short straight path from the hand at home (4 cm forward and down, the
// lower arm's direction held), where the arm stays clear of its limits: on
// the path within 2 mm at 1 kHz, within the joint speed limits, continuous.
// (The planned grasp paths are not followed yet: see docs/planning.md.)
TEST(FollowArmPath, AShortPathFromHomeStaysOnThePathWithinTheLimits) {
  const Arm5HandState h = Ik().Forward(Home());
  const BezierPath path =
      BezierPath::Create({h.p_S, h.p_S + Vec3(0.03, 0, -0.025)}, {h.d_S, h.d_S}).value();
  ArmPathFollowOptions o;
  o.max_joint_velocity_rad_s = Eigen::VectorXd::Constant(5, 1.0);
  Result<ArmPathTrajectory> r = FollowArmPath(Ik(), path, Home(), o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const JointTrajectory& traj = r->trajectory;
  EXPECT_LE(r->max_position_error_m, o.max_palm_error_m);
  EXPECT_LT((traj.Sample(0).q - Home()).cwiseAbs().maxCoeff(), 1e-6);
  double worst_m = 0, peak_speed = 0, biggest_step = 0;
  Eigen::VectorXd q_prev = traj.Sample(0).q;
  const double dt = 1e-3;
  for (double t = dt; t <= traj.end_time_s() + 1e-12; t += dt) {
    const JointState s = traj.Sample(t);
    worst_m = std::max(worst_m, DistanceToPath(path, Ik().Forward(s.q).p_S));
    peak_speed = std::max(peak_speed, s.qd.cwiseAbs().maxCoeff());
    biggest_step = std::max(biggest_step, (s.q - q_prev).cwiseAbs().maxCoeff());
    q_prev = s.q;
  }
  std::printf(
      "off the path at most %.3f mm, peak joint speed %.2f rad/s, lower arm at most %.1f deg "
      "from the path's\n",
      worst_m * 1e3, peak_speed, r->max_direction_error_rad * 180 / M_PI);
  EXPECT_LT(worst_m, 0.002);
  EXPECT_LE(peak_speed, 1.0);
  EXPECT_LE(biggest_step, 1.0 * dt * 1.001);
  // Path mode's option is checked.
  o.direction_motion_rad_per_m = 0;
  EXPECT_EQ(FollowArmPath(Ik(), path, Home(), o).status().code(), StatusCode::kInvalidInput);
}

TEST(FollowArmPath, ErrorsNameTheProblem) {
  const BezierPath path = GraspPath();
  ArmPathFollowOptions o;
  // Not starting at the hand.
  Eigen::VectorXd q = Home();
  q[0] += 0.2;
  Result<ArmPathTrajectory> r = FollowArmPath(Ik(), path, q, o);
  ASSERT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("first waypoint"), std::string::npos);
  // No directions.
  const Arm5HandState h = Ik().Forward(Home());
  BezierPath bare = BezierPath::Create({h.p_S, h.p_S + Vec3(0.02, 0, 0)}, {}).value();
  EXPECT_EQ(FollowArmPath(Ik(), bare, Home(), o).status().code(), StatusCode::kInvalidInput);
  // Out of reach along the way.
  BezierPath far = BezierPath::Create({h.p_S, h.p_S + Vec3(0.15, 0, 0)}, {h.d_S, h.d_S}).value();
  r = FollowArmPath(Ik(), far, Home(), o);
  ASSERT_EQ(r.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(r.status().message().find("along the path"), std::string::npos) << r.status().message();
  // Options.
  o.max_hand_speed_m_s = 0;
  EXPECT_EQ(FollowArmPath(Ik(), path, Home(), o).status().code(), StatusCode::kInvalidInput);
  o = ArmPathFollowOptions();
  o.max_joint_velocity_rad_s = Eigen::VectorXd::Constant(4, 1.0);
  EXPECT_EQ(FollowArmPath(Ik(), path, Home(), o).status().code(), StatusCode::kInvalidInput);
  o = ArmPathFollowOptions();
  EXPECT_THROW(FollowArmPath(Ik(), path, Eigen::VectorXd::Zero(3), o), UsageError);
}

}  // namespace
}  // namespace autograsp::planning
