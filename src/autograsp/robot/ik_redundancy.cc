#include "autograsp/robot/ik_redundancy.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace autograsp::robot {
namespace {

bool NonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

double JointLimitTerm(const ArmKinematics& arm, const Eigen::VectorXd& q) {
  const Eigen::VectorXd& lo = arm.lower_limits();
  const Eigen::VectorXd& hi = arm.upper_limits();
  const int n = arm.num_joints();
  double limit = 0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) continue;
    const double off = (q[i] - 0.5 * (lo[i] + hi[i])) / (0.5 * (hi[i] - lo[i]));
    limit += off * off / n;
  }
  return limit;
}

double PositionManipulability(const ArmKinematics& arm, const Eigen::VectorXd& q) {
  const Jacobian6X J = arm.Jacobian(q);
  const Eigen::Matrix3d JJt = J.topRows<3>() * J.topRows<3>().transpose();
  return std::sqrt(std::max(0.0, JJt.determinant()));
}

Status RedundancyOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("RedundancyOptions: " + m); };
  if (samples < 2) return bad("samples must be >= 2, got " + std::to_string(samples));
  if (!NonNegative(window_rad)) return bad("window_rad must be finite and >= 0 (0: whole range)");
  if (!NonNegative(seed_weight) || !NonNegative(limit_weight) ||
      !NonNegative(manipulability_weight) || !NonNegative(clearance_weight)) {
    return bad("the weights must be finite and >= 0");
  }
  if (!(clearance_saturation_m > 0) || !std::isfinite(clearance_saturation_m)) {
    return bad("clearance_saturation_m must be finite and > 0 m");
  }
  if (anchor_restarts < 0) return bad("anchor_restarts must be >= 0");
  if (max_consecutive_failures < 1) return bad("max_consecutive_failures must be >= 1");
  return ik.Check();
}

