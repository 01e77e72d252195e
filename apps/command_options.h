#pragma once
// Options and helpers that several `autograsp` subcommands share.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/sim/sim_options.h"

namespace autograsp {
class ProgressReporter;
}  // namespace autograsp

namespace autograsp::eval {
struct PickPlaceTrialOptions;
struct PickPlaceSuiteOptions;
struct Shard;
struct TrialRecord;
struct SuiteReport;
}  // namespace autograsp::eval

namespace autograsp::apps {

/// Prints "autograsp: <status>" on stderr; returns the exit status 1.
int Fail(const Status& s);

/// An eval's exit status: 0 if every trial succeeded, else 3 (a result, not
/// an error: errors exit 1 or 2), with "N of M <what> failed" on stderr.
int TrialsExitStatus(const std::vector<eval::TrialRecord>& trials, const char* what);

/// Writes an eval's report to `dir` (eval::WriteSuiteReport), prints its
/// summary and where it went, and returns TrialsExitStatus(trials, what), or
/// Fail's 1 when the report cannot be written.
int WriteReportAndExitStatus(const std::string& dir, const eval::SuiteReport& report,
                             const char* what);

/// True if stderr is a terminal: long runs rewrite one progress line there,
/// and log plain progress lines otherwise (ProgressReporter).
bool StderrIsTerminal();

/// A ProgressReporter on stderr counting `unit`, drawn in place on a terminal.
std::unique_ptr<ProgressReporter> MakeProgress(const char* unit, int total);

/// Stage timings are one core's CPU time: OpenCV and libtorch run on the
/// calling thread only.
void UseOneThreadForTimings();

/// --robot and --scene. The robot package names its default pick-place scene
/// and calibration file (robot.json fields scenes.pick_place and
/// calibrations.stereo); without --robot, the robot of the default pick-place scene.
struct RobotOptions {
  std::string robot;
  std::string scene;
};
void AddRobotOptions(CLI::App* cmd, RobotOptions* options);

/// Fills an empty options->scene and an empty *calibration (if not null) with
/// the robot package's defaults. Errors: those of eval::PickPlaceDefaultsForRobot.
Status ApplyRobotDefaults(const std::string& root, RobotOptions* options, std::string* calibration);

/// --instance-errors on|off: robot-instance errors (camera mounts, encoder
/// offsets, object mass and friction), drawn from the world's seed; on by default.
void AddInstanceErrorsOption(CLI::App* cmd, std::string* value);
/// The instance errors --instance-errors `value` asks for.
sim::InstanceErrorOptions InstanceErrors(const std::string& value);

/// --shard I/N: this process runs shard I of N of the suite's trials
/// (eval/shard.h); a malformed value is a command-line error.
void AddShardOption(CLI::App* cmd, eval::Shard* shard);

/// World conditions shared by run and eval pick-place (all seeded).
struct WorldOptions {
  std::string orientation = "cnn";
  std::string orientation_weights = "data/orientation_cnn.pt";
  double noise = 0;
  bool lighting = false;
  double drop = 0;
  double sensor_lag_ms = 0;  ///< every streamed sensor's delivery lag, ms
  double sensor_drop = 0;    ///< probability a streamed sample is lost
  /// "spline" (tasks/pick_place.xml) or "planner" (tasks/pick_place_planner.xml).
  std::string motion = "spline";
  /// Sets the trial's world conditions (noise, lighting, lost frames, sensor
  /// lag and losses), its orientation estimator and its task file (--motion)
  /// from these options.
  void ApplyTo(eval::PickPlaceTrialOptions* trial) const;
};
/// --orientation, --orientation-weights, --noise, --lighting, --drop-frames,
/// --sensor-lag-ms, --sensor-drop, --motion.
void AddWorldOptions(CLI::App* cmd, WorldOptions* options);

/// The options of a pick-place suite shared by `eval pick-place` and `sweep
/// pick-place`: --trials, --seed, --out, the world options, --instance-errors,
/// --robot and --scene.
struct PickPlaceSuiteArgs {
  int trials = 20;
  uint64_t seed = 1;
  std::string out_dir;
  WorldOptions world;
  std::string instance_errors = "on";
  RobotOptions robot;
  /// Registers the options on `cmd`; `seed_help` describes --seed.
  void AddTo(CLI::App* cmd, const std::string& seed_help);
  /// The suite's options (robot defaults filled in: the suite calibrates
  /// each robot instance itself, so only the scene is a default). Errors:
  /// those of ApplyRobotDefaults.
  Status ToSuiteOptions(const std::string& root, eval::PickPlaceSuiteOptions* out);
};

}  // namespace autograsp::apps
