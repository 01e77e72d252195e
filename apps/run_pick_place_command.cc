// autograsp run pick-place: one seeded paper-002 pick-and-place trial, its
// progress action by action, optionally recorded (pictures, the trial's JSON).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/trial_recorder.h"

namespace autograsp::apps {

Command AddRunPickPlaceCommand(CLI::App& run) {
  struct Settings {
    uint64_t seed = 7;
    std::string record_dir;
    bool video = false;
    std::string video_camera;
    std::string calibration;
    CLI::Option* calibration_option = nullptr;
    RobotOptions robot;
    WorldOptions world;
    std::string instance_errors = "on";
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = run.add_subcommand("pick-place", "paper 002 pick-and-place");
  CLI::App* cmd = command.app;
  cmd->add_option("--seed", s->seed, "trial seed (item placement, noise)");
  cmd->add_option("--record", s->record_dir,
                  "save pictures, the trial's JSON and its replay (trial.glb, replay.html) here");
  cmd->add_flag("--video", s->video, "with --record: also trial.mp4 (H.264, 30 fps, free view)");
  cmd->add_option("--video-camera", s->video_camera,
                  "film with this camera of the model (its MJCF name) instead of the free view");
  s->calibration_option = cmd->add_option(
      "--calibration", s->calibration,
      "calibration file to use instead of calibrating at start-up (the default with "
      "--instance-errors on; with off the default is the robot package's file)");
  AddRobotOptions(cmd, &s->robot);
  AddWorldOptions(cmd, &s->world);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    const sim::InstanceErrorOptions instance = InstanceErrors(s->instance_errors);
    if (const Status d = ApplyRobotDefaults(root, &s->robot, &s->calibration); !d.ok()) {
      return Fail(d);
    }
    const std::string& record_dir = s->record_dir;
    eval::PickPlaceTrialOptions to;
    to.root_dir = root;
    to.scene = s->robot.scene;
    to.calibration_file = s->calibration;
    to.instance_errors = instance;
    to.calibration.root_dir = root;
    if (instance.enabled && s->calibration_option->count() == 0) {
      // This robot instance calibrates itself at start-up.
      to.calibrate_to = record_dir.empty()
                            ? (std::filesystem::temp_directory_path() /
                               ("autograsp_run_" + std::to_string(::getpid()) + "_calibration.yml"))
                                  .string()
                            : (std::filesystem::path(record_dir) / "calibration.yml").string();
      if (!record_dir.empty()) {
        Status made = CreateDirectories(record_dir, "record directory");
        if (!made.ok()) return Fail(made);
      }
      std::printf("calibrating this robot instance (stereo, then camera mounts) into %s\n",
                  to.calibrate_to.c_str());
    }
    s->world.ApplyTo(&to);
    to.keep_diagnostics = !record_dir.empty();
    if (!record_dir.empty()) to.replay_rate_hz = eval::kRecordReplayRateHz;
    if (s->video && record_dir.empty()) return Fail(InvalidInput("--video needs --record DIR"));
    auto progress = [](const task::ActionRecord& a) {
      std::printf("  %-16s %-8s compute %8.2f ms  sim %6.2f-%6.2f s  %s\n", a.name.c_str(),
                  a.status.ok() ? "ok" : "FAILED", a.compute_ms, a.start_time_s, a.end_time_s,
                  a.status.ok() ? "" : a.status.ToString().c_str());
      std::fflush(stdout);
    };
    std::printf("pick-place seed %llu\n", static_cast<unsigned long long>(s->seed));
    auto r = eval::RunPickPlaceTrial(0, s->seed, to, progress);
    if (!r.ok()) return Fail(r.status());
    const auto& rec = r->record;
    for (const auto& [k, v] : rec.metrics) {
      std::printf("  metric %-26s", k.c_str());
      for (double x : v) std::printf(" %.3f", x);
      std::printf("\n");
    }
    for (const auto& [k, v] : rec.timings_ms) {
      if (k.rfind("action_", 0) == 0) continue;
      std::printf("  timing %-26s", (k + " ms").c_str());
      for (double x : v) std::printf(" %.3f", x);
      std::printf("\n");
    }
    std::printf("outcome: %s%s%s (sim %.1f s, wall %.1f s)\n", rec.success ? "SUCCESS" : "FAILURE",
                rec.success ? "" : ": ", rec.failure_reason.c_str(), rec.sim_time_s,
                rec.wall_time_s);
    if (!record_dir.empty()) {
      eval::RecordOptions ro;
      ro.video = s->video;
      ro.video_options.camera = s->video_camera;
      auto files = eval::RecordTrial(record_dir, *r, ro);
      if (!files.ok()) return Fail(files.status());
      std::printf("recorded:\n%s", files->c_str());
      std::printf("replay: open file://%s in a browser (or: autograsp view %s)\n",
                  std::filesystem::absolute(record_dir + "/replay.html").lexically_normal().c_str(),
                  record_dir.c_str());
    }
    return rec.success ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
