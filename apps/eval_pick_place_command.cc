// autograsp eval pick-place: the scored suite of seeded paper-002 pick-and-place
// trials; writes summary.json and trials.jsonl; exit status 3 if a trial failed.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/pick_place_suite.h"

namespace autograsp::apps {

Command AddEvalPickPlaceCommand(CLI::App& eval) {
  struct Settings {
    PickPlaceSuiteArgs suite;
    eval::Shard shard;
    std::string record_dir;
    std::vector<int> record_trials;
    bool video = false;
    std::string video_camera;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = eval.add_subcommand("pick-place", "paper 002 pick-and-place suite");
  CLI::App* cmd = command.app;
  s->suite.AddTo(cmd, "suite seed (trial i uses seed + 1 + i)");
  AddShardOption(cmd, &s->shard);
  cmd->add_option("--record", s->record_dir,
                  "record every failed trial (pictures, trial.json, trial.glb) into DIR/trial_<i>");
  cmd->add_option("--record-trials", s->record_trials,
                  "with --record: also record these trials (indices, e.g. 0,5)")
      ->delimiter(',');
  cmd->add_flag("--video", s->video, "with --record: also trial.mp4 of each recorded trial");
  cmd->add_option("--video-camera", s->video_camera,
                  "film with this camera of the model (its MJCF name) instead of the free view");
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::PickPlaceSuiteOptions so;
    if (const Status d = s->suite.ToSuiteOptions(root, &so); !d.ok()) return Fail(d);
    so.shard = s->shard;
    so.record_dir = s->record_dir;
    so.record_trials = s->record_trials;
    so.record.video = s->video;
    so.record.video_options.camera = s->video_camera;
    const int trials = s->shard.Size(so.trials);
    int done = 0, ok = 0;
    auto progress = MakeProgress("trials", trials);
    auto r = eval::RunPickPlaceSuite(so, [&](const eval::TrialRecord& t) {
      ++done;
      ok += t.success ? 1 : 0;
      if (!t.success) {
        progress->Note("trial " + std::to_string(t.trial) + " seed " + std::to_string(t.seed) +
                       " FAIL " + t.failure_reason);
      }
      progress->Update(done, std::to_string(ok) + " ok");
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    std::printf("%s\n", eval::SummaryJson(*r).c_str());
    std::printf("wrote %s/summary.json, summary.png and %s/trials.jsonl\n", so.out_dir.c_str(),
                so.out_dir.c_str());
    if (!so.record_dir.empty()) std::printf("recordings in %s\n", so.record_dir.c_str());
    return ok == done ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
