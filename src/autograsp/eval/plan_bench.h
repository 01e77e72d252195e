#pragma once
/// `autograsp plan-bench`: planners on a problem file (planning/problem_file.h)
/// for a robot package's manipulator, each written in the eval schema of
/// docs/design.md: one trial per valid problem (seed = options.seed + its
/// position in the file). The planners take turns problem by problem, so that
/// a change in the host's speed affects them alike. A trial succeeds when the
/// planner returns a path and every segment of it is collision-free when
/// checked again at the validation resolution (1 mm of sphere motion, 0.01 rad
/// of joint motion) under the planner's geometry without padding. Problems
/// whose start or goal is invalid under the planning model are not trials:
/// they are counted in the suite metric invalid_problems and listed on stderr.
///
/// Planners and their geometry: rrtc (planning/rrt_connect.h), ompl-rrtc and
/// ompl-bkpiece (planning/ompl_planner.h) check with the sphere model's batch
/// kernel; rrtc-fcl and ompl-rrtc-fcl check every state with FCL on the exact
/// primitives. Each plans with its geometry padded by half the segment
/// resolution (docs/planning.md).
///
/// Every validated path is then timed under the package's joint speed and
/// acceleration limits (planning/waypoint_trajectory.h) and checked at 1 kHz;
/// a sample over a limit fails the trial. Suite metric `timed` is 0 when the
/// package gives no acceleration limits (then nothing is timed).
///
/// Metrics: path_length_rad, waypoints, nodes, states_checked, checks_per_s
/// (states checked per second of planning), trajectory_duration_s,
/// peak_velocity_ratio and peak_acceleration_ratio (largest |qd| / limit, |qdd|
/// / limit), limit_violations, success_<family> (1 or 0); timings: plan
/// (search and shortcutting), search, shortcut, ms.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/planning/problem_file.h"
#include "autograsp/planning/rrt_connect.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {

/// The planners plan-bench knows.
const std::vector<std::string>& PlanBenchPlanners();

struct PlanBenchOptions {
  /// One or more of PlanBenchPlanners(); the first is the one compared.
  std::vector<std::string> planners = {"rrtc"};
  planning::RrtConnectOptions rrtc;
  /// The planner's segment resolution: 1 cm of sphere motion (the sphere
  /// model's overshoot is the margin; every path is validated at 1 mm).
  planning::ArmCheckOptions check = {0.01, 0.05};
  /// The validation's resolution.
  planning::ArmCheckOptions validate = {0.001, 0.01};
  uint64_t seed = 1;
  Status Check() const;
};

/// Runs the bench: one report per planner, in options.planners' order (suite
/// "plan-bench-<planner>"). `progress(done, total)` after each problem;
/// `note(line)` for an invalid problem. Errors: bad options, a collision
/// model the package cannot give.
Result<std::vector<SuiteReport>> RunPlanBench(
    const robot::RobotPackage& package, const std::vector<planning::PlanningProblem>& problems,
    const PlanBenchOptions& options, const std::function<void(int, int)>& progress = {},
    const std::function<void(const std::string&)>& note = {});

}  // namespace autograsp::eval
