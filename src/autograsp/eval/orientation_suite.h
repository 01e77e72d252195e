#pragma once
/// `autograsp eval orientation`: the orientation estimators side by side on
/// freshly rendered images (orientation_dataset.h's scene; sample i uses
/// OrientationSampleSeed(seed, i), so a seed never used for a training set
/// gives images the network has not seen). Written in the schema of docs/design.md:
/// one trial per image with metrics `<name>_orientation_error_deg` (eq. 7's
/// periodic distance to the label, deg) and timings `<name>_inference` (one
/// core's CPU time per image, ms, mask included) for name = moments and each
/// CNN. A trial succeeds if every estimator returned an angle.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/sim/scenarios/orientation_dataset.h"

namespace autograsp::eval {

/// Options of RunOrientationEval.
struct OrientationEvalOptions {
  int samples = 500;                            ///< images, >= 1
  uint64_t seed = 5000;                         ///< image seeds; use one no training set used
  std::string root_dir = DataRoot();            ///< resolves the weights paths
  /// CNNs to run: (metric name prefix, weights file), e.g. ("cnn", "data/orientation_cnn.pt").
  std::vector<std::pair<std::string, std::string>> cnns = {{"cnn", "data/orientation_cnn.pt"}};
  sim::scenarios::OrientationSceneOptions scene;  ///< the image conditions (defaults: the data set's)
  /// The trials of this process (shard.h); every trial keeps its unsharded seed.
  Shard shard;
  Status Check() const;
};

/// Runs the eval (suite "orientation"). `progress(done, total)` after each
/// image. Errors: InvalidInput for bad options; the CNN loader's errors for a
/// missing or bad weights file; the renderer's errors.
Result<SuiteReport> RunOrientationEval(const OrientationEvalOptions& options,
                                       const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::eval