Result<RedundantIkSolution> SolveIkRedundant(const ArmKinematics& arm, const Pose& X_root_target,
                                             const Eigen::VectorXd& q_seed,
                                             const RedundancyOptions& o,
                                             const ClearanceFn& clearance) {
  AG_RETURN_IF_ERROR(o.Check());
  const int n = arm.num_joints();
  if (o.joint < 0 || o.joint >= n) {
    return InvalidInput("RedundancyOptions: joint " + std::to_string(o.joint) +
                        " is not a joint of the " + std::to_string(n) + "-joint chain");
  }
  const Eigen::VectorXd& lo = arm.lower_limits();
  const Eigen::VectorXd& hi = arm.upper_limits();
  if (!std::isfinite(lo[o.joint]) || !std::isfinite(hi[o.joint])) {
    return InvalidInput("RedundancyOptions: joint " + std::to_string(o.joint) +
                        " is unlimited; sampling needs a finite range");
  }
  if (q_seed.size() != n || !q_seed.allFinite()) {
    return InvalidInput("SolveIkRedundant: the seed must have " + std::to_string(n) +
                        " finite entries");
  }
  const Eigen::VectorXd seed = arm.Clamp(q_seed);
  double a = lo[o.joint], b = hi[o.joint];
  if (o.window_rad > 0) {
    a = std::max(a, seed[o.joint] - o.window_rad);
    b = std::min(b, seed[o.joint] + o.window_rad);
  }
  // The anchor: one solution of the whole chain (SolveIk with its restarts),
  // through which the sweep follows the self-motion.
  IkOptions anchor_options = o.ik;
  anchor_options.restarts = o.anchor_restarts;
  anchor_options.locked_joint = -1;
  Result<IkSolution> anchor = SolveIk(arm, X_root_target, seed, anchor_options);
  if (!anchor.ok()) {
    if (anchor.status().code() == StatusCode::kInvalidInput) return anchor.status();
    return NoSolution("SolveIkRedundant: no solution to follow (0 solved): " +
                      anchor.status().message());
  }
  // Sample values, and the sweep: outward from the sample nearest the
  // anchor's value, each sample continuing from its inner neighbour's
  // solution, then from the caller's seed; a direction ends after
  // max_consecutive_failures samples in a row without a solution (the end of
  // the anchor's branch within the limits).
  std::vector<double> values(o.samples);
  for (int k = 0; k < o.samples; ++k) values[k] = a + (b - a) * (k + 0.5) / o.samples;
  const double v0 = std::clamp(anchor->q[o.joint], a, b);
  const int start =
      std::clamp(static_cast<int>(std::floor((v0 - a) / (b - a) * o.samples)), 0, o.samples - 1);
  std::vector<std::optional<IkSolution>> solved(o.samples);
  IkOptions ik = o.ik;
  ik.locked_joint = o.joint;
  auto solve_from = [&](int k, const Eigen::VectorXd& from) -> bool {
    Eigen::VectorXd q0 = from;
    q0[o.joint] = values[k];
    Result<IkSolution> s = SolveIk(arm, X_root_target, q0, ik);
    if (s.ok()) solved[k] = *s;
    return s.ok();
  };
  for (int dir : {+1, -1}) {
    Eigen::VectorXd from = anchor->q;
    int misses = 0;
    for (int k = dir > 0 ? start : start - 1; k >= 0 && k < o.samples; k += dir) {
      if (solve_from(k, from) || solve_from(k, seed)) {
        from = solved[k]->q;
        misses = 0;
      } else if (++misses >= o.max_consecutive_failures) {
        break;
      }
    }
  }

  // Score every solution, the anchor's included (it stands for its branch
  // when the redundant joint cannot move along it there).
  std::vector<IkSolution> found{*anchor};
  for (const std::optional<IkSolution>& sk : solved) {
    if (sk) found.push_back(*sk);
  }
  RedundantIkSolution out;
  out.solved = static_cast<int>(found.size()) - 1;
  double manip_max = 0;
  for (const IkSolution& f : found) {
    RedundancyCandidate c;
    c.q = f.q;
    c.manipulability = PositionManipulability(arm, f.q);
    if (clearance) {
      c.clearance_m = clearance(f.q);
      if (!(c.clearance_m >= 0)) {
        ++out.rejected;
        continue;
      }
    }
    c.limit_term = JointLimitTerm(arm, f.q);
    c.seed_term = (f.q - seed).norm() / (M_PI * std::sqrt(static_cast<double>(n)));
    c.clearance_term =
        clearance ? 1 - std::min(c.clearance_m, o.clearance_saturation_m) / o.clearance_saturation_m
                  : 0;
    manip_max = std::max(manip_max, c.manipulability);
    out.candidates.push_back(c);
  }
  int best = -1;
  for (size_t k = 0; k < out.candidates.size(); ++k) {
    RedundancyCandidate& c = out.candidates[k];
    c.singularity_term = manip_max > 0 ? 1 - c.manipulability / manip_max : 0;
    c.cost = o.seed_weight * c.seed_term + o.limit_weight * c.limit_term +
             o.manipulability_weight * c.singularity_term + o.clearance_weight * c.clearance_term;
    if (best < 0 || c.cost < out.candidates[best].cost) best = static_cast<int>(k);
  }
  if (best < 0) {
    return NoSolution("SolveIkRedundant: no solution clear of collision over " +
                      std::to_string(o.samples) + " values of joint " + std::to_string(o.joint) +
                      " in [" + std::to_string(a) + ", " + std::to_string(b) + "] rad (" +
                      std::to_string(out.solved) + " solved and the anchor, " +
                      std::to_string(out.rejected) + " of them in collision)");
  }
  const RedundancyCandidate& c = out.candidates[best];
  out.chosen = best;
  out.solution = *anchor;  // the anchor's iteration counts and solver, the chosen q and errors
  out.solution.q = c.q;
  const Pose X = arm.ForwardKinematics(c.q);
  out.solution.position_error_m = (X.translation() - X_root_target.translation()).norm();
  out.solution.rotation_error_rad = RotationAngle(X.linear(), X_root_target.linear());
  return out;
}

}  // namespace autograsp::robot
