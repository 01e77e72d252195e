// autograsp sweep pick-place: the pick-place suite at each value of one fault
// (eval/fault_sweep.h); writes sweep.json, sweep.png and each value's report.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/fault_sweep.h"

namespace autograsp::apps {

Command AddSweepPickPlaceCommand(CLI::App& sweep) {
  struct Settings {
    std::string param;
    std::vector<double> values;
    PickPlaceSuiteArgs suite;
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
  s->suite.AddTo(cmd, "suite seed: the same scenes and robots at every value");
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::SweepOptions o;
    o.parameter = s->param;
    o.values = s->values;
    if (const Status d = s->suite.ToSuiteOptions(root, &o.suite); !d.ok()) return Fail(d);
    int done = 0;
    const int total = o.suite.trials * static_cast<int>(s->values.size());
    auto progress = MakeProgress("trials", total);
    auto r = eval::RunSweep(o, [&](int k, const eval::TrialRecord& t) {
      ++done;
      char value[64];
      std::snprintf(value, sizeof value, "%s=%g", s->param.c_str(),
                    s->values[static_cast<size_t>(k)]);
      if (!t.success) {
        progress->Note(std::string(value) + " trial " + std::to_string(t.trial) + " seed " +
                       std::to_string(t.seed) + " FAIL " + t.failure_reason);
      }
      progress->Update(done, value);
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    bool all_ok = true;
    for (const eval::SweepPoint& p : *r) {
      std::printf("%s = %g: %d / %d (Wilson 95 %%: %.2f-%.2f), position error mean %.2f mm\n",
                  s->param.c_str(), p.value, p.successes, p.trials, p.wilson_lo, p.wilson_hi,
                  p.position_error_mm_mean);
      all_ok = all_ok && p.successes == p.trials;
    }
    std::printf("wrote %s/sweep.json and %s/sweep.png\n", o.suite.out_dir.c_str(),
                o.suite.out_dir.c_str());
    return all_ok ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
