#pragma once
/// Inverse kinematics of a 5-DOF arm in the terms of paper 000's reachability
/// map ("Grab a Mug - Object Detection and Grasp Motion Planning with the Nao
/// Robot", section IV): a hand (palm) position and a lower-arm direction give
/// the first four joints; the wrist joint, a roll about the lower arm, "is
/// solved afterwards from the direction and the limits" by a WristRule.
///
/// Frames (reachability_map.h): R is the chain's root body, S the shoulder
/// frame (R's axes, origin at the first joint's anchor at q = 0; X_R_S given).
/// The hand position p is the chain's tip frame origin T (nao_like: the site
/// `palm`); the lower-arm direction d is the unit vector from the anchor of
/// the elbow joint (nao_like: RElbowRoll) to the anchor of the wrist joint
/// (RWristYaw), whose axis must lie along d.
///
/// The problem. Position and direction are 5 constraints. If the palm were on
/// the wrist's axis they would fix the first four joints (the wrist point is
/// p - (palm offset) d, the elbow a forearm's length behind it, and a
/// consistent target puts the elbow on the upper arm's sphere) and leave the
/// wrist free. Nao's palm is 12.3 mm off that axis (HandOffsetZ), on a circle
/// about it that the wrist turns, so the wrist angle moves the palm. Solve
/// therefore takes the wrist angle from the rule and then solves the first
/// four joints with priorities: the palm position exactly (3 constraints,
/// when reachable), the lower-arm direction as nearly as the remaining freedom
/// allows (exactly for a consistent target), alternating with the rule until
/// both settle. A target drawn from the map or a path through its cells is
/// consistent only to a cell (2 cm) and a direction bin (about 9 deg), and
/// keeping the palm on the path is what matters for grasping: the direction's
/// residual is reported and bounded by an option.
///
/// The solver: Gauss-Newton on the prioritized task (the position step by the
/// damped pseudo-inverse of the position Jacobian, the direction step in that
/// Jacobian's damped null space), steps bounded, joints clamped to their
/// limits (a joint at a limit that the step would push further is frozen for
/// that step), from the seed and then from restarts (mid-range, then seeded
/// random configurations). Deterministic: the answer is a function of the
/// inputs and the options' seed.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::planning {

/// How the wrist joint (the roll about the lower arm) is chosen.
enum class WristRuleKind {
  /// The wrist joint at `angle_rad` (within its limits).
  kFixedAngle,
  /// The wrist angle that turns `hand_axis_T` (an axis fixed in the tip
  /// frame T) nearest to `toward_S`: a preferred palm normal. Clamped to the
  /// wrist's limits (the in-limit angle nearest the best one); when `toward_S`
  /// lies along the lower arm every angle is as good and the current one stays.
  kHandAxisToward,
};

/// The wrist rule (see WristRuleKind).
struct WristRule {
  WristRuleKind kind = WristRuleKind::kFixedAngle;
  double angle_rad = 0;  ///< kFixedAngle: the wrist joint's value, rad
  /// kHandAxisToward: a unit axis in the tip frame T, not along the wrist axis
  /// (normalized on use). Default: T's -z, for nao_like the direction from the
  /// wrist's axis to the palm (the thumb's side).
  Vec3 hand_axis_T = -Vec3::UnitZ();
  /// kHandAxisToward: where that axis should point, in S (normalized on use).
  Vec3 toward_S = -Vec3::UnitZ();
  /// kInvalidInput naming the field: non-finite values, zero vectors.
  Status Check() const;
};

/// A target of Arm5Ik::Solve.
struct Arm5Target {
  Vec3 p_S = Vec3::Zero();   ///< hand (tip frame origin) position, S, m
  Vec3 d_S = Vec3::UnitX();  ///< lower-arm direction, S (normalized on use; not zero)
  WristRule wrist;
};

/// Options of Arm5Ik::Solve.
struct Arm5IkOptions {
  int max_iterations = 200;  ///< Gauss-Newton iterations per attempt, >= 1
  /// An attempt has converged when the palm is within this of the target and
  /// the last step moved no joint more than step_tolerance_rad, m, > 0.
  double position_tolerance_m = 1e-9;
  double step_tolerance_rad = 1e-10;  ///< rad, > 0
  /// A converged attempt is accepted when its residuals are within these: the
  /// palm's distance from p_S, m, > 0, and the angle between the achieved and
  /// the target lower-arm direction, rad, in (0, pi].
  double max_position_error_m = 1e-6;
  double max_direction_error_rad = 0.1;
  /// Damping of the pseudo-inverses, added to the squared singular values:
  /// position m^2, direction (unit vectors) 1, both > 0.
  double position_damping = 1e-10;
  double direction_damping = 1e-8;
  /// Largest change of any joint in one iteration, rad, > 0.
  double max_step_rad = 0.3;
  /// Attempts after the seed's when it is not accepted: the mid-range
  /// configuration first, then seeded uniform random ones, >= 0.
  int restarts = 12;
  uint64_t seed = 1;  ///< seed of the random restarts
  /// Path mode (FollowArmPath): the largest joint motion the direction task
  /// may make in the palm's null space away from the seed, rad (the 2-norm of
  /// the null-space part of q - q_seed), > 0; infinity (default): unbounded,
  /// the direction as near as the arm allows. A bound keeps the elbow's swivel
  /// continuous from sample to sample where the direction-optimal swivel
  /// switches between local optima: the palm stays exact and the direction
  /// follows as fast as the bound allows (its residual is reported).
  double max_direction_motion_rad = std::numeric_limits<double>::infinity();
  /// kInvalidInput naming the first bad field.
  Status Check() const;
};

