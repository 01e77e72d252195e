// `autograsp eval orientation`: moments vs the CNN on fresh renders (paper 002, Sec. 3.3).
#include "autograsp/eval/orientation_suite.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "autograsp/common/files.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::eval {

Status OrientationEvalOptions::Check() const {
  if (samples < 1 || samples > 1000000) {
    return InvalidInput("OrientationEvalOptions.samples: expected [1, 1000000], got " +
                        std::to_string(samples));
  }
  for (const auto& [name, path] : cnns) {
    if (name.empty() || name == "moments") {
      return InvalidInput("OrientationEvalOptions.cnns: names must be non-empty and not 'moments'");
    }
    if (path.empty())
      return InvalidInput("OrientationEvalOptions.cnns: empty weights path for " + name);
  }
  AG_RETURN_IF_ERROR(shard.Check("OrientationEvalOptions.shard"));
  return scene.Check();
}

Result<SuiteReport> RunOrientationEval(const OrientationEvalOptions& options,
                                       const std::function<void(int, int)>& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  std::vector<std::pair<std::string, std::unique_ptr<perception::OrientationEstimator>>> estimators;
  estimators.emplace_back("moments", std::make_unique<perception::MomentsOrientationEstimator>());
  for (const auto& [name, path] : options.cnns) {
    auto cnn = perception::CnnOrientationEstimator::Load(ResolvePath(options.root_dir, path));
    if (!cnn.ok()) return cnn.status();
    estimators.emplace_back(name, std::move(cnn).value());
  }
  Result<std::unique_ptr<sim::scenarios::OrientationSampleRenderer>> renderer =
      sim::scenarios::OrientationSampleRenderer::Create(options.scene);
  if (!renderer.ok()) return renderer.status();
  SuiteReport report;
  report.suite = "orientation";
  report.seed = options.seed;
  for (const auto& e : estimators) report.metric_units[e.first + "_orientation_error_deg"] = "deg";
  report.shard = options.shard;
  report.suite_trials = options.samples;
  int done = 0;
  for (int i = 0; i < options.samples; ++i) {
    if (!options.shard.Contains(i)) continue;
    const auto t0 = std::chrono::steady_clock::now();
    TrialRecord t;
    t.trial = i;
    t.seed = sim::scenarios::OrientationSampleSeed(options.seed, i);
    Result<sim::scenarios::OrientationSample> s = (*renderer)->Render(t.seed);
    if (!s.ok()) return s.status();
    const double truth_deg = s->angle_rad * 180 / M_PI;
    t.success = true;
    for (auto& [name, est] : estimators) {
      ThreadCpuTimer timer;
      Result<double> a = est->EstimateAngle(s->image);
      const double ms = timer.ElapsedMs();
      t.timings_ms[name + "_inference"].push_back(ms);
      if (!a.ok()) {
        t.success = false;
        if (!t.failure_reason.empty()) t.failure_reason += "; ";
        t.failure_reason += name + ": " + a.status().message();
        continue;
      }
      t.metrics[name + "_orientation_error_deg"].push_back(
          perception::PeriodicAngleErrorDeg(*a * 180 / M_PI, truth_deg));
    }
    t.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.trials.push_back(std::move(t));
    if (progress) progress(++done, options.shard.Size(options.samples));
  }
  return report;
}

}  // namespace autograsp::eval
