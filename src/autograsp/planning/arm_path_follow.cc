#include "autograsp/planning/arm_path_follow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "autograsp/common/check.h"

namespace autograsp::planning {

Status ArmPathFollowOptions::Check() const {
  std::ostringstream e;
  if (!(max_hand_speed_m_s > 0) || !(max_hand_speed_m_s <= 2))
    e << "max_hand_speed_m_s must be in (0, 2] m/s, got " << max_hand_speed_m_s;
  else if (!(max_hand_acceleration_m_s2 > 0) || !(max_hand_acceleration_m_s2 <= 20))
    e << "max_hand_acceleration_m_s2 must be in (0, 20] m/s^2, got " << max_hand_acceleration_m_s2;
  else if (!(sample_spacing_m > 0) || !(sample_spacing_m <= 0.05))
    e << "sample_spacing_m must be in (0, 0.05] m, got " << sample_spacing_m;
  else if (max_joint_velocity_rad_s.size() > 0 && !(max_joint_velocity_rad_s.array() > 0).all())
    e << "max_joint_velocity_rad_s must be > 0 rad/s for every joint";
  else if (max_joint_velocity_rad_s.size() > 0 && !max_joint_velocity_rad_s.allFinite())
    e << "max_joint_velocity_rad_s must be finite";
  else if (!(velocity_margin > 0) || !(velocity_margin <= 1))
    e << "velocity_margin must be in (0, 1], got " << velocity_margin;
  else if (!(max_joint_step_rad > 0) || !std::isfinite(max_joint_step_rad))
    e << "max_joint_step_rad must be > 0 rad, got " << max_joint_step_rad;
  else if (!(direction_motion_rad_per_m > 0))
    e << "direction_motion_rad_per_m must be > 0 rad/m, got " << direction_motion_rad_per_m;
  else if (!(max_palm_error_m > 0) || !(max_palm_error_m < 0.002))
    e << "max_palm_error_m must be in (0, 0.002) m, got " << max_palm_error_m;
  else if (!(max_direction_error_rad > 0) || !(max_direction_error_rad <= M_PI))
    e << "max_direction_error_rad must be in (0, pi] rad, got " << max_direction_error_rad;
  else if (!(start_tolerance_m > 0) || !std::isfinite(start_tolerance_m))
    e << "start_tolerance_m must be > 0 m, got " << start_tolerance_m;
  if (!e.str().empty()) return InvalidInput("ArmPathFollowOptions: " + e.str());
  if (Status s = wrist.Check(); !s.ok())
    return InvalidInput("ArmPathFollowOptions: " + s.message());
  if (Status s = ik.Check(); !s.ok()) return InvalidInput("ArmPathFollowOptions: " + s.message());
  return Status::Ok();
}

Result<ArmPathTrajectory> FollowArmPath(const Arm5Ik& ik, const BezierPath& path_S,
                                        const Eigen::VectorXd& q_start,
                                        const ArmPathFollowOptions& options) {
  const robot::ArmKinematics& arm = ik.arm();
  const int n = arm.num_joints();
  if (q_start.size() != n)
    throw UsageError("FollowArmPath: q_start has " + std::to_string(q_start.size()) +
                     " entries, the arm has " + std::to_string(n) + " joints");
  if (Status s = options.Check(); !s.ok()) return s;
  if (options.max_joint_velocity_rad_s.size() != 0 && options.max_joint_velocity_rad_s.size() != n)
    return InvalidInput("FollowArmPath: max_joint_velocity_rad_s has " +
                        std::to_string(options.max_joint_velocity_rad_s.size()) +
                        " entries, the arm has " + std::to_string(n) + " joints");
  const double length = path_S.length_m();
  if (!(length > 1e-9)) return InvalidInput("FollowArmPath: the path has no length");
  if (path_S.Direction(0).squaredNorm() == 0)
    return InvalidInput("FollowArmPath: the path has no lower-arm directions");
  if (!q_start.allFinite()) return InvalidInput("FollowArmPath: q_start is not finite");
  if (!arm.WithinLimits(q_start, 1e-9))
    return InvalidInput("FollowArmPath: q_start is outside the joint limits");
  const Arm5HandState h0 = ik.Forward(q_start);
  const double start_gap = (h0.p_S - path_S.Position(0)).norm();
  if (start_gap > options.start_tolerance_m) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "FollowArmPath: the path starts %.1f mm from the palm at q_start (allowed %.1f "
                  "mm): replace its first waypoint by the hand's position",
                  start_gap * 1e3, options.start_tolerance_m * 1e3);
    return InvalidInput(b);
  }
  WristRule rule = options.wrist;
  if (options.hold_start_hand_axis) {
    rule.kind = WristRuleKind::kHandAxisToward;
    rule.toward_S = h0.R_S_T * rule.hand_axis_T.normalized();
  }

  // Samples by arc length, each solved from the previous one.
  const int num = std::max(3, static_cast<int>(std::ceil(length / options.sample_spacing_m)) + 1);
  const double ds = length / (num - 1);
  struct {
    std::vector<double> s_m;
    double max_position_error_m = 0, max_direction_error_rad = 0, max_wrist_error_rad = 0;
  } out;
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(num);
  out.s_m.reserve(num);
  // Each sample accepts any lower-arm direction, so that the attempt from the
  // previous sample (the continuous one) wins whenever the palm is reached;
  // the direction is bounded over the path below.
  Arm5IkOptions ik_options = options.ik;
  ik_options.max_direction_error_rad = M_PI;
  // Path mode: the swivel moves at most this far per sample (see the option).
  ik_options.max_direction_motion_rad = options.direction_motion_rad_per_m * ds;
  ik_options.max_position_error_m = options.max_palm_error_m;
  Eigen::VectorXd seed = q_start;
  for (int i = 0; i < num; ++i) {
    const double s = i == num - 1 ? length : i * ds;
    Arm5Target t;
    t.p_S = path_S.PositionAtArcLength(s);
    t.d_S = path_S.DirectionAtArcLength(s);
    t.wrist = rule;
    Result<Arm5IkSolution> sol = ik.Solve(t, seed, ik_options);
    char where[80];
    std::snprintf(where, sizeof where,
                  "FollowArmPath: at %.1f mm of %.1f mm along the path: ", s * 1e3, length * 1e3);
    if (!sol.ok()) return Status(sol.status().code(), where + sol.status().message());
    const double jump = (sol->q - seed).cwiseAbs().maxCoeff();
    if (jump > options.max_joint_step_rad) {
      char b[240];
      int j = 0;
      (sol->q - seed).cwiseAbs().maxCoeff(&j);
      std::snprintf(b, sizeof b,
                    "%sjoint '%s' jumps %.3f rad from the previous sample (allowed %.3f): the IK "
                    "changed branches",
                    where, arm.joint_names()[j].c_str(), jump, options.max_joint_step_rad);
      return NoSolution(b);
    }
    if (sol->direction_error_rad > options.max_direction_error_rad) {
      char b[200];
      std::snprintf(b, sizeof b,
                    "%sthe lower arm is %.1f deg from the path's direction (allowed %.1f deg)",
                    where, sol->direction_error_rad * 180 / M_PI,
                    options.max_direction_error_rad * 180 / M_PI);
      return NoSolution(b);
    }
    out.max_position_error_m = std::max(out.max_position_error_m, sol->position_error_m);
    out.max_direction_error_rad = std::max(out.max_direction_error_rad, sol->direction_error_rad);
    out.max_wrist_error_rad = std::max(out.max_wrist_error_rad, sol->wrist_error_rad);
    qs.push_back(sol->q);
    out.s_m.push_back(s);
    seed = sol->q;
  }

  // dq/ds by central differences (one-sided at the ends), rad/m.
  std::vector<Eigen::VectorXd> dq_ds(num);
  for (int i = 0; i < num; ++i) {
    const int a = std::max(0, i - 1), b = std::min(num - 1, i + 1);
    dq_ds[i] = (qs[b] - qs[a]) / (out.s_m[b] - out.s_m[a]);
  }
  // The speed along the path: capped by the hand's and the joints' limits,
  // then from rest to rest within the path acceleration (forward and backward
  // passes: v_(i+1)^2 <= v_i^2 + 2 a ds).
  std::vector<double> v(num, options.max_hand_speed_m_s);
  if (options.max_joint_velocity_rad_s.size() == n) {
    for (int i = 0; i < num; ++i)
      for (int j = 0; j < n; ++j)
        if (std::fabs(dq_ds[i][j]) > 1e-12)
          v[i] = std::min(v[i], options.velocity_margin * options.max_joint_velocity_rad_s[j] /
                                    std::fabs(dq_ds[i][j]));
  }
  const double a = options.max_hand_acceleration_m_s2;
  v.front() = 0;
  v.back() = 0;
  for (int i = 0; i + 1 < num; ++i)
    v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * a * (out.s_m[i + 1] - out.s_m[i])));
  for (int i = num - 1; i > 0; --i)
    v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + 2 * a * (out.s_m[i] - out.s_m[i - 1])));
  // Times: constant path acceleration between samples.
  std::vector<double> times(num, 0.0);
  std::vector<Eigen::VectorXd> qds(num);
  for (int i = 0; i < num; ++i) {
    if (i > 0) times[i] = times[i - 1] + 2 * (out.s_m[i] - out.s_m[i - 1]) / (v[i - 1] + v[i]);
    qds[i] = dq_ds[i] * v[i];
  }
  Result<JointTrajectory> traj = JointTrajectory::Create(times, qs, qds);
  if (!traj.ok()) return Internal("FollowArmPath: " + traj.status().message());
  return ArmPathTrajectory{std::move(traj).value(),  std::move(out.s_m),
                           out.max_position_error_m, out.max_direction_error_rad,
                           out.max_wrist_error_rad,  times.back()};
}

}  // namespace autograsp::planning
