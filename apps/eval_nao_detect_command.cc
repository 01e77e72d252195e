// autograsp eval nao-detect: the paper-000 mug detector on nao_like's own head pair
// (eval/nao_detect.h); exit status 3 if a trial missed the mug or detected it elsewhere.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/nao_detect.h"

namespace autograsp::apps {
namespace {

/// The median of metric `name` over the trials that have it, or -1.
double Median(const std::vector<eval::TrialRecord>& trials, const std::string& name,
              bool timing = false) {
  std::vector<double> v;
  for (const eval::TrialRecord& t : trials) {
    const auto& m = timing ? t.timings_ms : t.metrics;
    auto it = m.find(name);
    if (it != m.end()) v.insert(v.end(), it->second.begin(), it->second.end());
  }
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

Command AddEvalNaoDetectCommand(CLI::App& eval) {
  struct Settings {
    eval::NaoDetectOptions o;
    std::string instance_errors = "on";
  };
  auto s = std::make_shared<Settings>();
  eval::NaoDetectOptions& o = s->o;
  Command command;
  command.app = eval.add_subcommand(
      "nao-detect",
      "paper 000 on nao_like: the mug detected from the robot's own head pair, in its base frame");
  CLI::App* cmd = command.app;
  cmd->add_option("--trials", o.trials, "robot instances and mug placements");
  cmd->add_option("--seed", o.seed, "seed of the worlds, mug placements and noise");
  cmd->add_option("--out", o.out_dir, "output directory")->required();
  cmd->add_option("--scene", o.scene, "scene JSON (robot, table, the mug's region)");
  cmd->add_option("--calibration", o.calibration,
                  "the head pair's calibration file (default: each trial's robot calibrates its "
                  "head itself with instance errors on, else robot.json calibrations.stereo)");
  cmd->add_option("--track-frames", o.track_frames, "frames tracked after the detection frame");
  cmd->add_option("--track-yaw-step", o.track_yaw_step_rad,
                  "HeadYaw change per tracked frame, rad");
  cmd->add_option("--noise", o.pixel_noise_sigma, "pixel noise sigma, intensity levels");
  cmd->add_option("--blur", o.optics_blur_sigma_px, "lens blur sigma, px");
  cmd->add_option("--threshold", o.detector.tracker.detect_threshold,
                  "detection threshold (verification score)");
  AddShardOption(cmd, &o.shard);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::NaoDetectOptions& o = s->o;
    o.root_dir = root;
    o.instance_errors = InstanceErrors(s->instance_errors);
    if (const Status c = CreateDirectories(o.out_dir); !c.ok()) return Fail(c);
    auto progress = MakeProgress("trials", o.trials);
    int done = 0;
    auto r = eval::RunNaoDetect(o, [&](const eval::TrialRecord&) { progress->Update(++done); });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    std::printf("%s\n", eval::SummaryJson(*r).c_str());
    const int ok = eval::CountSuccesses(r->trials);
    std::printf(
        "%d of %zu detected; position error median %.2f mm, handle error median %.1f deg "
        "(handle visible), detection median %.1f ms, tracking median %.1f ms\n",
        ok, r->trials.size(), Median(r->trials, "position_error_mm"),
        Median(r->trials, "handle_error_deg"), Median(r->trials, "detection", true),
        Median(r->trials, "track_update", true));
    std::printf("wrote %s/summary.json, summary.png, trials.jsonl\n", o.out_dir.c_str());
    return TrialsExitStatus(r->trials, "trials");
  };
  return command;
}

}  // namespace autograsp::apps
