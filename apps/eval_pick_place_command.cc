// autograsp eval pick-place: the scored suite of seeded paper-002 pick-and-place
// trials; writes summary.json and trials.jsonl; exit status 3 if a trial failed.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/eval/pick_place_suite.h"

namespace autograsp::apps {

Command AddEvalPickPlaceCommand(CLI::App& eval) {
  struct Settings {
    int trials = 20;
    uint64_t seed = 1;
    std::string out_dir;
    WorldOptions world;
    std::string instance_errors = "on";
    RobotOptions robot;
    eval::Shard shard;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = eval.add_subcommand("pick-place", "paper 002 pick-and-place suite");
  CLI::App* cmd = command.app;
  cmd->add_option("--trials", s->trials, "number of trials");
  cmd->add_option("--seed", s->seed, "suite seed (trial i uses seed + 1 + i)");
  cmd->add_option("--out", s->out_dir, "output directory")->required();
  AddWorldOptions(cmd, &s->world);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  AddRobotOptions(cmd, &s->robot);
  AddShardOption(cmd, &s->shard);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    const sim::InstanceErrorOptions instance = InstanceErrors(s->instance_errors);
    // The suite calibrates each robot instance itself; only the scene is a default.
    if (const Status d = ApplyRobotDefaults(root, &s->robot, nullptr); !d.ok()) return Fail(d);
    eval::PickPlaceSuiteOptions so;
    so.trials = s->trials;
    so.seed = s->seed;
    so.out_dir = s->out_dir;
    so.shard = s->shard;
    so.trial.root_dir = root;
    so.trial.instance_errors = instance;
    so.calibration.root_dir = root;
    so.trial.scene = s->robot.scene;
    s->world.ApplyTo(&so.trial);
    const bool tty = StderrIsTerminal();
    const int trials = s->shard.Size(s->trials);
    int done = 0, ok = 0;
    auto r = eval::RunPickPlaceSuite(so, [&](const eval::TrialRecord& t) {
      ++done;
      ok += t.success ? 1 : 0;
      if (tty) {
        std::fprintf(stderr, "[%d/%d] seed %llu %s %s (%d ok)\n", done, trials,
                     static_cast<unsigned long long>(t.seed), t.success ? "ok" : "FAIL",
                     t.failure_reason.c_str(), ok);
      }
    });
    if (!r.ok()) return Fail(r.status());
    std::printf("%s\n", eval::SummaryJson(*r).c_str());
    std::printf("wrote %s/summary.json and %s/trials.jsonl\n", s->out_dir.c_str(),
                s->out_dir.c_str());
    return ok == done ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
