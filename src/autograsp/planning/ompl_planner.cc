#include "autograsp/planning/ompl_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace autograsp::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Status OmplOptions::Check() const {
  if (!(range_rad > 0) || !std::isfinite(range_rad))
    return InvalidInput("OmplOptions: range_rad must be finite and > 0 rad");
  if (!(time_budget_s > 0) || !std::isfinite(time_budget_s))
    return InvalidInput("OmplOptions: time_budget_s must be finite and > 0 s");
  return Status::Ok();
}

namespace {

Eigen::VectorXd ToVector(const ob::State* s, int n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int j = 0; j < n; ++j) q[j] = r->values[j];
  return q;
}

/// Segments through ConfigurationChecker::MotionValid.
class CheckerMotionValidator : public ob::MotionValidator {
 public:
  CheckerMotionValidator(const ob::SpaceInformationPtr& si, const ConfigurationChecker& c)
      : ob::MotionValidator(si), checker_(c) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const int n = checker_.dof();
    // Both ends: OMPL's shortcutting joins interpolated states, which need
    // not be valid at the checker's padding.
    if (!checker_.StateValid(ToVector(s1, n)) || !checker_.StateValid(ToVector(s2, n))) {
      ++invalid_;
      return false;
    }
    const bool ok = checker_.MotionValid(ToVector(s1, n), ToVector(s2, n));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  /// The last valid state along s1 -> s2, by the checker's own states in order.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const int n = checker_.dof();
    const Eigen::VectorXd a = ToVector(s1, n), b = ToVector(s2, n);
    const int intervals = checker_.SegmentStates(a, b) + 1;
    double last = 0;
    for (int i = 1; i <= intervals; ++i) {
      const double t = static_cast<double>(i) / intervals;
      if (!checker_.StateValid(a + t * (b - a))) break;
      last = t;
    }
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last, last_valid.first);
    last_valid.second = last;
    const bool ok = last >= 1;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  const ConfigurationChecker& checker_;
};

}  // namespace

Result<JointPlan> PlanWithOmpl(const ConfigurationChecker& checker, const Eigen::VectorXd& q_start,
                               const Eigen::VectorXd& q_goal, const OmplOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  static std::once_flag once;
  std::call_once(once, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(options.seed));
  });
  const int n = checker.dof();
  if (options.planner == OmplPlannerKind::kBkpiece && n < 3) {
    // Its default projection below three dimensions (the identity) resizes a
    // fixed-size Eigen::Ref in OMPL 1.5.2 and aborts. A projection made here
    // instead would put OMPL's Eigen objects into this program's own code,
    // where an ASan build frees them with another allocator.
    return InvalidInput("PlanWithOmpl: BKPIECE1 needs 3 or more joints with OMPL 1.5.2");
  }
  AG_RETURN_IF_ERROR(CheckStartAndGoal(checker, q_start, q_goal, "PlanWithOmpl"));
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int j = 0; j < n; ++j) {
    bounds.setLow(j, checker.lower()[j]);
    bounds.setHigh(j, checker.upper()[j]);
  }
  space->setBounds(bounds);

  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker(
      [&checker, n](const ob::State* s) { return checker.StateValid(ToVector(s, n)); });
  si->setMotionValidator(std::make_shared<CheckerMotionValidator>(si, checker));
  ob::PlannerPtr planner;
  if (options.planner == OmplPlannerKind::kRrtConnect) {
    auto p = std::make_shared<og::RRTConnect>(si);
    p->setRange(options.range_rad);
    planner = p;
  } else {
    auto p = std::make_shared<og::BKPIECE1>(si);
    p->setRange(options.range_rad);
    planner = p;
  }
  ss.setPlanner(planner);
  ob::ScopedState<> start(space), goal(space);
  for (int j = 0; j < n; ++j) {
    start[j] = q_start[j];
    goal[j] = q_goal[j];
  }
  ss.setStartAndGoalStates(start, goal);
  ss.setup();
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const ob::PlannerStatus status = ss.solve(options.time_budget_s);
  const Clock::time_point t1 = Clock::now();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    return Status(StatusCode::kTimeout, std::string("PlanWithOmpl: ") + status.asString() +
                                            " within " + std::to_string(options.time_budget_s) +
                                            " s");
  }
  og::PathGeometric path = ss.getSolutionPath();
  JointPlan plan;
  plan.waypoints_before_shortcut = static_cast<int>(path.getStateCount());
  og::PathSimplifier simplifier(si);
  simplifier.reduceVertices(path);
  simplifier.shortcutPath(path);
  const Clock::time_point t2 = Clock::now();
  plan.search_s = std::chrono::duration<double>(t1 - t0).count();
  plan.shortcut_s = std::chrono::duration<double>(t2 - t1).count();
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  plan.nodes = static_cast<int>(data.numVertices());
  for (size_t i = 0; i < path.getStateCount(); ++i)
    plan.waypoints.push_back(ToVector(path.getState(i), n));
  plan.length_rad = PathLength(plan.waypoints);
  return plan;
}

}  // namespace autograsp::planning
