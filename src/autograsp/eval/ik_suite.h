#pragma once
/// `autograsp eval ik`: the manipulator's IK (robot/inverse_kinematics.h) on
/// reachable targets. Sample i draws a configuration uniformly within the
/// joint limits from (seed, i), takes its tool pose by forward kinematics as
/// the target, and solves from the chain's home configuration. Written in the
/// eval schema of docs/design.md: one trial per sample, success = SolveIk
/// converged (within its tolerances and the joint limits); metrics
/// position_error_mm, rotation_error_mrad, iterations, restarts; timing solve
/// (wall time of one call on one thread, ms).
#include <cstdint>
#include <functional>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {

struct IkEvalOptions {
  int samples = 10000;  ///< >= 1
  uint64_t seed = 1;
  robot::IkOptions ik;  ///< the solver's options (its seed is drawn per sample)
  Status Check() const;
};

/// Runs the eval (suite "ik"). `progress(done, total)` every 100 samples.
Result<SuiteReport> RunIkEval(const robot::RobotPackage& package, const IkEvalOptions& options,
                              const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::eval
