#pragma once
/// Numerical inverse kinematics for an ArmKinematics chain: damped least squares
/// with Levenberg-Marquardt adaptive damping, joint-limit clamping (joints at a
/// limit that the step would push further are frozen for that step), a
/// null-space pull toward the seed (7-DOF redundancy), and seeded random
/// restarts within the limits.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp {
class Rng;
}  // namespace autograsp

namespace autograsp::robot {

/// Which local solver SolveIk runs on each attempt.
enum class IkSolverKind {
  kDls,   ///< damped least squares (Levenberg-Marquardt) with a null-space pull
  kSqp,   ///< NLopt's SLSQP on the squared pose error, joint limits as bounds
  kRace,  ///< both, alternating (see SolveIk): the first to converge wins
};
/// "dls", "sqp" or "race".
const char* IkSolverName(IkSolverKind kind);
/// The kind named `name` ("dls", "sqp", "race"); kInvalidInput otherwise.
Result<IkSolverKind> ParseIkSolver(const std::string& name);

/// Options of SolveIk.
struct IkOptions {
  IkSolverKind solver = IkSolverKind::kRace;
  int max_iterations = 200;              ///< iterations per attempt (seed or restart), > 0
  double position_tolerance_m = 1e-4;    ///< converged when |p_target - p_tip| <= this, m
  double rotation_tolerance_rad = 1e-3;  ///< and the rotation error angle <= this, rad
  int restarts = 20;                     ///< random restarts after the seed attempt fails, >= 0
  uint64_t seed = 1;                     ///< seed of the restart sampler
  double damping = 1e-2;                 ///< initial LM damping added to J J^T's diagonal, m^2, > 0
  double rotation_weight = 1.0;          ///< weight of rotation error rows, m/rad, > 0
  double null_space_gain =
      0.1;  ///< fraction of (q_seed - q) pulled in the null space per step, [0, 1]
  /// Wall-clock limit of the random restarts, s, >= 0; 0: none (the restart
  /// count alone ends them, so the answer depends only on the inputs).
  double time_budget_s = 0;
  /// A joint held at the seed's value (clamped into its limits) by every
  /// attempt, the random restarts included; -1: none. Redundancy resolution
  /// samples a 7-DOF arm's redundant joint this way (ik_redundancy.h).
  int locked_joint = -1;
  /// InvalidInput naming the first bad field.
  Status Check() const;
};

/// A converged IK solution.
struct IkSolution {
  Eigen::VectorXd q;              ///< joint angles within the limits, rad
  double position_error_m = 0;    ///< |p_target - p_tip(q)|, m
  double rotation_error_rad = 0;  ///< angle of R_tip(q)^T R_target, rad
  int iterations = 0;             ///< iterations over all attempts made
  int restarts_used = 0;          ///< random restarts run (0 when the seed attempt converged)
  IkSolverKind solver = IkSolverKind::kDls;  ///< the solver of the attempt returned
};

/// Finds q with ForwardKinematics(q) = X_root_target (tip frame in the root
/// frame). The attempt from `q_seed` (clamped into the limits) is returned as
/// soon as it converges; otherwise `restarts` attempts from uniform random q
/// within the limits ([-pi, pi] for unlimited joints) are run and the converged
/// solution closest to the seed (Euclidean in joint space) is returned.
/// With kRace (in the manner of TRAC-IK, but on one thread, so that the answer
/// is a function of the inputs): DLS from the seed, then SQP from the seed if
/// DLS did not converge, then the restarts alternate DLS and SQP.
/// Errors: kInvalidInput for bad options or a non-finite / non-rigid target or a
/// non-finite seed; kNoSolution (with the best residual in the message) when no
/// attempt converges. A seed of the wrong size throws UsageError.
/// A configuration drawn uniformly within the joint limits, joint by joint
/// ([-pi, pi] for an unlimited joint): SolveIk's restarts.
Eigen::VectorXd RandomConfiguration(const ArmKinematics& arm, Rng* rng);

Result<IkSolution> SolveIk(const ArmKinematics& arm, const Pose& X_root_target,
                           const Eigen::VectorXd& q_seed, const IkOptions& options = IkOptions());

}  // namespace autograsp::robot
