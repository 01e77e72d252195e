#include "autograsp/robot/inverse_kinematics.h"

#include <nlopt.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"

namespace autograsp::robot {

namespace {

constexpr double kMinDamping = 1e-9;  // m^2
constexpr double kMaxDamping = 1e3;   // m^2: beyond this the attempt is stuck
constexpr int kStallWindow = 25;      // iterations without 1 % merit progress end an attempt

/// Task error of one configuration.
struct TaskError {
  Eigen::Matrix<double, 6, 1> e;  ///< [p_target - p; w * log(R_target R^T)], root frame
  double position_m = 0;
  double rotation_rad = 0;
  double merit = 0;  ///< |e|^2
};

TaskError ErrorAt(const Pose& X, const Pose& X_target, double rotation_weight) {
  TaskError t;
  const Vec3 dp = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(Mat3(X_target.linear() * X.linear().transpose()));
  t.e.head<3>() = dp;
  t.e.tail<3>() = rotation_weight * aa.angle() * aa.axis();
  t.position_m = dp.norm();
  t.rotation_rad = std::fabs(aa.angle());
  t.merit = t.e.squaredNorm();
  return t;
}

struct Attempt {
  Eigen::VectorXd q;
  TaskError err;
  int iterations = 0;
  bool converged = false;
  IkSolverKind solver = IkSolverKind::kDls;
};

class Solver {
 public:
  Solver(const ArmKinematics& arm, const Pose& X_target, const Eigen::VectorXd& q_ref,
         const IkOptions& o)
      : arm_(arm), X_target_(X_target), q_ref_(q_ref), o_(o), n_(arm.num_joints()) {}

  bool Converged(const TaskError& t) const {
    return t.position_m <= o_.position_tolerance_m && t.rotation_rad <= o_.rotation_tolerance_rad;
  }

  Attempt Run(const Eigen::VectorXd& q_start) const {
    Attempt a;
    a.q = arm_.Clamp(q_start);
    Pose X;
    Jacobian6X J;
    arm_.ForwardKinematicsAndJacobian(a.q, &X, &J);
    a.err = ErrorAt(X, X_target_, o_.rotation_weight);
    double lambda = o_.damping;
    double merit_at_window_start = a.err.merit;
    int window = 0;
    const Eigen::VectorXd& lo = arm_.lower_limits();
    const Eigen::VectorXd& hi = arm_.upper_limits();
    while (true) {
      if (Converged(a.err)) {
        a.converged = true;
        return a;
      }
      if (a.iterations >= o_.max_iterations) return a;
      ++a.iterations;

      // Freeze joints at a limit that the step would push further out.
      Eigen::VectorXd dq_task, dq_null;
      Eigen::Matrix<double, 6, 6> A;
      Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt;
      Jacobian6X Jf = J;
      Jf.bottomRows<3>() *= o_.rotation_weight;
      if (o_.locked_joint >= 0) Jf.col(o_.locked_joint).setZero();
      for (int pass = 0; pass <= n_; ++pass) {
        A = Jf * Jf.transpose();
        A.diagonal().array() += lambda;
        ldlt.compute(A);
        dq_task = Jf.transpose() * ldlt.solve(a.err.e);
        bool changed = false;
        for (int i = 0; i < n_; ++i) {
          const bool at_lo = a.q[i] <= lo[i] && dq_task[i] < 0;
          const bool at_hi = a.q[i] >= hi[i] && dq_task[i] > 0;
          if ((at_lo || at_hi) && !Jf.col(i).isZero()) {
            Jf.col(i).setZero();
            changed = true;
          }
        }
        if (!changed) break;
      }
      // Null-space pull toward the reference, through the damped projector.
      bool accepted = false;
      if (o_.null_space_gain > 0) {
        const Eigen::VectorXd v = o_.null_space_gain * (q_ref_ - a.q);
        dq_null = v - Jf.transpose() * ldlt.solve(Jf * v);
        for (int i = 0; i < n_; ++i) {
          if (Jf.col(i).isZero()) dq_null[i] = 0;  // frozen joints stay put
        }
        accepted = TryStep(a.q + dq_task + dq_null, &a, &J);
      }
      if (!accepted) accepted = TryStep(a.q + dq_task, &a, &J);
      if (accepted) {
        lambda = std::max(kMinDamping, lambda / 3.0);
      } else {
        lambda *= 4.0;
        if (lambda > kMaxDamping) return a;
      }
      if (++window >= kStallWindow) {
        if (a.err.merit > 0.99 * merit_at_window_start) return a;
        merit_at_window_start = a.err.merit;
        window = 0;
      }
    }
  }

