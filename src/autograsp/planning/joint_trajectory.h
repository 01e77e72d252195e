#pragma once
/// JointTrajectory: timed joint-space samples (q, qd) of an arm, interpolated
/// by cubic Hermite splines through the stored positions and velocities. Joint
/// values are rad (hinge) or m (slide); velocities per s; times s on the
/// trajectory's own clock (SampleIntoJointSpace starts it at 0 = path start).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::planning {

/// Joint state at one time: q (rad or m), qd (per s), qdd (per s^2).
struct JointState {
  Eigen::VectorXd q, qd, qdd;
};

/// A named time span of a trajectory (e.g. the "grasp" segment of its path).
struct NamedSpan {
  std::string name;
  double t_start_s = 0;  ///< s
  double t_end_s = 0;    ///< s
};

/// A small copyable value.
class JointTrajectory {
 public:
  /// Builds from samples: at least 2, strictly increasing finite times, and q,
  /// qd of one common size n >= 1 with finite entries. `spans` are copied as
  /// given (informational). Errors: kInvalidInput naming the offending sample.
  static Result<JointTrajectory> Create(std::vector<double> times_s, std::vector<Eigen::VectorXd> q,
                                        std::vector<Eigen::VectorXd> qd,
                                        std::vector<NamedSpan> spans = {});

  /// State at t (s), clamped to [start_time_s(), end_time_s()]: cubic Hermite
  /// on the bracketing interval, so q and qd are continuous and pass through
  /// every stored sample; qdd is linear on each interval (it may jump at
  /// samples). At and outside the ends qdd is that of the end interval.
  JointState Sample(double t) const;

  /// First and last sample time, s.
  double start_time_s() const { return times_.front(); }
  double end_time_s() const { return times_.back(); }
  /// end_time_s() - start_time_s(), s.
  double duration_s() const { return times_.back() - times_.front(); }
  /// Number of joints n.
  int num_joints() const { return static_cast<int>(q_.front().size()); }
  /// Number of stored samples.
  int num_samples() const { return static_cast<int>(times_.size()); }
  /// Stored sample times (s), positions and velocities.
  const std::vector<double>& times_s() const { return times_; }
  const std::vector<Eigen::VectorXd>& positions() const { return q_; }
  const std::vector<Eigen::VectorXd>& velocities() const { return qd_; }
  /// Named spans (e.g. path segments), in order.
  const std::vector<NamedSpan>& spans() const { return spans_; }
  /// Index of the span containing t (later one at a shared boundary), or -1.
  int SpanIndexAt(double t) const;

  /// Per joint, the largest |qd| over the stored samples, per s.
  Eigen::VectorXd MaxAbsVelocity() const;
  /// The largest |qd_i| over all joints and samples, per s.
  double max_abs_velocity() const { return MaxAbsVelocity().maxCoeff(); }

 private:
  JointTrajectory() = default;
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> q_, qd_;
  std::vector<NamedSpan> spans_;
};

}  // namespace autograsp::planning
