#pragma once
/// `autograsp eval ik`: the manipulator's IK (robot/inverse_kinematics.h) on
/// reachable targets. Sample i draws a configuration uniformly within the
/// joint limits from (seed, i), takes its tool pose by forward kinematics as
/// the target, and solves from the chain's home configuration. Written in the
/// eval schema of docs/design.md: one trial per sample, success = SolveIk
/// converged (within its tolerances and the joint limits); metrics
/// position_error_mm, rotation_error_mrad, iterations, restarts, sqp (1 when
/// the SQP attempt gave the answer), limit_term and manipulability of the
/// solution (ik_redundancy.h's cost terms); timing solve (wall time of one
/// call on one thread, ms). With `redundancy` each target is solved by
/// SolveIkRedundant instead (the redundant joint sampled, no clearance
/// function), adding samples_solved; the suite is then "ik-redundancy".
#include <cstdint>
#include <functional>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/robot/ik_redundancy.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {

struct IkEvalOptions {
  int samples = 10000;  ///< >= 1
  uint64_t seed = 1;
  robot::IkOptions ik;  ///< the solver's options (its seed is drawn per sample)
  bool redundancy = false;
  robot::RedundancyOptions
      redundancy_options;  ///< with `redundancy` (its ik.seed drawn per sample)
  Status Check() const;
};

/// Runs the eval (suite "ik"). `progress(done, total)` every 100 samples.
Result<SuiteReport> RunIkEval(const robot::RobotPackage& package, const IkEvalOptions& options,
                              const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::eval
