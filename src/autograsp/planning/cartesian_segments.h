#pragma once
/// Timed Cartesian motions of the tool frame G in the table frame T: a
/// straight line with minimum-jerk timing, and the paper-002 lift-over spline
/// carrying a grasped object. Each starts and ends at rest. Poses are X_TG
/// (m, rad); time t is s from the segment's start, clamped to [0, duration].
/// A twist is [v; w] (m/s; rad/s): v the velocity of G's origin, w the angular
/// velocity of G, both expressed in T (the row order of a [linear; angular]
/// geometric Jacobian).
#include <Eigen/Core>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/lift_over_spline.h"

namespace autograsp::planning {

/// [v; w] of a frame: m/s then rad/s, in the path frame T.
using Twist = Eigen::Matrix<double, 6, 1>;

/// A straight line from X_T_start to X_T_end: the origin moves on the segment
/// between them and the rotation follows the shortest geodesic (slerp), both by
/// the same quintic minimum-jerk progress s(t) (zero velocity and acceleration
/// at both ends). Start == end is a dwell (e.g. while the hand closes).
class StraightSegment {
 public:
  /// Errors: kInvalidInput if a pose is not finite or duration_s <= 0.
  static Result<StraightSegment> Create(const Pose& X_T_start, const Pose& X_T_end,
                                        double duration_s);

  /// X_TG(t), m / rad, frame T.
  Pose PoseAt(double t) const;
  /// Twist of G at t (m/s, rad/s, frame T); zero at and beyond both ends.
  Twist TwistAt(double t) const;
  /// Progress s(t) in [0, 1], monotone non-decreasing in t.
  double Progress(double t) const;

  /// Duration, s.
  double duration_s() const { return duration_s_; }
  /// Pose at t = 0 (X_TG, frame T).
  const Pose& start_pose() const { return X_start_; }
  /// Pose at t = duration (X_TG, frame T).
  const Pose& end_pose() const { return X_end_; }
  /// Straight-line distance between the origins, m.
  double length_m() const { return (X_end_.translation() - X_start_.translation()).norm(); }
  /// Geodesic rotation angle between start and end, rad in [0, pi].
  double rotation_angle_rad() const { return angle_; }

 private:
  StraightSegment() = default;
  Pose X_start_ = Pose::Identity(), X_end_ = Pose::Identity();
  double duration_s_ = 0;
  Vec3 axis_T_ = Vec3::UnitZ();  ///< rotation axis, expressed in T
  double angle_ = 0;             ///< rad
};

/// Shortest duration, s, of a StraightSegment between X_start and X_end whose
/// peak linear speed is <= max_speed_mps and peak angular speed is <=
/// max_angular_speed_radps (the quintic's peak rate is 15 / (8 T)), but at
/// least min_duration_s. Limits must be > 0 (else UsageError).
double MinJerkDuration(const Pose& X_start, const Pose& X_end, double max_speed_mps,
                       double max_angular_speed_radps, double min_duration_s = 0.1);

/// The lift-over spline as a tool motion. The spline moves the carried
/// object's centre O; the tool G holds it at the fixed grasp X_OG. The object's
/// orientation is R_TO(t) = RotZ(yaw_change_rad * s(t)) * R_TO_start with s the
/// quintic progress over the spline's duration: a fixed orientation for
/// yaw_change_rad = 0, else a yaw interpolated about T's z (table normal) that
/// starts and ends at rest. So X_TG(t) = [R_TO(t), p_TO(t)] * X_OG.
class LiftOverSegment {
 public:
  /// Errors: kInvalidInput if R_TO_start is not a rotation (|R^T R - I| > 1e-6
  /// or det < 0), or yaw_change_rad / X_OG is not finite.
  static Result<LiftOverSegment> Create(const LiftOverSpline& spline, const Mat3& R_TO_start,
                                        double yaw_change_rad, const Pose& X_OG);

  /// X_TG(t), frame T.
  Pose PoseAt(double t) const;
  /// X_TO(t): the carried object's pose in T.
  Pose ObjectPoseAt(double t) const;
  /// Twist of G (m/s, rad/s, frame T): v = dp_TO/dt + w x (R_TO p_OG),
  /// w = d(yaw)/dt * z_T.
  Twist TwistAt(double t) const;

  /// Duration, s (the spline's t_opr).
  double duration_s() const { return spline_.duration_s(); }
  /// The underlying spline (object centre in T).
  const LiftOverSpline& spline() const { return spline_; }
  /// Tool frame G in the object frame O.
  const Pose& X_OG() const { return X_OG_; }
  /// Total yaw about T's z over the segment, rad.
  double yaw_change_rad() const { return yaw_change_; }

 private:
  LiftOverSegment(const LiftOverSpline& spline, const Mat3& R_TO_start, double yaw_change,
                  const Pose& X_OG)
      : spline_(spline), R_TO_start_(R_TO_start), yaw_change_(yaw_change), X_OG_(X_OG) {}
  LiftOverSpline spline_;
  Mat3 R_TO_start_;
  double yaw_change_;
  Pose X_OG_;
};

}  // namespace autograsp::planning
