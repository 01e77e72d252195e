#include "autograsp/eval/plan_bench.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/collision/robot_collision_model.h"
#include "autograsp/planning/ompl_planner.h"
#include "autograsp/planning/waypoint_trajectory.h"

namespace autograsp::eval {

const std::vector<std::string>& PlanBenchPlanners() {
  static const std::vector<std::string> p = {"rrtc", "rrtc-fcl", "ompl-rrtc", "ompl-bkpiece",
                                             "ompl-rrtc-fcl"};
  return p;
}

Status PlanBenchOptions::Check() const {
  const auto& known = PlanBenchPlanners();
  if (planners.empty()) return InvalidInput("plan-bench: no planner given");
  for (const std::string& planner : planners) {
    if (std::find(known.begin(), known.end(), planner) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      return InvalidInput("plan-bench: unknown planner '" + planner + "' (planners: " + list + ")");
    }
  }
  AG_RETURN_IF_ERROR(rrtc.Check());
  AG_RETURN_IF_ERROR(check.Check());
  return validate.Check();
}

namespace {

bool UsesFcl(const std::string& planner) {
  return planner.size() > 4 && planner.compare(planner.size() - 4, 4, "-fcl") == 0;
}

Result<planning::JointPlan> Plan(const std::string& planner,
                                 const planning::ConfigurationChecker& checker,
                                 const planning::PlanningProblem& p,
                                 const planning::RrtConnectOptions& rrtc, uint64_t seed) {
  if (planner == "rrtc" || planner == "rrtc-fcl") {
    planning::RrtConnectOptions o = rrtc;
    o.seed = seed;
    return planning::PlanRrtConnect(checker, p.start, p.goal, o);
  }
  planning::OmplOptions o;
  o.planner = planner == "ompl-bkpiece" ? planning::OmplPlannerKind::kBkpiece
                                        : planning::OmplPlannerKind::kRrtConnect;
  o.range_rad = rrtc.range_rad;
  o.time_budget_s = rrtc.time_budget_s;
  o.seed = seed;
  return planning::PlanWithOmpl(checker, p.start, p.goal, o);
}

}  // namespace

Result<std::vector<SuiteReport>> RunPlanBench(
    const robot::RobotPackage& package, const std::vector<planning::PlanningProblem>& problems,
    const PlanBenchOptions& options, const std::function<void(int, int)>& progress,
    const std::function<void(const std::string&)>& note) {
  AG_RETURN_IF_ERROR(options.Check());
  Result<collision::RobotCollisionModel> model = collision::ManipulatorCollisionModel(package);
  if (!model.ok()) return model.status();
  // The planners' models: every primitive padded by half the segment
  // resolution, so that a segment clear at its checked states is clear
  // everywhere between them without the padding (docs/planning.md).
  const double padding = 0.5 * options.check.max_step_m;
  collision::CollisionModelOptions padded_options;
  padded_options.padding_m = padding;
  Result<collision::RobotCollisionModel> padded =
      collision::ManipulatorCollisionModel(package, padded_options);
  if (!padded.ok()) return padded.status();
  // Timing limits: the package's joint speed and acceleration limits (no
  // timing when it gives none).
  const robot::ChainDescription& chain = package.description.manipulator_chain();
  planning::TimingLimits limits;
  limits.max_velocity = chain.max_velocity_rad_s;
  limits.max_acceleration = chain.max_acceleration_rad_s2;
  const bool timed = limits.Check(model->dof()).ok();
  std::vector<SuiteReport> reports(options.planners.size());
  for (size_t k = 0; k < reports.size(); ++k) {
    SuiteReport& report = reports[k];
    report.suite = "plan-bench-" + options.planners[k];
    report.seed = options.seed;
    report.metric_units = {{"path_length_rad", "rad"},
                           {"waypoints", "count"},
                           {"nodes", "count"},
                           {"states_checked", "count"},
                           {"checks_per_s", "1/s"},
                           {"trajectory_duration_s", "s"},
                           {"peak_velocity_ratio", "fraction"},
                           {"peak_acceleration_ratio", "fraction"},
                           {"limit_violations", "count"}};
  }
  std::vector<int> invalid(reports.size(), 0);
  for (size_t i = 0; i < problems.size(); ++i) {
    const planning::PlanningProblem& p = problems[i];
    auto checker = collision::CollisionChecker::Create(*model, p.obstacles);
    if (!checker.ok()) return checker.status();
    auto padded_checker = collision::CollisionChecker::Create(*padded, p.obstacles);
    if (!padded_checker.ok()) return padded_checker.status();
    for (size_t k = 0; k < reports.size(); ++k) {
      const std::string& planner = options.planners[k];
      std::unique_ptr<planning::ConfigurationChecker> coarse, fine;
      if (UsesFcl(planner)) {
        auto c = planning::FclConfigurationChecker::Create(*checker, options.check, padding);
        auto f = planning::FclConfigurationChecker::Create(*checker, options.validate);
        if (!c.ok()) return c.status();
        if (!f.ok()) return f.status();
        coarse = std::make_unique<planning::FclConfigurationChecker>(std::move(*c));
        fine = std::make_unique<planning::FclConfigurationChecker>(std::move(*f));
      } else {
        auto c = planning::ArmConfigurationChecker::Create(*padded_checker, options.check);
        auto f = planning::ArmConfigurationChecker::Create(*checker, options.validate);
        if (!c.ok()) return c.status();
        if (!f.ok()) return f.status();
        coarse = std::make_unique<planning::ArmConfigurationChecker>(std::move(*c));
        fine = std::make_unique<planning::ArmConfigurationChecker>(std::move(*f));
      }
      std::string why;
      if (p.start.size() != coarse->dof() || p.goal.size() != coarse->dof()) {
        why = "start or goal has the wrong number of joints";
      } else if (!coarse->StateValid(p.start)) {
        why = "start invalid: " + coarse->DescribeInvalid(p.start);
      } else if (!coarse->StateValid(p.goal)) {
        why = "goal invalid: " + coarse->DescribeInvalid(p.goal);
      }
      SuiteReport& report = reports[k];
      if (!why.empty()) {
        ++invalid[k];
        if (note) {
          note(planner + ": " + p.family + " " + std::to_string(p.index) + " (line " +
               std::to_string(p.line) + "): " + why);
        }
        continue;
      }
      TrialRecord t;
      t.trial = static_cast<int>(report.trials.size());
      t.seed = options.seed + i;
      const int64_t checks_before = coarse->states_checked();
      Result<planning::JointPlan> plan = Plan(planner, *coarse, p, options.rrtc, t.seed);
      const int64_t checks = coarse->states_checked() - checks_before;
      if (!plan.ok()) {
        t.failure_reason = "plan: " + std::string(StatusCodeName(plan.status().code())) + ": " +
                           plan.status().message();
      } else {
        const double plan_s = plan->search_s + plan->shortcut_s;
        t.timings_ms["plan"] = {1e3 * plan_s};
        t.timings_ms["search"] = {1e3 * plan->search_s};
        t.timings_ms["shortcut"] = {1e3 * plan->shortcut_s};
        t.metrics["path_length_rad"] = {plan->length_rad};
        t.metrics["waypoints"] = {static_cast<double>(plan->waypoints.size())};
        t.metrics["nodes"] = {static_cast<double>(plan->nodes)};
        t.metrics["states_checked"] = {static_cast<double>(checks)};
        if (plan_s > 0) t.metrics["checks_per_s"] = {checks / plan_s};
        const auto& w = plan->waypoints;
        for (size_t s = 0; s < w.size() && t.failure_reason.empty(); ++s) {
          if (!fine->StateValid(w[s])) {
            t.failure_reason = "validate: waypoint " + std::to_string(s) + " of " +
                               std::to_string(w.size()) +
                               " is invalid: " + fine->DescribeInvalid(w[s]);
          } else if (s > 0 && !fine->MotionValid(w[s - 1], w[s])) {
            std::ostringstream os;
            os << "validate: segment " << s << " of " << w.size() - 1
               << " is in collision at 1 mm resolution";
            t.failure_reason = os.str();
          }
        }
        t.wall_time_s = plan_s;
        if (timed && t.failure_reason.empty()) {
          auto trajectory = planning::WaypointTrajectory::Create(w, limits);
          if (!trajectory.ok()) return trajectory.status();
          const planning::LimitCheck c = planning::CheckLimits(*trajectory, limits, 1000);
          t.metrics["trajectory_duration_s"] = {trajectory->duration_s()};
          t.metrics["peak_velocity_ratio"] = {c.peak_velocity_ratio};
          t.metrics["peak_acceleration_ratio"] = {c.peak_acceleration_ratio};
          t.metrics["limit_violations"] = {static_cast<double>(c.violations())};
          if (c.violations() > 0) {
            t.failure_reason = "timing: " + std::to_string(c.violations()) + " of " +
                               std::to_string(c.samples) + " samples at 1 kHz break a limit";
          }
        }
      }
      t.success = t.failure_reason.empty();
      t.metrics["success_" + p.family] = {t.success ? 1.0 : 0.0};
      report.metric_units["success_" + p.family] = "fraction";
      report.trials.push_back(std::move(t));
    }
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(problems.size()));
  }
  for (size_t k = 0; k < reports.size(); ++k) {
    reports[k].suite_metrics["invalid_problems"] = {"count", static_cast<double>(invalid[k])};
    reports[k].suite_metrics["problems"] = {"count", static_cast<double>(problems.size())};
    reports[k].suite_metrics["timed"] = {"bool", timed ? 1.0 : 0.0};
  }
  return reports;
}

}  // namespace autograsp::eval