  /// SLSQP (NLopt) on f(q) = |e(q)|^2 / 2 with the joint limits as bounds
  /// (a locked joint's bounds both at its value), gradient -J_w^T e (J_w:
  /// the Jacobian with its rotation rows weighted, the log map's derivative
  /// taken as the identity, as TRAC-IK's SQP does), stopping once |e| is
  /// within the smaller tolerance. Returns the best point NLopt evaluated.
  Attempt RunSqp(const Eigen::VectorXd& q_start) const {
    struct Data {
      const Solver* self;
      Attempt best;
      int evaluations = 0;
    } data{this, {}, 0};
    data.best.solver = IkSolverKind::kSqp;
    data.best.q = arm_.Clamp(q_start);
    data.best.err.merit = std::numeric_limits<double>::infinity();
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n_));
    Eigen::VectorXd lo = arm_.lower_limits(), hi = arm_.upper_limits();
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(lo[i])) lo[i] = -HUGE_VAL;
      if (!std::isfinite(hi[i])) hi[i] = HUGE_VAL;
    }
    if (o_.locked_joint >= 0) {
      lo[o_.locked_joint] = hi[o_.locked_joint] = data.best.q[o_.locked_joint];
    }
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    const auto objective = [](unsigned n, const double* x, double* grad, void* user) -> double {
      Data& d = *static_cast<Data*>(user);
      const Eigen::Map<const Eigen::VectorXd> q(x, n);
      Pose X;
      Jacobian6X J;
      d.self->arm_.ForwardKinematicsAndJacobian(q, &X, &J);
      const TaskError t = ErrorAt(X, d.self->X_target_, d.self->o_.rotation_weight);
      if (grad != nullptr) {
        J.bottomRows<3>() *= d.self->o_.rotation_weight;
        Eigen::Map<Eigen::VectorXd>(grad, n) = -J.transpose() * t.e;
      }
      ++d.evaluations;
      if (t.merit < d.best.err.merit) {
        d.best.q = q;
        d.best.err = t;
      }
      return 0.5 * t.merit;
    };
    nlopt_set_min_objective(opt, objective, &data);
    const double tol =
        std::min(o_.position_tolerance_m, o_.rotation_weight * o_.rotation_tolerance_rad);
    nlopt_set_stopval(opt, 0.5 * tol * tol);
    nlopt_set_maxeval(opt, o_.max_iterations);
    nlopt_set_xtol_abs1(opt, 1e-12);
    Eigen::VectorXd x = data.best.q;
    double f = 0;
    nlopt_optimize(opt, x.data(), &f);  // any end: the best point evaluated is the answer
    nlopt_destroy(opt);
    Attempt a = std::move(data.best);
    a.q = arm_.Clamp(a.q);  // bounds hold; clamping only removes rounding
    a.iterations = data.evaluations;
    a.converged = std::isfinite(a.err.merit) && Converged(a.err);
    return a;
  }

  Attempt RunWith(IkSolverKind kind, const Eigen::VectorXd& q_start) const {
    return kind == IkSolverKind::kSqp ? RunSqp(q_start) : Run(q_start);
  }

 private:
  /// Moves to `q_try` (clamped) if it lowers the task error; updates the Jacobian.
  bool TryStep(const Eigen::VectorXd& q_try, Attempt* a, Jacobian6X* J) const {
    const Eigen::VectorXd q = arm_.Clamp(q_try);
    Pose X;
    Jacobian6X Jq;
    arm_.ForwardKinematicsAndJacobian(q, &X, &Jq);
    const TaskError t = ErrorAt(X, X_target_, o_.rotation_weight);
    if (!(t.merit < a->err.merit)) return false;
    a->q = q;
    a->err = t;
    *J = Jq;
    return true;
  }

  const ArmKinematics& arm_;
  const Pose& X_target_;
  const Eigen::VectorXd& q_ref_;
  const IkOptions& o_;
  const int n_;
};

}  // namespace

Status IkOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("IkOptions: " + m); };
  if (max_iterations <= 0)
    return bad("max_iterations must be > 0, got " + std::to_string(max_iterations));
  if (!(position_tolerance_m > 0) || !std::isfinite(position_tolerance_m)) {
    return bad("position_tolerance_m must be finite and > 0");
  }
  if (!(rotation_tolerance_rad > 0) || !std::isfinite(rotation_tolerance_rad)) {
    return bad("rotation_tolerance_rad must be finite and > 0");
  }
  if (restarts < 0) return bad("restarts must be >= 0, got " + std::to_string(restarts));
  if (!(damping > 0) || !std::isfinite(damping)) return bad("damping must be finite and > 0 (m^2)");
  if (!(rotation_weight > 0) || !std::isfinite(rotation_weight)) {
    return bad("rotation_weight must be finite and > 0 (m/rad)");
  }
  if (!(null_space_gain >= 0 && null_space_gain <= 1))
    return bad("null_space_gain must be in [0, 1]");
  if (!(time_budget_s >= 0) || !std::isfinite(time_budget_s)) {
    return bad("time_budget_s must be finite and >= 0 (s; 0: no limit)");
  }
  if (locked_joint < -1) return bad("locked_joint must be -1 (none) or a joint index");
  return Status::Ok();
}

