#pragma once
/// Following paper 000's smoothed hand path (bezier_path.h) with a 5-DOF arm:
/// the path (in the shoulder frame S) is sampled by arc length, each sample's
/// palm position and lower-arm direction solved by Arm5Ik seeded with the
/// previous sample's answer (continuous joint motion; a jump between IK
/// branches is an error), the wrist by one WristRule for the whole path (by
/// default: the hand's axis held toward where it points at the start, a
/// constant palm orientation as nearly as the lower arm allows), and the
/// samples timed along the path: the hand's speed at most max_hand_speed_m_s,
/// from rest to rest with at most max_hand_acceleration_m_s2 along the path,
/// and slowed wherever a joint would exceed its speed limit. The result is a
/// JointTrajectory (cubic Hermite through the samples' q and qd) that the
/// joint controllers follow (control/joint_controller.h).
#include <Eigen/Core>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/arm5_ik.h"
#include "autograsp/planning/bezier_path.h"
#include "autograsp/planning/joint_trajectory.h"

namespace autograsp::planning {

/// Options of FollowArmPath.
struct ArmPathFollowOptions {
  double max_hand_speed_m_s = 0.1;          ///< palm speed along the path, m/s, in (0, 2]
  double max_hand_acceleration_m_s2 = 0.2;  ///< along the path, m/s^2, in (0, 20]
  double sample_spacing_m = 0.002;          ///< arc length between IK samples, m, in (0, 0.05]
  /// Joint speed limits, rad/s (> 0, one per joint); empty: none. The path is
  /// timed to velocity_margin of them at the samples (the Hermite curve
  /// between samples may overshoot its samples' speeds slightly).
  Eigen::VectorXd max_joint_velocity_rad_s;
  double velocity_margin = 0.95;  ///< in (0, 1]
  /// Largest change of any joint between neighbouring samples, rad, > 0: more
  /// is a jump between IK branches (kNoSolution).
  double max_joint_step_rad = 0.1;
  /// How fast the direction task may move the joints in the palm's null
  /// space (the elbow's swivel about the shoulder-wrist line), rad per metre
  /// of path, > 0: each sample's IK runs in path mode with
  /// Arm5IkOptions::max_direction_motion_rad = this times the sample spacing.
  /// Where the direction-optimal swivel switches between local optima, the
  /// swivel then moves there continuously (the timing slows the hand where
  /// that passes a joint's speed limit) instead of jumping; the direction
  /// lags meanwhile (max_direction_error_rad bounds it). Infinity: unbounded
  /// (the direction as near as possible at every sample; may jump).
  double direction_motion_rad_per_m = 10.0;
  /// The largest palm residual a sample's IK may leave, m, in (0, 0.002):
  /// where the path runs along the joint limits (two joints at a limit leave
  /// too few to hold the palm exactly) the IK's least residual within the
  /// limits is accepted up to this; elsewhere the palm is exact.
  double max_palm_error_m = 0.001;
  /// When true the wrist rule is kHandAxisToward with `wrist.hand_axis_T`
  /// held toward the direction it has at q_start; otherwise `wrist` as given.
  bool hold_start_hand_axis = true;
  WristRule wrist;
  /// IK per sample (its max_direction_error_rad is not used: every sample
  /// accepts the continuous solution that reaches the palm; see below).
  Arm5IkOptions ik;
  /// The largest angle between the lower arm and the path's direction at a
  /// sample, rad, in (0, pi]: the map's directions are binned (about 9 deg
  /// apart) and the path interpolates between them, so the palm is followed
  /// exactly and the direction as nearly as the arm allows.
  double max_direction_error_rad = 0.6;
  /// The palm at q_start must be within this of the path's start, m, > 0.
  double start_tolerance_m = 0.002;
  /// kInvalidInput naming the first bad field (the joint limits' size is
  /// checked against the arm by FollowArmPath).
  Status Check() const;
};

/// The timed joint motion and how well it follows the path.
struct ArmPathTrajectory {
  JointTrajectory trajectory;          ///< every joint of the arm, t from 0 s
  std::vector<double> s_m;             ///< arc length of each trajectory sample, m
  double max_position_error_m = 0;     ///< largest IK palm residual at a sample, m
  double max_direction_error_rad = 0;  ///< largest lower-arm residual at a sample, rad
  double max_wrist_error_rad = 0;      ///< largest wrist-rule residual at a sample, rad
  double duration_s = 0;
};

/// Follows `path_S` (positions and directions in S; a path without
/// directions is an error) from `q_start` (all joints, rad). Errors:
/// kInvalidInput for bad options, a path without length or directions, a
/// q_start that is not finite, outside the limits or whose palm is farther
/// than start_tolerance_m from the path's start; kNoSolution naming the arc
/// length and the IK's message when a sample cannot be solved or jumps. A
/// q_start of the wrong size throws UsageError.
Result<ArmPathTrajectory> FollowArmPath(
    const Arm5Ik& ik, const BezierPath& path_S, const Eigen::VectorXd& q_start,
    const ArmPathFollowOptions& options = ArmPathFollowOptions());

}  // namespace autograsp::planning
