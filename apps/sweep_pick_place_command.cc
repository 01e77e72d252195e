// autograsp sweep pick-place: the pick-place suite at each value of one fault
// (eval/fault_sweep.h); writes sweep.json, sweep.png and each value's report.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/eval/fault_sweep.h"

namespace autograsp::apps {

Command AddSweepPickPlaceCommand(CLI::App& sweep) {
  struct Settings {
    std::string param;
    std::vector<double> values;
    int trials = 20;
    uint64_t seed = 1;
    std::string out_dir;
    WorldOptions world;
    std::string instance_errors = "on";
    RobotOptions robot;
  };
  auto s = std::make_shared<Settings>();
  std::string faults;
  for (const eval::SweepParameter& p : eval::PickPlaceSweepParameters()) {
    faults += "\n  " + p.name + " (" + p.unit + "): " + p.description;
  }
  Command command;
  command.app = sweep.add_subcommand(
      "pick-place", "the pick-place suite at each value of one fault; faults:" + faults);
  CLI::App* cmd = command.app;
  cmd->add_option("--param", s->param, "the fault to vary (see above)")->required();
  cmd->add_option("--values", s->values, "its values, comma-separated (e.g. 0,0.1,0.2)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--trials", s->trials, "trials per value");
  cmd->add_option("--seed", s->seed, "suite seed: the same scenes and robots at every value");
  cmd->add_option("--out", s->out_dir, "output directory")->required();
  AddWorldOptions(cmd, &s->world);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  AddRobotOptions(cmd, &s->robot);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    if (const Status d = ApplyRobotDefaults(root, &s->robot, nullptr); !d.ok()) return Fail(d);
    eval::SweepOptions o;
    o.parameter = s->param;
    o.values = s->values;
    o.suite.trials = s->trials;
    o.suite.seed = s->seed;
    o.suite.out_dir = s->out_dir;
    o.suite.trial.root_dir = root;
    o.suite.trial.instance_errors = InstanceErrors(s->instance_errors);
    o.suite.calibration.root_dir = root;
    o.suite.trial.scene = s->robot.scene;
    s->world.ApplyTo(&o.suite.trial);
    const bool tty = StderrIsTerminal();
    int done = 0;
    const int total = s->trials * static_cast<int>(s->values.size());
    auto r = eval::RunSweep(o, [&](int k, const eval::TrialRecord& t) {
      ++done;
      if (tty) {
        std::fprintf(stderr, "[%d/%d] %s=%g seed %llu %s %s\n", done, total, s->param.c_str(),
                     s->values[static_cast<size_t>(k)], static_cast<unsigned long long>(t.seed),
                     t.success ? "ok" : "FAIL", t.failure_reason.c_str());
      }
    });
    if (!r.ok()) return Fail(r.status());
    bool all_ok = true;
    for (const eval::SweepPoint& p : *r) {
      std::printf("%s = %g: %d / %d (Wilson 95 %%: %.2f-%.2f), position error mean %.2f mm\n",
                  s->param.c_str(), p.value, p.successes, p.trials, p.wilson_lo, p.wilson_hi,
                  p.position_error_mm_mean);
      all_ok = all_ok && p.successes == p.trials;
    }
    std::printf("wrote %s/sweep.json and %s/sweep.png\n", s->out_dir.c_str(), s->out_dir.c_str());
    return all_ok ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