const char* IkSolverName(IkSolverKind kind) {
  switch (kind) {
    case IkSolverKind::kDls:
      return "dls";
    case IkSolverKind::kSqp:
      return "sqp";
    case IkSolverKind::kRace:
      return "race";
  }
  return "?";
}

Result<IkSolverKind> ParseIkSolver(const std::string& name) {
  for (IkSolverKind k : {IkSolverKind::kDls, IkSolverKind::kSqp, IkSolverKind::kRace}) {
    if (name == IkSolverName(k)) return k;
  }
  return InvalidInput("IK solver '" + name + "': expected dls, sqp or race");
}

Eigen::VectorXd RandomConfiguration(const ArmKinematics& arm, Rng* rng) {
  const Eigen::VectorXd& lo = arm.lower_limits();
  const Eigen::VectorXd& hi = arm.upper_limits();
  Eigen::VectorXd q(arm.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    q[i] = rng->Uniform(std::isfinite(lo[i]) ? lo[i] : -M_PI, std::isfinite(hi[i]) ? hi[i] : M_PI);
  }
  return q;
}

Result<IkSolution> SolveIk(const ArmKinematics& arm, const Pose& X_root_target,
                           const Eigen::VectorXd& q_seed, const IkOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  const int n = arm.num_joints();
  if (q_seed.size() != n) {
    std::ostringstream os;
    os << "SolveIk: expected a seed of size " << n << " (joints of " << arm.root_name() << " -> "
       << arm.tip_name() << "), got " << q_seed.size();
    throw UsageError(os.str());
  }
  if (!IsFinite(X_root_target)) return InvalidInput("SolveIk: target pose has non-finite entries");
  const Mat3 R = X_root_target.linear();
  if ((R.transpose() * R - Mat3::Identity()).norm() > 1e-6 || R.determinant() < 0) {
    return InvalidInput("SolveIk: target rotation is not a proper rotation matrix");
  }
  if (!q_seed.allFinite()) return InvalidInput("SolveIk: seed has non-finite entries");
  if (options.locked_joint >= n) {
    return InvalidInput("SolveIk: locked_joint " + std::to_string(options.locked_joint) +
                        " is not a joint of the " + std::to_string(n) + "-joint chain");
  }

  const Eigen::VectorXd q_ref = arm.Clamp(q_seed);
  const Solver solver(arm, X_root_target, q_ref, options);
  IkSolution best;
  double best_dist = std::numeric_limits<double>::infinity();
  double best_residual_merit = std::numeric_limits<double>::infinity();
  TaskError best_residual;
  int total_iterations = 0;
  int attempts = 0;

  auto consider = [&](const Attempt& a) {
    ++attempts;
    total_iterations += a.iterations;
    if (a.err.merit < best_residual_merit) {
      best_residual_merit = a.err.merit;
      best_residual = a.err;
    }
    if (!a.converged) return;
    const double dist = (a.q - q_seed).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best.q = a.q;
      best.position_error_m = a.err.position_m;
      best.rotation_error_rad = a.err.rotation_rad;
      best.solver = a.solver;
    }
  };

  const IkSolverKind first =
      options.solver == IkSolverKind::kSqp ? IkSolverKind::kSqp : IkSolverKind::kDls;
  consider(solver.RunWith(first, q_seed));
  if (!std::isfinite(best_dist) && options.solver == IkSolverKind::kRace) {
    consider(solver.RunWith(IkSolverKind::kSqp, q_seed));
  }
  int restarts_used = 0;
  if (!std::isfinite(best_dist)) {
    Rng rng(options.seed);
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < options.restarts; ++r) {
      if (options.time_budget_s > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
              options.time_budget_s) {
        break;
      }
      Eigen::VectorXd q0 = RandomConfiguration(arm, &rng);
      if (options.locked_joint >= 0) q0[options.locked_joint] = q_ref[options.locked_joint];
      // The race alternates, SQP first (DLS has just had the seed).
      IkSolverKind kind = first;
      if (options.solver == IkSolverKind::kRace) {
        kind = r % 2 == 0 ? IkSolverKind::kSqp : IkSolverKind::kDls;
      }
      consider(solver.RunWith(kind, q0));
      ++restarts_used;
    }
  }
  if (!std::isfinite(best_dist)) {
    std::ostringstream os;
    os << "SolveIk(" << arm.root_name() << " -> " << arm.tip_name() << "): no solution within "
       << options.position_tolerance_m << " m / " << options.rotation_tolerance_rad << " rad after "
       << attempts << " attempts (" << total_iterations << " iterations); best residual "
       << best_residual.position_m << " m, " << best_residual.rotation_rad << " rad";
    return NoSolution(os.str());
  }
  best.iterations = total_iterations;
  best.restarts_used = restarts_used;
  return best;
}

}  // namespace autograsp::robot
