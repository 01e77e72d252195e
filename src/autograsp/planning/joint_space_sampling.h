#pragma once
/// SampleIntoJointSpace: turns a CartesianPath of tool poses X_TG into a
/// JointTrajectory of an arm, checking everything that would stop the motion
/// before anything moves: reachability (IK), joint limits with a margin, joint
/// steps between samples (no IK branch flips) and joint velocities. A segment
/// too fast for a joint's speed limit is slowed down (time-scaled) rather than
/// refused; the arm's redundancy (self-motion) drifts toward a preferred
/// posture as the tool travels.
///
/// Frames: the path's poses are X_TG (tool G in table T). The arm's kinematics
/// give X_RP (tip frame P of the chain in its root R, e.g. R = base B, P =
/// r_grip). Options give X_RT (the table in the root, e.g. X_BT from
/// calibration) and X_PG (the tool in the tip; identity when the chain's tip is
/// the tool itself). The IK target of a sample is X_RP = X_RT * X_TG * X_PG^-1.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/cartesian_path.h"
#include "autograsp/planning/joint_trajectory.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"

namespace autograsp::planning {

/// Options of SampleIntoJointSpace.
struct SampleOptions {
  /// Largest sample spacing, s, > 0. Each segment is cut into
  /// ceil(duration / dt_s) equal steps, so segment joins are samples.
  double dt_s = 0.02;
  /// Table frame T in the chain's root frame R.
  Pose X_RT = Pose::Identity();
  /// Tool frame G in the chain's tip frame P.
  Pose X_PG = Pose::Identity();
  /// Every sample must keep each joint at least this far inside its limits,
  /// rad (or m), >= 0.
  double joint_limit_margin_rad = 0.02;
  /// Largest |q_i(k) - q_i(k-1)| between consecutive samples (and from
  /// q_start to the first sample), rad (or m), > 0. A larger step is an IK
  /// branch flip.
  double max_joint_step_rad = 0.1;
  /// Joint velocity limit applied to every joint, rad/s (or m/s), > 0.
  double max_joint_velocity_radps = 1.5;
  /// Per-joint velocity limits, rad/s; overrides the scalar when non-empty
  /// (size must be the arm's num_joints(), entries > 0).
  Eigen::VectorXd max_joint_velocities_radps;
  /// Time scaling. The path's own timing is kept where every joint stays
  /// within its velocity limit; a segment whose peak |qd_i| / limit_i (J^+ V
  /// and the finite differences between samples, both at the path's timing)
  /// is r > 1 is slowed down uniformly by the factor r: its duration times r,
  /// its joint velocities over r, its geometry (the samples' q) unchanged, so
  /// its peak joint velocity equals the limit and it still starts and ends at
  /// rest. Largest factor allowed, >= 1: a segment needing more is
  /// kLimitExceeded; at 20 the path runs through or next to a singularity
  /// (the joint speed J^+ V grows without bound there), where no timing
  /// keeps the segment's motion usable. 1 refuses every segment over a limit
  /// (no time scaling).
  double max_time_scale = 20.0;
  /// Redundancy resolution. Travel of the tool, m (position change plus
  /// posture_rotation_weight_m_per_rad times rotation change), over which
  /// the arm's self-motion closes 1 - 1/e of its gap to q_posture: before
  /// each sample's IK the seed moves by the fraction 1 - exp(-travel /
  /// posture_travel_m) of (q_posture - q_prev), projected into the null space
  /// of the Jacobian at q_prev, so the tool's path is unchanged and the drift
  /// stops when the tool rests. 0 disables it (each sample then stays
  /// nearest the previous one: a minimum-norm posture that wanders on long
  /// paths, e.g. a 7-DOF arm's upper arm and wrist turning against each other
  /// toward joint limits and singularities). >= 0, m.
  double posture_travel_m = 0.3;
  /// Rotation's share of the tool travel above, m/rad, >= 0.
  double posture_rotation_weight_m_per_rad = 0.1;
  /// Preferred posture, rad (or m); empty: the centres of the joint ranges
  /// (0 for an unlimited joint). Size num_joints() when given.
  Eigen::VectorXd q_posture;
  /// Largest distance between the path's first pose and the tool pose at
  /// q_start, m, >= 0 (+inf disables the check).
  double max_start_gap_m = 0.005;
  /// Largest tool position error between the path and FK of the Hermite
  /// interpolation at the middle of each sample interval, m, > 0.
  double max_interpolation_error_m = 1e-3;
  /// IK options for every sample. restarts default to 0 here: a sample must be
  /// reachable from the previous solution; a random restart would only return
  /// another branch (a flip).
  robot::IkOptions ik = [] {
    robot::IkOptions o;
    o.restarts = 0;
    return o;
  }();

  /// kInvalidInput naming the first bad field (including ik's).
  Status Check() const;
};

/// What the sampling measured (filled on success and on failure up to the
/// failing sample).
struct SampleDiagnostics {
  int num_samples = 0;                   ///< samples solved
  double max_position_error_m = 0;       ///< max |p_target - p_FK(q_k)|, m
  double max_rotation_error_rad = 0;     ///< max rotation angle of R_FK^T R_target, rad
  double max_interpolation_error_m = 0;  ///< max tool position error at interval midpoints, m
  double max_joint_step_rad = 0;         ///< max |q_i(k) - q_i(k-1)|, rad
  double min_limit_margin_rad =
      std::numeric_limits<double>::infinity();  ///< closest approach to a limit, rad
  int ik_iterations = 0;                        ///< total IK iterations
  /// Per path segment, the factor its duration was multiplied by (1: as
  /// planned; > 1: slowed down to the joint speed limits).
  std::vector<double> segment_time_scales;
  /// Largest |qd_i| / limit_i over the returned trajectory's samples, <= 1.
  double max_velocity_ratio = 0;
  double elapsed_ms = 0;  ///< wall time, ms
};

/// Samples `path` (path time 0 .. duration) into joint space for `arm`,
/// starting from the arm's current configuration q_start. Returns a trajectory
/// whose q are IK solutions (each seeded with the previous one, moved toward
/// the preferred posture in the null space; the first with q_start), whose qd
/// are the joint velocities J^+ V of the path's twist plus the null-space part
/// of the samples' central differences (the posture drift), and whose spans are
/// the path's segments. Its times are path times where no segment was slowed
/// down; a slowed segment's times are stretched by its factor
/// (diagnostics.segment_time_scales), so later times shift by the added
/// duration. Errors (the message names the segment, the path time and the
/// joint):
///  - kInvalidInput: bad options, an empty path, q_start of the wrong size or
///    outside the limits, or the path starting more than max_start_gap_m away
///    from the tool at q_start;
///  - kNoSolution: IK fails at a sample;
///  - kLimitExceeded: a sample within joint_limit_margin_rad of a limit, a
///    joint step above max_joint_step_rad, a joint velocity (J^+ V plus the
///    posture drift, or the finite difference between samples) above its limit
///    by more than max_time_scale, or an interpolation error above
///    max_interpolation_error_m.
/// If `diagnostics` is not null it is filled.
Result<JointTrajectory> SampleIntoJointSpace(const CartesianPath& path,
                                             const robot::ArmKinematics& arm,
                                             const Eigen::VectorXd& q_start,
                                             const SampleOptions& options,
                                             SampleDiagnostics* diagnostics = nullptr);

}  // namespace autograsp::planning
