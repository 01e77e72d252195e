#pragma once
/// The eval output schema of docs/design.md (other tools read it: extend, never rename).
///   DIR/summary.json: {"suite", "seed", "trials", "successes", "success_rate",
///     "wilson95": [lo, hi], "failures_by_reason": {CLASS: count} (FailureClass),
///     "metrics": {NAME: {"unit", "mean", "median", "p95", "max", "n"}},
///     "timings_ms": {STAGE: {"mean", "median", "p95", "max", "n"}},
///     "suite_metrics": {NAME: {"unit", "value"}} (also in "metrics", as before),
///     "parameters": {NAME: number or [numbers]} (if any),
///     "shard": {"index", "count", "suite_trials"} (a shard's report only)}
///   DIR/trials.jsonl: one object a line: {"trial", "seed", "success", "failure_reason",
///     "metrics": {}, "timings_ms": {}, "sim_time_s", "wall_time_s"}
///   DIR/summary.png: the report as a picture (summary_plot.h), for people.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/eval/shard.h"

namespace autograsp::eval {

/// A metric sample list of one trial: a trial may contribute several samples
/// of one metric (e.g. one position error per perceived item).
using MetricSamples = std::map<std::string, std::vector<double>>;

/// One trial's record.
struct TrialRecord {
  int trial = 0;
  uint64_t seed = 0;
  bool success = false;
  std::string failure_reason;  ///< empty on success
  MetricSamples metrics;       ///< name -> samples (a single sample is written as a number)
  MetricSamples timings_ms;    ///< stage -> samples, ms
  double sim_time_s = 0;
  double wall_time_s = 0;
};

/// A suite's records plus the units of its metrics.
struct SuiteReport {
  std::string suite;
  uint64_t seed = 0;
  std::map<std::string, std::string> metric_units;  ///< metric name -> unit, e.g. "mm"
  std::vector<TrialRecord> trials;
  /// Extra top-level fields for summary.json (suite-wide figures such as the
  /// calibration's), name -> {unit, value}.
  std::map<std::string, std::pair<std::string, double>> suite_metrics;
  /// The suite options that its suite-wide figures depend on (e.g. the
  /// detection threshold), name -> values: what `report merge` needs to
  /// compute them again over all shards' trials.
  std::map<std::string, std::vector<double>> parameters;
  /// The shard this report covers (shard.h); {0, 1}: the whole suite.
  Shard shard;
  /// Trials of the whole (unsharded) suite; written for a shard only.
  int suite_trials = 0;
};

/// The class of a failure reason, for counting failures by reason: its first
/// ": "-separated field (the failed action, or "missed", ...); with the
/// status code after it ("InspectObject: timeout"), the limit kind
/// ("limits: joint_velocity"), or for "scoring" the second field up to a
/// detail in parentheses; numbers replaced by '#'. "" for "".
std::string FailureClass(const std::string& reason);

/// Trials with success true.
int CountSuccesses(const std::vector<TrialRecord>& trials);

/// Every trial's samples of each metric (timings: of each stage, ms), pooled
/// in trial order.
MetricSamples PoolMetrics(const std::vector<TrialRecord>& trials);
MetricSamples PoolTimings(const std::vector<TrialRecord>& trials);

/// The failed trials counted by FailureClass.
std::map<std::string, int> FailuresByReason(const std::vector<TrialRecord>& trials);

/// One trial as a JSON line (no trailing newline).
std::string TrialToJsonLine(const TrialRecord& t);
/// summary.json text.
std::string SummaryJson(const SuiteReport& r);
/// Writes DIR/trials.jsonl, DIR/summary.png (summary_plot.h) and, last,
/// DIR/summary.json (each through a temporary file and a rename, so a crash
/// leaves no half-written report). Creates DIR.
Status WriteSuiteReport(const std::string& dir, const SuiteReport& r);
}  // namespace autograsp::eval
