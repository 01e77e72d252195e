// autograsp plan-bench: motion planners on a problem file, one trial per
// valid problem, in the eval schema (eval/plan_bench.h); exit status 3 if a
// problem was not solved by one of them.
#include <cstdio>
#include <memory>
#include <sstream>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/plan_bench.h"
#include "autograsp/math/statistics.h"

namespace autograsp::apps {

namespace {

/// Every successful trial's plan time, ms.
std::vector<double> PlanTimes(const eval::SuiteReport& r) {
  std::vector<double> out;
  for (const eval::TrialRecord& t : r.trials) {
    auto it = t.timings_ms.find("plan");
    if (t.success && it != t.timings_ms.end()) out.push_back(it->second[0]);
  }
  return out;
}

}  // namespace

Command AddPlanBenchCommand(CLI::App& app) {
  struct Settings {
    std::string robot = "panda_like", problems, out;
    eval::PlanBenchOptions options;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = app.add_subcommand(
      "plan-bench", "run motion planners on a problem file (plan-problems) and compare them");
  CLI::App* cmd = command.app;
  cmd->add_option("--problems", s->problems, "problem file (planning/problem_file.h format)")
      ->required();
  cmd->add_option("--robot", s->robot, "robot package under models/robots/");
  cmd->add_option("--planner", s->options.planners,
                  "planners, comma-separated, the first compared with the others: rrtc, rrtc-fcl, "
                  "ompl-rrtc, ompl-bkpiece, ompl-rrtc-fcl")
      ->delimiter(',');
  cmd->add_option("--time-budget", s->options.rrtc.time_budget_s, "search budget per problem, s");
  cmd->add_option("--resolution", s->options.check.max_step_m,
                  "planners' segment resolution: largest sphere motion between checked states, m");
  cmd->add_option("--seed", s->options.seed, "planner seed of the first problem (+1 each)");
  cmd->add_option("--out", s->out,
                  "output directory (one planner), or the parent of one directory per planner")
      ->required();
  command.run = [s](const std::string& root) {
    Result<robot::RobotPackage> package =
        robot::LoadRobotPackage(root + "/models/robots/" + s->robot);
    if (!package.ok()) return Fail(package.status());
    const int dof = static_cast<int>(package->description.manipulator_chain().joints.size());
    auto problems = planning::LoadPlanningProblems(s->problems, dof);
    if (!problems.ok()) return Fail(problems.status());
    auto progress = MakeProgress("problems", static_cast<int>(problems->size()));
    auto r = eval::RunPlanBench(
        *package, *problems, s->options, [&](int done, int) { progress->Update(done); },
        [&](const std::string& line) { progress->Note("invalid problem: " + line); });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    const bool several = r->size() > 1;
    std::vector<eval::TrialRecord> all;
    for (size_t k = 0; k < r->size(); ++k) {
      const std::string dir = several ? s->out + "/" + s->options.planners[k] : s->out;
      const Status w = eval::WriteSuiteReport(dir, (*r)[k]);
      if (!w.ok()) return Fail(w);
      all.insert(all.end(), (*r)[k].trials.begin(), (*r)[k].trials.end());
      if (!several) std::printf("%s\n", eval::SummaryJson((*r)[k]).c_str());
    }
    // The comparison: each planner's median and p95 plan time and the ratio of
    // its median to the first planner's, measured in this one run.
    const double first_median = Quantile(PlanTimes((*r)[0]), 0.5);
    std::ostringstream json;
    json << "{\"problems\": " << problems->size() << ", \"planners\": [";
    std::printf("%-15s %9s %12s %12s %16s\n", "planner", "solved", "median_ms", "p95_ms",
                "median_vs_first");
    for (size_t k = 0; k < r->size(); ++k) {
      const std::vector<double> times = PlanTimes((*r)[k]);
      const double median = times.empty() ? 0 : Quantile(times, 0.5);
      const double p95 = times.empty() ? 0 : Quantile(times, 0.95);
      const int solved = eval::CountSuccesses((*r)[k].trials);
      const double ratio = first_median > 0 ? median / first_median : 0;
      std::printf("%-15s %4d/%-4zu %12.3f %12.3f %15.1fx\n", s->options.planners[k].c_str(), solved,
                  (*r)[k].trials.size(), median, p95, ratio);
      json << (k ? ", " : "") << "{\"name\": \"" << s->options.planners[k]
           << "\", \"successes\": " << solved << ", \"trials\": " << (*r)[k].trials.size()
           << ", \"median_plan_ms\": " << median << ", \"p95_plan_ms\": " << p95
           << ", \"median_ratio_to_first\": " << ratio << "}";
    }
    json << "]}\n";
    if (several) {
      const Status w = WriteFileAtomic(s->out + "/comparison.json", json.str());
      if (!w.ok()) return Fail(w);
      std::printf(
          "wrote %s/<planner>/summary.json, summary.png, trials.jsonl and %s/comparison.json\n",
          s->out.c_str(), s->out.c_str());
    } else {
      std::printf("wrote %s/summary.json, summary.png and %s/trials.jsonl\n", s->out.c_str(),
                  s->out.c_str());
    }
    return TrialsExitStatus(all, "plans (no validated path)");
  };
  return command;
}

}  // namespace autograsp::apps
