#include "autograsp/eval/pick_place_suite.h"

#include <algorithm>
#include <filesystem>

#include "autograsp/common/files.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::eval {

Status PickPlaceSuiteOptions::Check() const {
  if (trials < 1 || trials > 100000) return InvalidInput("--trials must be in [1, 100000]");
  if (out_dir.empty()) return InvalidInput("--out must name a directory");
  AG_RETURN_IF_ERROR(trial.Check());
  AG_RETURN_IF_ERROR(shard.Check("--shard"));
  for (int t : record_trials) {
    if (t < 0 || t >= trials) {
      return InvalidInput("--record-trials: trial " + std::to_string(t) + " is not in [0, " +
                          std::to_string(trials) + ")");
    }
  }
  if (!record_trials.empty() && record_dir.empty()) {
    return InvalidInput("--record-trials needs --record DIR");
  }
  if (record.video && record_dir.empty()) return InvalidInput("--video needs --record DIR");
  if (record.video) AG_RETURN_IF_ERROR(record.video_options.Check());
  return calibration.Check();
}

Result<CalibrationSessionResult> CalibrateAndSave(
    const std::string& scene_path, uint64_t seed, const CalibrationSessionOptions& options,
    const std::string& out_path, double pixel_noise_sigma,
    const sim::InstanceErrorOptions& instance_errors) {
  sim::SimOptions so;
  so.scene_path = scene_path;
  so.seed = seed;
  so.noise.pixel_sigma = pixel_noise_sigma;
  so.instance_errors = instance_errors;
  Result<std::unique_ptr<sim::SimWorld>> world = sim::SimWorld::Create(so);
  if (!world.ok()) return world.status();
  CalibrationSessionOptions co = options;
  co.seed = seed;
  Result<CalibrationSessionResult> r = RunCalibrationSession(**world, co);
  if (!r.ok()) return r.status();
  const std::filesystem::path parent = std::filesystem::path(out_path).parent_path();
  if (!parent.empty()) {
    AG_RETURN_IF_ERROR(CreateDirectories(parent.string()));
  }
  AG_RETURN_IF_ERROR(perception::SaveStereoCalibration(out_path, r->calibration));
  return r;
}

Result<SuiteReport> RunPickPlaceSuite(const PickPlaceSuiteOptions& o,
                                      const std::function<void(const TrialRecord&)>& progress) {
  AG_RETURN_IF_ERROR(o.Check());
  AG_RETURN_IF_ERROR(CreateDirectories(o.out_dir, "output directory"));
  SuiteReport report;
  report.suite = "pick-place";
  report.seed = o.seed;
  report.metric_units = PickPlaceMetricUnits();
  PickPlaceTrialOptions to = o.trial;
  to.calibration = o.calibration;
  const std::filesystem::path out = std::filesystem::absolute(o.out_dir);
  if (!o.trial.instance_errors.enabled) {
    // The ideal robot: one stereo calibration for every trial, nominal mounts.
    const std::string cal_path = (out / "calibration.yml").string();
    CalibrationSessionOptions co = o.calibration;
    co.calibrate_mounts = false;
    const std::string scene = ResolvePath(o.trial.root_dir, o.trial.scene);
    Result<CalibrationSessionResult> cal = CalibrateAndSave(
        scene, o.seed, co, cal_path, o.trial.pixel_noise_sigma, o.trial.instance_errors);
    if (!cal.ok()) return cal.status();
    report.suite_metrics["calibration_rms_px"] = {"px", cal->calibration.rms_px};
    report.suite_metrics["baseline_error_mm"] = {"mm", cal->baseline_error_mm};
    to.calibration_file = cal_path;
  }
  report.shard = o.shard;
  report.suite_trials = o.trials;
  if (!o.record_dir.empty()) {
    // Whether a trial fails is known only afterwards: keep every trial's
    // pictures and replay, write those asked for.
    to.keep_diagnostics = true;
    to.replay_rate_hz = kRecordReplayRateHz;
  }
  Status recorded = Status::Ok();
  for (int i = 0; i < o.trials; ++i) {
    if (!o.shard.Contains(i)) continue;
    if (o.trial.instance_errors.enabled) {
      to.calibrate_to = (out / "calibration" / ("trial_" + std::to_string(i) + ".yml")).string();
    }
    Result<PickPlaceTrialResult> r = RunPickPlaceTrial(i, o.seed + 1 + i, to);
    if (!r.ok()) return r.status();
    report.trials.push_back(r->record);
    const bool listed =
        std::find(o.record_trials.begin(), o.record_trials.end(), i) != o.record_trials.end();
    if (!o.record_dir.empty() && recorded.ok() && (listed || !r->record.success)) {
      // A failed recording ends the recording, not the suite: the report
      // is written and the error returned after it.
      const std::string dir =
          (std::filesystem::path(o.record_dir) / ("trial_" + std::to_string(i))).string();
      Result<std::string> files = RecordTrial(dir, *r, o.record);
      if (!files.ok()) recorded = files.status();
    }
    if (progress) progress(r->record);
  }
  AG_RETURN_IF_ERROR(WriteSuiteReport(o.out_dir, report));
  AG_RETURN_IF_ERROR(recorded);
  return report;
}

}  // namespace autograsp::eval
