// autograsp eval mug-track: paper 000 Sec. III-C, detection -> tracking ->
// giving up, through rendered stereo sequences of a moving mug; exit status 3
// if a sequence failed.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "apps/mug_eval_options.h"
#include "autograsp/common/files.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/mug_track.h"

namespace autograsp::apps {

Command AddEvalMugTrackCommand(CLI::App& eval) {
  struct Settings {
    eval::MugTrackOptions mt;
    std::string out;
    std::string instance_errors = "on";
  };
  auto s = std::make_shared<Settings>();
  eval::MugTrackOptions& mt = s->mt;
  Command command;
  command.app = eval.add_subcommand(
      "mug-track", "paper 000 Sec. III-C: tracking the mug through rendered stereo sequences");
  CLI::App* cmd = command.app;
  cmd->add_option("--sequences", mt.sequences, "rendered sequences (trials)");
  cmd->add_option("--seed", mt.seed, "seed of the scenes, motions and noise");
  cmd->add_option("--out", s->out, "output directory")->required();
  cmd->add_option("--frames", mt.frames, "frames with the mug per sequence");
  cmd->add_option("--absent-frames", mt.absent_frames, "frames after the mug is taken away");
  cmd->add_option("--speed", mt.peak_speed_mm_per_frame, "peak sliding speed, mm per frame");
  cmd->add_option("--turn", mt.max_turn_deg_per_frame, "largest turn rate, deg per frame");
  cmd->add_option("--patches-per-frame", mt.tracker.patches_per_frame,
                  "global-search patches per detection frame (0: all)");
  cmd->add_option("--calibration", mt.calibration, kHeadCalibrationHelp);
  AddShardOption(cmd, &mt.shard);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  cmd->add_option("--occlusion", mt.scene.occlusion_probability, "probability of an occluder");
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::MugTrackOptions& mt = s->mt;
    const std::string& out = s->out;
    mt.root_dir = root;
    if (!InstanceErrors(s->instance_errors).enabled) UseIdealHead(&mt.scene);
    // Fail before the run, not after it, if the output cannot be written.
    if (const Status c = CreateDirectories(out); !c.ok()) return Fail(c);
    // The clock starts now; the run reports its total with its first report.
    auto progress = MakeProgress("sequences", 1);
    auto r = eval::RunMugTrack(mt, [&](int done, int total) {
      progress->SetTotal(total);
      progress->Update(done);
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    const Status w = eval::WriteSuiteReport(out, *r);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", eval::SummaryJson(*r).c_str());
    const int ok = eval::CountSuccesses(r->trials);
    std::printf("%d of %zu sequences tracked\nwrote %s/summary.json, summary.png, trials.jsonl\n",
                ok, r->trials.size(), out.c_str());
    return TrialsExitStatus(r->trials, "sequences");
  };
  return command;
}

}  // namespace autograsp::apps
