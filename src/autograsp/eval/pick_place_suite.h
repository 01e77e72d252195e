#pragma once
/// `autograsp eval pick-place`: one calibration session, then N seeded
/// trials, written in the schema of docs/design.md. Trial i runs with seed + 1 + i; the
/// calibration world uses `seed` itself.
#include <cstdint>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/eval/calibration_session.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/report.h"

namespace autograsp::eval {

struct PickPlaceSuiteOptions {
  int trials = 20;
  uint64_t seed = 1;
  std::string out_dir;                   ///< summary.json, trials.jsonl, calibration.yml
  PickPlaceTrialOptions trial;           ///< its calibration_file is set by the suite
  CalibrationSessionOptions calibration;
  Status Check() const;
};

/// Calibrates a world built from `scene_path` with `seed` (and the trials'
/// camera noise, `pixel_noise_sigma`) and saves the result to `out_path`
/// (OpenCV YAML, written atomically).
Result<CalibrationSessionResult> CalibrateAndSave(const std::string& scene_path, uint64_t seed,
                                                  const CalibrationSessionOptions& options,
                                                  const std::string& out_path,
                                                  double pixel_noise_sigma = 0);

/// Runs the suite and writes its report. `progress` is told each finished trial.
Result<SuiteReport> RunPickPlaceSuite(const PickPlaceSuiteOptions& options,
                                      const std::function<void(const TrialRecord&)>& progress = {});

}  // namespace autograsp::eval
