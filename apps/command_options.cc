#include "apps/command_options.h"

#include <unistd.h>

#include <cstdio>

#include "autograsp/common/progress.h"
#include "autograsp/eval/pick_place_suite.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/report.h"
#include "autograsp/eval/shard.h"
#include "autograsp/perception/camera/threads.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::apps {

int Fail(const Status& s) {
  std::fprintf(stderr, "autograsp: %s\n", s.ToString().c_str());
  return 1;
}

std::unique_ptr<ProgressReporter> MakeProgress(const char* unit, int total) {
  ProgressReporter::Options o;
  o.terminal = StderrIsTerminal();
  return std::make_unique<ProgressReporter>(unit, total, o);
}

int TrialsExitStatus(const std::vector<eval::TrialRecord>& trials, const char* what) {
  const int failed = static_cast<int>(trials.size()) - eval::CountSuccesses(trials);
  if (failed == 0) return 0;
  std::fprintf(stderr, "%d of %zu %s failed: exit status 3\n", failed, trials.size(), what);
  return 3;
}

int WriteReportAndExitStatus(const std::string& dir, const eval::SuiteReport& report,
                             const char* what) {
  const Status w = eval::WriteSuiteReport(dir, report);
  if (!w.ok()) return Fail(w);
  std::printf("%s\n", eval::SummaryJson(report).c_str());
  std::printf("wrote %s/summary.json, summary.png and %s/trials.jsonl\n", dir.c_str(), dir.c_str());
  return TrialsExitStatus(report.trials, what);
}

bool StderrIsTerminal() { return isatty(fileno(stderr)); }

void UseOneThreadForTimings() {
  perception::SetImageThreads(1);
  perception::SetCnnThreads(1);
}

void AddRobotOptions(CLI::App* cmd, RobotOptions* options) {
  cmd->add_option(
      "--robot", options->robot,
      "robot package under models/robots/ (default: the one models/scenes/pick_place.json names)");
  cmd->add_option("--scene", options->scene,
                  "scene description file, or the name of one of the robot package's "
                  "pick-and-place scenes: default, wide, clutter (panda_like) (default: default)");
}

Status ApplyRobotDefaults(const std::string& root, RobotOptions* options,
                          std::string* calibration) {
  auto defaults = eval::PickPlaceDefaultsForRobot(root, options->robot);
  if (!defaults.ok()) return defaults.status();
  if (options->scene.empty()) options->scene = defaults->scene;
  // A bare name is one of the package's scenes (robot.json scenes.pick_place_NAME).
  if (options->scene.find('/') == std::string::npos &&
      options->scene.find(".json") == std::string::npos) {
    auto it = defaults->named_scenes.find(options->scene);
    if (it == defaults->named_scenes.end()) {
      std::string known;
      for (const auto& [name, file] : defaults->named_scenes)
        known += (known.empty() ? "" : ", ") + name;
      return InvalidInput("--scene " + options->scene + ": not a scene of the robot package (its " +
                          "scenes: " + known + "; or give a scene file)");
    }
    options->scene = it->second;
  }
  if (calibration != nullptr && calibration->empty()) *calibration = defaults->calibration_file;
  return Status::Ok();
}

void AddInstanceErrorsOption(CLI::App* cmd, std::string* value) {
  cmd->add_option("--instance-errors", *value,
                  "robot-instance errors drawn from the seed (camera mounts, encoder offsets, "
                  "object mass and friction): on, or off for the ideal robot")
      ->check(CLI::IsMember({"on", "off"}));
}

sim::InstanceErrorOptions InstanceErrors(const std::string& value) {
  sim::InstanceErrorOptions instance;
  instance.enabled = value == "on";
  return instance;
}

void PickPlaceSuiteArgs::AddTo(CLI::App* cmd, const std::string& seed_help) {
  cmd->add_option("--trials", trials, "number of trials");
  cmd->add_option("--seed", seed, seed_help);
  cmd->add_option("--out", out_dir, "output directory")->required();
  AddWorldOptions(cmd, &world);
  AddInstanceErrorsOption(cmd, &instance_errors);
  AddRobotOptions(cmd, &robot);
}

Status PickPlaceSuiteArgs::ToSuiteOptions(const std::string& root,
                                          eval::PickPlaceSuiteOptions* so) {
  AG_RETURN_IF_ERROR(ApplyRobotDefaults(root, &robot, nullptr));
  so->trials = trials;
  so->seed = seed;
  so->out_dir = out_dir;
  so->trial.root_dir = root;
  so->trial.instance_errors = InstanceErrors(instance_errors);
  so->calibration.root_dir = root;
  so->trial.scene = robot.scene;
  world.ApplyTo(&so->trial);
  return Status::Ok();
}

void AddShardOption(CLI::App* cmd, eval::Shard* shard) {
  cmd->add_option_function<std::string>(
      "--shard",
      [shard](const std::string& text) {
        Result<eval::Shard> parsed = eval::ParseShard(text);
        if (!parsed.ok()) throw CLI::ValidationError(parsed.status().message());
        *shard = *parsed;
      },
      "run shard I of N (I/N, 0 <= I < N): the trials t with t mod N = I, each with its "
      "unsharded seed; join the shards with `autograsp report merge`");
}

void AddWorldOptions(CLI::App* cmd, WorldOptions* options) {
  cmd->add_option("--orientation", options->orientation,
                  "orientation estimator: cnn (falls back to moments if the weights do not load) "
                  "or moments")
      ->check(CLI::IsMember({"cnn", "moments"}));
  cmd->add_option("--orientation-weights", options->orientation_weights, "the CNN's weights file");
  cmd->add_option("--noise", options->noise, "camera pixel noise sigma, intensity units");
  cmd->add_flag("--lighting", options->lighting,
                "randomize the lights' intensity from the trial seed");
  cmd->add_option("--drop-frames", options->drop,
                  "probability that a camera frame is lost (fault injection)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--sensor-lag-ms", options->sensor_lag_ms,
                  "delivery lag of every streamed sensor (encoders, hand, F/T, tactile), ms")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--sensor-drop", options->sensor_drop,
                  "probability that a streamed sensor sample is lost (the previous one stays "
                  "the latest)")
      ->check(CLI::Range(0.0, 0.99));
  cmd->add_option("--motion", options->motion,
                  "how the item is carried: spline (paper 002's lift-over spline over one "
                  "obstacle, tasks/pick_place.xml) or planner (a collision-free joint path among "
                  "every perceived object, tasks/pick_place_planner.xml)")
      ->check(CLI::IsMember({"spline", "planner"}));
}

void WorldOptions::ApplyTo(eval::PickPlaceTrialOptions* trial) const {
  trial->pixel_noise_sigma = noise;
  trial->randomize_lighting = lighting;
  trial->frame_drop_probability = drop;
  sim::SensorStreamOptions one;
  one.lag_s = sensor_lag_ms / 1e3;
  one.drop_probability = sensor_drop;
  trial->streams = {one, one, one, one};
  trial->orientation_estimator = orientation;
  trial->orientation_weights = orientation_weights;
  if (motion == "planner") trial->task = "tasks/pick_place_planner.xml";
}

}  // namespace autograsp::apps
