#pragma once
/// OMPL's planners (the Open Motion Planning Library, Debian's libompl-dev
/// 1.5) on a ConfigurationChecker, as the familiar baseline RRT-Connect is
/// measured against: OMPL asks our checker (the sphere model's batch kernel,
/// or FCL through FclConfigurationChecker) for states and segments, so the
/// comparison is of the planners and checkers, not of their geometry. The
/// path is shortened with OMPL's own PathSimplifier (reduceVertices, then
/// shortcutPath). OMPL's headers stay in ompl_planner.cc.
#include <cstdint>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/planning/rrt_connect.h"

namespace autograsp::planning {

enum class OmplPlannerKind {
  kRrtConnect,  ///< ompl::geometric::RRTConnect
  kBkpiece,     ///< ompl::geometric::BKPIECE1
};

struct OmplOptions {
  OmplPlannerKind planner = OmplPlannerKind::kRrtConnect;
  double range_rad = 1.0;      ///< the planner's range, as RrtConnectOptions', rad, > 0
  double time_budget_s = 1.0;  ///< solve() budget, s, > 0
  /// OMPL draws from one process-wide generator; its seed is set once, by
  /// the first plan of the process.
  uint64_t seed = 1;
  Status Check() const;
};

/// Plans with OMPL. Only an exact solution is returned (kTimeout otherwise,
/// never OMPL's approximate one); kInvalidInput for an invalid start or goal,
/// as PlanRrtConnect. JointPlan::nodes is OMPL's vertex count (planner data).
Result<JointPlan> PlanWithOmpl(const ConfigurationChecker& checker, const Eigen::VectorXd& q_start,
                               const Eigen::VectorXd& q_goal, const OmplOptions& options = {});

}  // namespace autograsp::planning
