#pragma once
/// `autograsp eval pick-place`: N seeded trials, written in the eval schema of
/// docs/design.md. Trial i runs with seed + 1 + i. With robot-instance errors
/// on (the default) every trial is another robot instance, which calibrates
/// itself first (stereo, then its camera mounts) on a world with the trial's
/// seed; with them off one stereo calibration on a world with `seed` itself
/// serves every trial (the ideal robot's nominal mounts are exact).
#include <cstdint>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/eval/calibration_session.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/report.h"
#include "autograsp/eval/trial_recorder.h"
#include "autograsp/sim/sim_options.h"

namespace autograsp::eval {

struct PickPlaceSuiteOptions {
  int trials = 20;
  uint64_t seed = 1;
  std::string out_dir;          ///< summary.json, trials.jsonl, calibration.yml
  PickPlaceTrialOptions trial;  ///< its calibration_file is set by the suite
  CalibrationSessionOptions calibration;
  /// The trials of this process (shard.h); every trial keeps its unsharded seed.
  Shard shard;
  /// If set, every failed trial and each trial of record_trials (indices) is
  /// recorded (trial_recorder.h, with its replay) into record_dir/trial_<i>/.
  std::string record_dir;
  std::vector<int> record_trials;
  RecordOptions record;
  Status Check() const;
};

/// Calibrates a world built from `scene_path` with `seed` (the robot instance
/// that seed draws under `instance_errors`, and the trials' camera noise,
/// `pixel_noise_sigma`) and saves the result to `out_path` (OpenCV YAML,
/// written atomically).
Result<CalibrationSessionResult> CalibrateAndSave(const std::string& scene_path, uint64_t seed,
                                                  const CalibrationSessionOptions& options,
                                                  const std::string& out_path,
                                                  double pixel_noise_sigma,
                                                  const sim::InstanceErrorOptions& instance_errors);

/// Runs the suite and writes its report. `progress` is told each finished trial.
Result<SuiteReport> RunPickPlaceSuite(const PickPlaceSuiteOptions& options,
                                      const std::function<void(const TrialRecord&)>& progress = {});

}  // namespace autograsp::eval