/// A solution.
struct Arm5IkSolution {
  Eigen::VectorXd q;               ///< all joints (the first four and the wrist), rad, in limits
  double position_error_m = 0;     ///< |p_S - palm(q)|, m
  double direction_error_rad = 0;  ///< angle between d_S and the lower arm at q, rad
  /// The wrist rule's residual, rad: kHandAxisToward: the angle about the lower
  /// arm between where the axis points and where the rule wanted it (nonzero
  /// when the wrist limits clamp it); kFixedAngle: 0.
  double wrist_error_rad = 0;
  int iterations = 0;     ///< over all attempts
  int restarts_used = 0;  ///< 0 when the seed's attempt was accepted
};

/// Where the arm's hand is at q, in S.
struct Arm5HandState {
  Vec3 p_S = Vec3::Zero();            ///< tip frame origin (palm), m
  Vec3 d_S = Vec3::UnitX();           ///< unit lower-arm direction
  Mat3 R_S_T = Mat3::Identity();      ///< tip frame orientation
  Vec3 elbow_S = Vec3::Zero();        ///< the elbow joint's anchor, m
  Vec3 wrist_S = Vec3::Zero();        ///< the wrist joint's anchor, m
  Vec3 wrist_axis_S = Vec3::UnitX();  ///< the wrist joint's unit axis (along d_S)
};

/// The solver for one arm. A copyable value; const after Create.
class Arm5Ik {
 public:
  /// For `arm` (its chain: hinge joints, the wrist joint the last one) with the
  /// shoulder frame at X_R_S in the chain root. kInvalidInput when the joint
  /// indices do not fit (elbow_joint < wrist_joint = num_joints - 1, at least
  /// three joints before the wrist), a joint is not a hinge or has no limits,
  /// the elbow and wrist anchors coincide, or the wrist's axis is not along the
  /// lower arm (checked at several configurations, 1e-6).
  static Result<Arm5Ik> Create(const robot::ArmKinematics& arm, const Pose& X_R_S,
                               int elbow_joint = 3, int wrist_joint = 4);
  /// Create with the map's X_R_S and joint indices, after checking that the map
  /// was built for this chain (KinematicsFingerprint); kInvalidInput otherwise.
  static Result<Arm5Ik> ForMap(const robot::ArmKinematics& arm, const ReachabilityMap& map);

  /// The hand at q (all joints). A q of the wrong size throws UsageError.
  Arm5HandState Forward(const Eigen::VectorXd& q) const;

  /// The wrist angle the rule asks for with the first four joints of q (rad,
  /// within the wrist's limits); `error_rad`, if given, gets the rule's
  /// residual (Arm5IkSolution::wrist_error_rad). kInvalidInput for a rule that
  /// fails its Check, a kFixedAngle outside the limits, or a hand axis along
  /// the wrist's axis.
  Result<double> WristAngle(const Eigen::VectorXd& q, const WristRule& rule,
                            double* error_rad = nullptr) const;

  /// Solves `target` from `q_seed` (clamped into the limits; see the file
  /// comment). Errors: kInvalidInput for bad options, a non-finite target or
  /// seed, a zero direction, a bad wrist rule; kNoSolution when no attempt is
  /// accepted, naming what was missed (the palm's residual with the target's
  /// distance from the shoulder against the arm's reach, or the direction's
  /// residual) and the best attempt's figures. A seed of the wrong size throws
  /// UsageError.
  Result<Arm5IkSolution> Solve(const Arm5Target& target, const Eigen::VectorXd& q_seed,
                               const Arm5IkOptions& options = Arm5IkOptions()) const;

  const robot::ArmKinematics& arm() const { return arm_; }
  const Pose& X_R_S() const { return X_R_S_; }
  int elbow_joint() const { return elbow_; }
  int wrist_joint() const { return wrist_; }
  /// An upper bound of the palm's distance from S's origin over all
  /// configurations (the sum of the chain's link offsets), m.
  double reach_m() const { return reach_m_; }

 private:
  Arm5Ik(robot::ArmKinematics arm, const Pose& X_R_S, int elbow, int wrist);
  struct Attempt;
  Attempt Run(const Arm5Target& target, Eigen::VectorXd q, const Arm5IkOptions& o) const;

  robot::ArmKinematics arm_;
  Pose X_R_S_ = Pose::Identity();
  Pose X_S_R_ = Pose::Identity();
  int elbow_ = 3, wrist_ = 4;
  double reach_m_ = 0;
  Vec3 wrist_axis_T_ = Vec3::UnitX();  ///< the wrist joint's axis in the tip frame
};

}  // namespace autograsp::planning
