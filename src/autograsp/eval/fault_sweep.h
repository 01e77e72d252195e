#pragma once
/// Fault sweeps (`autograsp sweep pick-place --param NAME --values A,B,C`):
/// the pick-place suite run at each value of one fault, everything else
/// (seeds, trials, the other options) the same, so that each value sees the
/// same scenes and robot instances. Writes DIR/sweep.json (each value's
/// summary: successes, Wilson interval, the main error metric, failures by
/// reason), DIR/sweep.png (success rate with Wilson 95 % intervals and the
/// mean position error against the value) and each value's own report in
/// DIR/<param>=<value>/.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/eval/pick_place_suite.h"

namespace autograsp::eval {

/// One fault a sweep can vary.
struct SweepParameter {
  std::string name;         ///< command-line name, e.g. "drop-frames"
  std::string unit;         ///< of the values, e.g. "probability", "mm"
  std::string description;  ///< what it does
  double min = 0, max = 0;  ///< allowed values
  /// Sets the fault in a suite's options (the value already range-checked).
  std::function<void(double, PickPlaceSuiteOptions*)> apply;
};

/// The faults of the pick-place suite: noise, drop-frames, sensor-lag-ms,
/// sensor-drop, mount-error-mm, encoder-noise-mrad, joint-friction-nm,
/// push-ns, image-latency-ms, dead-finger, mass-scale, friction-scale.
const std::vector<SweepParameter>& PickPlaceSweepParameters();

struct SweepOptions {
  std::string parameter;       ///< a PickPlaceSweepParameters() name
  std::vector<double> values;  ///< 1-20 values, each in the parameter's range
  PickPlaceSuiteOptions suite;  ///< the base suite (trials, seed, world); out_dir: DIR
  /// InvalidInput naming the field and the problem (unknown parameter, listing
  /// the known ones; a value out of range; no values).
  Status Check() const;
};

/// One value's outcome.
struct SweepPoint {
  double value = 0;
  int trials = 0, successes = 0;
  double wilson_lo = 0, wilson_hi = 0;
  double position_error_mm_mean = 0, position_error_mm_p95 = 0;  ///< NaN without samples
  std::map<std::string, int> failures_by_reason;
};

/// Runs the suite at each value and writes the sweep's files (atomically).
/// `progress(value index, trial record)` after each trial.
Result<std::vector<SweepPoint>> RunSweep(
    const SweepOptions& options,
    const std::function<void(int, const TrialRecord&)>& progress = {});

}  // namespace autograsp::eval
