#pragma once
/// One pick-and-place trial (paper 002) and the suite of many: a seeded
/// SimWorld, the autonomy stack running tasks/pick_place.xml against it
/// through robot::Robot, and scoring from ground truth afterwards.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/calibration_session.h"
#include "autograsp/eval/report.h"
#include "autograsp/sim/sim_options.h"
#include "autograsp/sim/trial_replay.h"
#include "autograsp/task/executor.h"
#include "autograsp/task/task_context.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::eval {

/// The pick-and-place scene used when none is named (relative to the root).
inline constexpr const char* kDefaultPickPlaceScene = "models/scenes/pick_place.json";

struct PickPlaceTrialOptions {
  std::string root_dir = DataRoot();  ///< resolves the paths below
  std::string scene = kDefaultPickPlaceScene;
  std::string task = "tasks/pick_place.xml";
  std::string calibration_file = "data/calibration/stereo.yml";
  /// Robot-instance errors of the trial's world (on by default).
  sim::InstanceErrorOptions instance_errors;
  /// If set, the robot first calibrates itself (stereo pair, then its camera
  /// mounts: `calibration`) on a world with the trial's seed, so the same
  /// robot instance, writes the result here and runs the task with it instead
  /// of calibration_file. The trial's record gets the calibration's metrics.
  std::string calibrate_to;
  CalibrationSessionOptions calibration;
  double pixel_noise_sigma = 0;  ///< camera noise, intensity units (0 = off)
  bool randomize_lighting = false;
  double frame_drop_probability = 0;  ///< injected lost camera frames, [0, 1]
  /// Lag and lost samples of the trial world's streamed sensors (encoders,
  /// hands, F/T, tactile); the calibration world's are ideal.
  sim::SensorStreamsOptions streams;
  /// Faults of the trial world beyond the robot instance (fault sweeps); the
  /// calibration world has none.
  sim::FaultOptions faults;
  bool keep_diagnostics = false;  ///< keep images and paths (for --record)
  /// > 0: keep a replay of the task's run at this rate (result.replay; for
  /// --record's trial.glb and trial.mp4), Hz; 0: none.
  double replay_rate_hz = 0;
  /// TaskSettings::orientation_estimator: "cnn" (default, falls back to
  /// moments if the weights do not load) or "moments".
  std::string orientation_estimator = "cnn";
  std::string orientation_weights = "data/orientation_cnn.pt";  ///< the CNN's weights
  double max_tilt_deg = 10;  ///< "upright": object z within this of vertical
  Status Check() const;
};

/// The record plus what a recording needs.
struct PickPlaceTrialResult {
  TrialRecord record;
  task::TaskOutcome outcome;
  task::Diagnostics diagnostics;
  /// The simulated world during the task (PickPlaceTrialOptions::replay_rate_hz), or null.
  std::shared_ptr<const sim::TrialReplay> replay;
};

/// The objects a pick-and-place task works with, as its task file names them
/// (names of the robot's object library and of the scene's objects).
struct PickPlaceRoles {
  std::string item;  ///< picked up: ComputeGrasp, CarryOver, CarryPlanned and Place port `item`
  /// Carried over: CarryOver port `obstacle`. Empty for a task that carries
  /// with CarryPlanned (which avoids whatever perception located): then
  /// every scene object other than item and target is an obstacle.
  std::string obstacle;
  std::string target;  ///< set down on: CarryOver, CarryPlanned and Place port `target`
};

/// The roles of a parsed pick-and-place task file, from its actions' ports.
/// Errors (kInvalidInput, naming the file and line): a role no action names
/// (the obstacle may go unnamed in a task with a CarryPlanned), or two
/// actions naming different objects for one role.
Result<PickPlaceRoles> ReadPickPlaceRoles(const task::TaskTree& tree);

/// Progress callback: one line per finished action.
using ProgressFn = std::function<void(const task::ActionRecord&)>;

/// Runs trial `trial` with `seed`. Errors are set-up failures (bad scene,
/// task or model file); a task that fails, or a start-up calibration (calibrate_to)
/// that fails for a reason other than bad input, is a record with success = false.
Result<PickPlaceTrialResult> RunPickPlaceTrial(int trial, uint64_t seed,
                                               const PickPlaceTrialOptions& options,
                                               const ProgressFn& progress = {});

/// What a robot package names for the pick-and-place by default.
struct PickPlaceRobotDefaults {
  std::string scene;             ///< robot.json field scenes.pick_place, absolute
  std::string calibration_file;  ///< robot.json field calibrations.stereo, absolute
  /// Every pick-and-place scene of the package by short name: "default"
  /// (scenes.pick_place) and NAME for each field scenes.pick_place_NAME
  /// (e.g. "wide"), absolute paths.
  std::map<std::string, std::string> named_scenes;
};

/// Reads the defaults of the package `root`/models/robots/`robot`/robot.json;
/// an empty `robot` is the robot that PickPlaceTrialOptions' default scene
/// names. kNotFound for a missing package or scene; kInvalidInput naming the
/// file and the missing field otherwise.
Result<PickPlaceRobotDefaults> PickPlaceDefaultsForRobot(const std::string& root,
                                                         const std::string& robot);

/// Units of the pick-and-place metrics.
std::map<std::string, std::string> PickPlaceMetricUnits();

}  // namespace autograsp::eval
