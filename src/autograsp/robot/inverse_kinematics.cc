#include "autograsp/robot/inverse_kinematics.h"

#include <Eigen/Cholesky>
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
  return Status::Ok();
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

  const Eigen::VectorXd q_ref = arm.Clamp(q_seed);
  const Solver solver(arm, X_root_target, q_ref, options);
  IkSolution best;
  double best_dist = std::numeric_limits<double>::infinity();
  double best_residual_merit = std::numeric_limits<double>::infinity();
  TaskError best_residual;
  int total_iterations = 0;

  auto consider = [&](const Attempt& a) {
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
    }
  };

  consider(solver.Run(q_seed));
  int restarts_used = 0;
  if (!std::isfinite(best_dist)) {
    Rng rng(options.seed);
    for (int r = 0; r < options.restarts; ++r) {
      consider(solver.Run(RandomConfiguration(arm, &rng)));
      ++restarts_used;
    }
  }
  if (!std::isfinite(best_dist)) {
    std::ostringstream os;
    os << "SolveIk(" << arm.root_name() << " -> " << arm.tip_name() << "): no solution within "
       << options.position_tolerance_m << " m / " << options.rotation_tolerance_rad << " rad after "
       << 1 + restarts_used << " attempts (" << total_iterations << " iterations); best residual "
       << best_residual.position_m << " m, " << best_residual.rotation_rad << " rad";
    return NoSolution(os.str());
  }
  best.iterations = total_iterations;
  best.restarts_used = restarts_used;
  return best;
}

}  // namespace autograsp::robot
