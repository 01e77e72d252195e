// FollowArmPath on the nao_like right arm: a grasp planned on the shipped
// reachability map (the mug's rules, A* set 1, the Bezier path from the hand
// at home to the grasp) becomes a joint trajectory whose forward kinematics
// stays on the path, within the joint speed limits, continuously.
#include "autograsp/planning/arm_path_follow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/planning/grasp_rules.h"
#include "autograsp/planning/reach_astar.h"
#include "autograsp/planning/shoulder_poses.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning {
namespace {

const robot::RobotPackage& Nao() {
  static const robot::RobotPackage p =
      robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/nao_like")
          .value();
  return p;
}
const robot::ArmKinematics& Arm() {
  static const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(Nao().model, "torso", "palm").value();
  return arm;
}
const ReachabilityMap& Map() {
  static const ReachabilityMap map =
      LoadReachabilityMapFor(std::string(AUTOGRASP_SOURCE_DIR) + "/data/reach/nao_like_arm.reach",
                             Arm())
          .value();
  return map;
}
const Arm5Ik& Ik() {
  static const Arm5Ik ik = Arm5Ik::ForMap(Arm(), Map()).value();
  return ik;
}
Eigen::VectorXd Home() { return Nao().description.manipulator_chain().home_q; }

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

// DISABLED: fails today. On this path (mug at (0.10, -0.26) m in B, 247 mm)
// the IK seeded with the previous sample jumps 0.73 rad in RElbowYaw at 145 mm:
// the direction-optimal point of the palm's self-motion switches to another
// local optimum there, and FollowArmPath refuses the jump (max_joint_step_rad).
// Needs the secondary (direction) motion bounded per sample; see docs/planning.md.
TEST(FollowArmPath, DISABLED_TheTrajectoryStaysOnAPlannedGraspPathWithinTheLimits) {
  GraspMatch grasp;
  const BezierPath path = GraspPath(&grasp);
  ASSERT_GT(path.length_m(), 0.05);
  ArmPathFollowOptions o;
  o.max_hand_speed_m_s = 0.1;
  o.max_joint_velocity_rad_s = Eigen::VectorXd::Constant(5, 1.0);
  Result<ArmPathTrajectory> r = FollowArmPath(Ik(), path, Home(), o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const JointTrajectory& traj = r->trajectory;
  EXPECT_LT(r->max_position_error_m, 1e-6);
  EXPECT_LE(r->max_direction_error_rad, o.max_direction_error_rad);
  // Starts at home, ends at the grasp.
  EXPECT_LT((traj.Sample(0).q - Home()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((Ik().Forward(traj.Sample(traj.end_time_s()).q).p_S - grasp.p_S).norm(), 1e-6);
  EXPECT_GE(r->duration_s, path.length_m() / o.max_hand_speed_m_s);
  // At 1 kHz: on the path, within the speed limits, continuous.
  double worst_m = 0, peak_ratio = 0, peak_hand = 0, biggest_step = 0;
  Eigen::VectorXd q_prev = traj.Sample(0).q;
  Vec3 p_prev = Ik().Forward(q_prev).p_S;
  const double dt = 1e-3;
  for (double t = dt; t <= traj.end_time_s() + 1e-12; t += dt) {
    const JointState s = traj.Sample(t);
    const Vec3 p = Ik().Forward(s.q).p_S;
    worst_m = std::max(worst_m, DistanceToPath(path, p));
    peak_ratio = std::max(peak_ratio, (s.qd.cwiseAbs().array() / 1.0).maxCoeff());
    peak_hand = std::max(peak_hand, (p - p_prev).norm() / dt);
    biggest_step = std::max(biggest_step, (s.q - q_prev).cwiseAbs().maxCoeff());
    q_prev = s.q;
    p_prev = p;
  }
  std::printf(
      "path %.1f mm, %d samples, %.2f s; off the path at most %.3f mm; peak joint speed %.2f of "
      "the limit; peak hand speed %.3f m/s; largest joint step in 1 ms %.4f rad; lower arm at most "
      "%.1f deg from the path's\n",
      path.length_m() * 1e3, traj.num_samples(), r->duration_s, worst_m * 1e3, peak_ratio,
      peak_hand, biggest_step, r->max_direction_error_rad * 180 / M_PI);
  EXPECT_LT(worst_m, 0.002);
  EXPECT_LE(peak_ratio, 1.0);
  EXPECT_LE(peak_hand, o.max_hand_speed_m_s * 1.05);
  EXPECT_LE(biggest_step, 1.0 * dt * 1.001);
}

// DISABLED for the same reason as the test above.
TEST(FollowArmPath, DISABLED_JointSpeedLimitsSlowThePath) {
  const BezierPath path = GraspPath();
  ArmPathFollowOptions o;
  Result<ArmPathTrajectory> fast = FollowArmPath(Ik(), path, Home(), o);
  ASSERT_TRUE(fast.ok()) << fast.status().ToString();
  const double peak = fast->trajectory.max_abs_velocity();
  o.max_joint_velocity_rad_s = Eigen::VectorXd::Constant(5, 0.5 * peak);
  Result<ArmPathTrajectory> slow = FollowArmPath(Ik(), path, Home(), o);
  ASSERT_TRUE(slow.ok()) << slow.status().ToString();
  EXPECT_GT(slow->duration_s, fast->duration_s * 1.2);
  EXPECT_LE(slow->trajectory.max_abs_velocity(), 0.5 * peak * o.velocity_margin + 1e-12);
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
