#include "autograsp/planning/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace autograsp::planning {

Result<JointTrajectory> JointTrajectory::Create(std::vector<double> times_s,
                                                std::vector<Eigen::VectorXd> q,
                                                std::vector<Eigen::VectorXd> qd,
                                                std::vector<NamedSpan> spans) {
  if (times_s.size() < 2) {
    return InvalidInput("JointTrajectory: need at least 2 samples, got " +
                        std::to_string(times_s.size()));
  }
  if (q.size() != times_s.size() || qd.size() != times_s.size()) {
    return InvalidInput("JointTrajectory: " + std::to_string(times_s.size()) + " times but " +
                        std::to_string(q.size()) + " q and " + std::to_string(qd.size()) +
                        " qd samples");
  }
  const Eigen::Index n = q.front().size();
  if (n < 1) return InvalidInput("JointTrajectory: samples have no joints");
  for (size_t i = 0; i < times_s.size(); ++i) {
    const std::string where = "JointTrajectory: sample " + std::to_string(i);
    if (!std::isfinite(times_s[i])) return InvalidInput(where + ": time is not finite");
    if (i > 0 && !(times_s[i] > times_s[i - 1])) {
      return InvalidInput(where + ": times must increase strictly");
    }
    if (q[i].size() != n || qd[i].size() != n) {
      return InvalidInput(where + ": q or qd size differs from " + std::to_string(n));
    }
    if (!q[i].allFinite() || !qd[i].allFinite()) {
      return InvalidInput(where + ": q or qd is not finite");
    }
  }
  JointTrajectory traj;
  traj.times_ = std::move(times_s);
  traj.q_ = std::move(q);
  traj.qd_ = std::move(qd);
  traj.spans_ = std::move(spans);
  return traj;
}

JointState JointTrajectory::Sample(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  // Interval [k, k + 1] with times_[k] <= t (the last interval at the end).
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  size_t k = static_cast<size_t>(std::distance(times_.begin(), it));
  k = std::clamp<size_t>(k, 1, times_.size() - 1) - 1;
  const double h = times_[k + 1] - times_[k];
  const double s = (t - times_[k]) / h;
  const double s2 = s * s, s3 = s2 * s;
  // Cubic Hermite basis and its derivatives with respect to s.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double a00 = 12 * s - 6, a10 = 6 * s - 4, a01 = -12 * s + 6, a11 = 6 * s - 2;
  const Eigen::VectorXd& q0 = q_[k];
  const Eigen::VectorXd& q1 = q_[k + 1];
  const Eigen::VectorXd m0 = h * qd_[k], m1 = h * qd_[k + 1];
  JointState out;
  out.q = h00 * q0 + h10 * m0 + h01 * q1 + h11 * m1;
  out.qd = (d00 * q0 + d10 * m0 + d01 * q1 + d11 * m1) / h;
  out.qdd = (a00 * q0 + a10 * m0 + a01 * q1 + a11 * m1) / (h * h);
  return out;
}

int JointTrajectory::SpanIndexAt(double t) const {
  int found = -1;
  for (size_t i = 0; i < spans_.size(); ++i) {
    if (t >= spans_[i].t_start_s && t <= spans_[i].t_end_s) found = static_cast<int>(i);
  }
  return found;
}

Eigen::VectorXd JointTrajectory::MaxAbsVelocity() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(num_joints());
  for (const Eigen::VectorXd& v : qd_) m = m.cwiseMax(v.cwiseAbs());
  return m;
}

}  // namespace autograsp::planning
