#pragma once
/// Time parameterization of a planned joint path (straight joint-space
/// segments between waypoints) under joint velocity, acceleration and
/// optionally jerk limits. Each segment is followed exactly along its straight
/// line with the quintic minimum-jerk time scaling, starting and ending at
/// rest, and lasts the least time for which every joint keeps within its
/// limits: T = max_j max(15/8 d_j / v_j, sqrt(10/sqrt(3) d_j / a_j),
/// cbrt(60 d_j / j_j)) for joint j moving d_j. Staying on the segments keeps
/// the planner's collision guarantee; stopping at every waypoint makes it
/// slower than a time-optimal path following (which would blend the corners),
/// by about 40 % on a long segment against a trapezoidal profile.
#include <Eigen/Core>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/joint_trajectory.h"

namespace autograsp::planning {

/// Joint limits for timing, one entry per joint.
struct TimingLimits {
  Eigen::VectorXd max_velocity;      ///< rad/s, > 0
  Eigen::VectorXd max_acceleration;  ///< rad/s^2, > 0
  Eigen::VectorXd max_jerk;          ///< rad/s^3, > 0; empty: no jerk limit
  /// kInvalidInput naming the field for a size other than `dof` or a bad value.
  Status Check(int dof) const;
};

/// The timed path: exact positions, velocities and accelerations at any time.
class WaypointTrajectory {
 public:
  /// kInvalidInput for fewer than 2 waypoints, waypoints of different sizes or
  /// non-finite ones, or limits that fail their Check.
  static Result<WaypointTrajectory> Create(std::vector<Eigen::VectorXd> waypoints,
                                           const TimingLimits& limits);
  /// State at t (s, clamped to [0, duration]); qdd included.
  JointState Sample(double t) const;
  double duration_s() const { return starts_.back(); }
  /// Start time of each segment, then the end (size = waypoints), s.
  const std::vector<double>& segment_starts_s() const { return starts_; }
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }

 private:
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> starts_;
};

/// What a check at the control rate found.
struct LimitCheck {
  int samples = 0;
  int velocity_violations = 0;         ///< samples with some |qd_j| > v_j
  int acceleration_violations = 0;     ///< samples with some |qdd_j| > a_j
  int jerk_violations = 0;             ///< samples with some finite-difference |jerk_j| > j_j
  double peak_velocity_ratio = 0;      ///< max over samples and joints of |qd_j| / v_j
  double peak_acceleration_ratio = 0;  ///< max of |qdd_j| / a_j
  int violations() const { return velocity_violations + acceleration_violations + jerk_violations; }
};

/// Samples the trajectory every 1 / rate_hz s (both ends included) and counts
/// the samples that break a limit (a relative tolerance of 1e-9).
LimitCheck CheckLimits(const WaypointTrajectory& trajectory, const TimingLimits& limits,
                       double rate_hz = 1000);

}  // namespace autograsp::planning
