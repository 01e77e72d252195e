#include "autograsp/planning/waypoint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "autograsp/planning/polynomial.h"

namespace autograsp::planning {

namespace {

/// Peak |d2s/dt2| of the quintic scaling times T^2: 10 / sqrt(3).
constexpr double kQuinticPeakAccel = 5.773502691896258;
/// Peak |d3s/dt3| times T^3 (at the ends): 60.
constexpr double kQuinticPeakJerk = 60.0;

}  // namespace

Status TimingLimits::Check(int dof) const {
  for (const auto& [name, v, required] : {std::tuple{"max_velocity", &max_velocity, true},
                                          std::tuple{"max_acceleration", &max_acceleration, true},
                                          std::tuple{"max_jerk", &max_jerk, false}}) {
    if (!required && v->size() == 0) continue;
    if (v->size() != dof) {
      return InvalidInput(std::string("TimingLimits: ") + name + " has " +
                          std::to_string(v->size()) + " entries, the path " + std::to_string(dof) +
                          " joints");
    }
    for (int j = 0; j < dof; ++j) {
      if (!((*v)[j] > 0) || !std::isfinite((*v)[j]))
        return InvalidInput(std::string("TimingLimits: ") + name + "[" + std::to_string(j) +
                            "] must be finite and > 0");
    }
  }
  return Status::Ok();
}

Result<WaypointTrajectory> WaypointTrajectory::Create(std::vector<Eigen::VectorXd> w,
                                                      const TimingLimits& limits) {
  if (w.size() < 2) return InvalidInput("WaypointTrajectory: needs at least 2 waypoints");
  const int n = static_cast<int>(w[0].size());
  for (size_t i = 0; i < w.size(); ++i) {
    if (w[i].size() != n || !w[i].allFinite())
      return InvalidInput("WaypointTrajectory: waypoint " + std::to_string(i) +
                          " has the wrong size or is not finite");
  }
  AG_RETURN_IF_ERROR(limits.Check(n));
  WaypointTrajectory t;
  t.starts_.push_back(0);
  for (size_t i = 1; i < w.size(); ++i) {
    double T = 0;
    for (int j = 0; j < n; ++j) {
      const double d = std::abs(w[i][j] - w[i - 1][j]);
      T = std::max(T, 15.0 / 8.0 * d / limits.max_velocity[j]);
      T = std::max(T, std::sqrt(kQuinticPeakAccel * d / limits.max_acceleration[j]));
      if (limits.max_jerk.size() > 0)
        T = std::max(T, std::cbrt(kQuinticPeakJerk * d / limits.max_jerk[j]));
    }
    t.starts_.push_back(t.starts_.back() + T);
  }
  t.waypoints_ = std::move(w);
  return t;
}

JointState WaypointTrajectory::Sample(double t) const {
  t = std::clamp(t, 0.0, duration_s());
  size_t k = std::upper_bound(starts_.begin(), starts_.end(), t) - starts_.begin();
  k = std::clamp<size_t>(k, 1, starts_.size() - 1);  // segment k-1 -> k
  const double T = starts_[k] - starts_[k - 1];
  const Eigen::VectorXd d = waypoints_[k] - waypoints_[k - 1];
  const internal::QuinticScaling s = internal::EvalQuinticScaling(t - starts_[k - 1], T);
  JointState out;
  out.q = waypoints_[k - 1] + s.s * d;
  out.qd = s.ds * d;
  out.qdd = s.dds * d;
  return out;
}

LimitCheck CheckLimits(const WaypointTrajectory& trajectory, const TimingLimits& limits,
                       double rate_hz) {
  LimitCheck c;
  const double dt = 1.0 / rate_hz;
  const int steps = static_cast<int>(std::ceil(trajectory.duration_s() / dt));
  Eigen::VectorXd previous_qdd;
  for (int i = 0; i <= steps; ++i) {
    const JointState s = trajectory.Sample(std::min(i * dt, trajectory.duration_s()));
    ++c.samples;
    const Eigen::VectorXd v = s.qd.cwiseAbs().cwiseQuotient(limits.max_velocity);
    const Eigen::VectorXd a = s.qdd.cwiseAbs().cwiseQuotient(limits.max_acceleration);
    c.peak_velocity_ratio = std::max(c.peak_velocity_ratio, v.maxCoeff());
    c.peak_acceleration_ratio = std::max(c.peak_acceleration_ratio, a.maxCoeff());
    c.velocity_violations += v.maxCoeff() > 1 + 1e-9;
    c.acceleration_violations += a.maxCoeff() > 1 + 1e-9;
    if (limits.max_jerk.size() > 0 && previous_qdd.size() > 0) {
      const Eigen::VectorXd j =
          ((s.qdd - previous_qdd) / dt).cwiseAbs().cwiseQuotient(limits.max_jerk);
      c.jerk_violations += j.maxCoeff() > 1 + 1e-9;
    }
    previous_qdd = s.qdd;
  }
  return c;
}

}  // namespace autograsp::planning
