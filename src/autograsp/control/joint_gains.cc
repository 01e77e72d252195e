#include "autograsp/control/joint_gains.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autograsp/common/rng.h"

namespace autograsp::control {

namespace {
bool Positive(double x) { return x > 0 && std::isfinite(x); }
}  // namespace

Status JointGainDesign::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("JointGainDesign: " + m); };
  if (!Positive(control_period_s)) return bad("control_period_s must be finite and > 0");
  if (!Positive(bandwidth_radps)) return bad("bandwidth_radps must be finite and > 0");
  if (!Positive(damping_ratio)) return bad("damping_ratio must be finite and > 0");
  if (!Positive(min_damping_ratio)) return bad("min_damping_ratio must be finite and > 0");
  if (!(max_kd_period_over_inertia > 0 && max_kd_period_over_inertia < 2)) {
    return bad("max_kd_period_over_inertia must be in (0, 2)");
  }
  if (samples <= 0) return bad("samples must be > 0");
  return Status::Ok();
}

Result<JointGains> DesignJointGains(const robot::ArmKinematics& arm, const JointGainDesign& d) {
  AG_RETURN_IF_ERROR(d.Check());
  const int n = arm.num_joints();
  JointGains g;
  g.inertia_min = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  g.inertia_max = Eigen::VectorXd::Zero(n);
  g.inertia_mean = Eigen::VectorXd::Zero(n);
  Rng rng(d.seed);
  Eigen::VectorXd q(n);
  for (int s = 0; s < d.samples; ++s) {
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(arm.lower_limits()[i]) ? arm.lower_limits()[i] : -M_PI;
      const double hi = std::isfinite(arm.upper_limits()[i]) ? arm.upper_limits()[i] : M_PI;
      q[i] = rng.Uniform(lo, hi);
    }
    const Eigen::VectorXd m = arm.MassMatrix(q).diagonal();
    g.inertia_min = g.inertia_min.cwiseMin(m);
    g.inertia_max = g.inertia_max.cwiseMax(m);
    g.inertia_mean += m / d.samples;
  }
  g.kp.resize(n);
  g.kd.resize(n);
  const double w = d.bandwidth_radps;
  for (int i = 0; i < n; ++i) {
    const double kd =
        std::min(2 * d.damping_ratio * g.inertia_mean[i] * w,
                 d.max_kd_period_over_inertia * g.inertia_min[i] / d.control_period_s);
    const double kp_damped =
        kd * kd / (4 * d.min_damping_ratio * d.min_damping_ratio * g.inertia_max[i]);
    const double kp_discrete = 0.25 * g.inertia_min[i] / (d.control_period_s * d.control_period_s);
    g.kd[i] = kd;
    g.kp[i] = std::min({g.inertia_mean[i] * w * w, kp_damped, kp_discrete});
  }
  return g;
}

}  // namespace autograsp::control
