#include "autograsp/eval/report.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "autograsp/common/files.h"
#include "autograsp/eval/summary_plot.h"
#include "autograsp/math/statistics.h"

namespace autograsp::eval {
namespace {

using nlohmann::ordered_json;

ordered_json SamplesJson(const MetricSamples& m) {
  ordered_json j = ordered_json::object();
  for (const auto& [name, v] : m) {
    if (v.size() == 1) {
      j[name] = v[0];
    } else {
      j[name] = v;
    }
  }
  return j;
}

ordered_json SummaryOf(const std::vector<double>& v, const std::string* unit) {
  const SampleSummary s = Summarize(v);
  ordered_json j;
  if (unit) j["unit"] = *unit;
  j["mean"] = s.mean;
  j["median"] = s.median;
  j["p95"] = s.p95;
  j["max"] = s.max;
  j["n"] = s.n;
  return j;
}

}  // namespace

std::string FailureClass(const std::string& reason) {
  std::vector<std::string> fields;
  for (size_t start = 0;;) {
    const size_t colon = reason.find(": ", start);
    fields.push_back(reason.substr(start, colon == std::string::npos ? colon : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 2;
  }
  std::string cls = fields[0];
  if (fields.size() > 1) {
    const std::string& next = fields[1];
    const std::string word = next.substr(0, next.find(' '));
    bool status_code = false;  // Status::ToString's "code_name: message"
    for (int c = static_cast<int>(StatusCode::kInvalidInput);
         c <= static_cast<int>(StatusCode::kInternal); ++c) {
      status_code = status_code || word == StatusCodeName(static_cast<StatusCode>(c));
    }
    if (cls == "scoring") {
      cls += ": " + next.substr(0, next.find(" ("));  // a detail in parentheses is not the class
    } else if (status_code || cls == "limits") {      // the limit kind
      cls += ": " + word;
    }
  }
  // Numbers (with their decimals and signs) become '#'.
  std::string out;
  for (size_t i = 0; i < cls.size(); ++i) {
    const char c = cls[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i + 1 < cls.size() && (std::isdigit(static_cast<unsigned char>(cls[i + 1])) ||
                                    cls[i + 1] == '.' || cls[i + 1] == 'e')) {
        ++i;
      }
      if (!out.empty() && out.back() == '-') out.pop_back();
      out += '#';
    } else {
      out += c;
    }
  }
  return out;
}

std::map<std::string, int> FailuresByReason(const std::vector<TrialRecord>& trials) {
  std::map<std::string, int> by_reason;
  for (const TrialRecord& t : trials) {
    if (!t.success) ++by_reason[FailureClass(t.failure_reason)];
  }
  return by_reason;
}

std::string TrialToJsonLine(const TrialRecord& t) {
  ordered_json j;
  j["trial"] = t.trial;
  j["seed"] = t.seed;
  j["success"] = t.success;
  j["failure_reason"] = t.failure_reason;
  j["metrics"] = SamplesJson(t.metrics);
  j["timings_ms"] = SamplesJson(t.timings_ms);
  j["sim_time_s"] = t.sim_time_s;
  j["wall_time_s"] = t.wall_time_s;
  return j.dump();
}

int CountSuccesses(const std::vector<TrialRecord>& trials) {
  return static_cast<int>(
      std::count_if(trials.begin(), trials.end(), [](const TrialRecord& t) { return t.success; }));
}

namespace {
MetricSamples Pool(const std::vector<TrialRecord>& trials, MetricSamples TrialRecord::*field) {
  MetricSamples out;
  for (const TrialRecord& t : trials) {
    for (const auto& [k, v] : t.*field) out[k].insert(out[k].end(), v.begin(), v.end());
  }
  return out;
}
}  // namespace

MetricSamples PoolMetrics(const std::vector<TrialRecord>& trials) {
  return Pool(trials, &TrialRecord::metrics);
}
MetricSamples PoolTimings(const std::vector<TrialRecord>& trials) {
  return Pool(trials, &TrialRecord::timings_ms);
}

std::string SummaryJson(const SuiteReport& r) {
  const int successes = CountSuccesses(r.trials);
  MetricSamples metrics = PoolMetrics(r.trials);
  const MetricSamples timings = PoolTimings(r.trials);
  for (const auto& [k, uv] : r.suite_metrics) metrics[k].push_back(uv.second);
  const int n = static_cast<int>(r.trials.size());
  ordered_json j;
  j["suite"] = r.suite;
  j["seed"] = r.seed;
  j["trials"] = n;
  j["successes"] = successes;
  j["success_rate"] = n > 0 ? static_cast<double>(successes) / n : 0.0;
  const auto [lo, hi] = Wilson95(successes, n);
  j["wilson95"] = {lo, hi};
  j["failures_by_reason"] = FailuresByReason(r.trials);
  ordered_json jm = ordered_json::object();
  for (const auto& [k, v] : metrics) {
    std::string unit = "";
    if (auto it = r.metric_units.find(k); it != r.metric_units.end()) unit = it->second;
    if (auto it = r.suite_metrics.find(k); it != r.suite_metrics.end()) unit = it->second.first;
    jm[k] = SummaryOf(v, &unit);
  }
  j["metrics"] = jm;
  ordered_json jt = ordered_json::object();
  for (const auto& [k, v] : timings) jt[k] = SummaryOf(v, nullptr);
  j["timings_ms"] = jt;
  ordered_json js = ordered_json::object();
  for (const auto& [k, uv] : r.suite_metrics) js[k] = {{"unit", uv.first}, {"value", uv.second}};
  j["suite_metrics"] = js;
  if (!r.parameters.empty()) {
    ordered_json jp = ordered_json::object();
    for (const auto& [k, v] : r.parameters) {
      if (v.size() == 1) {
        jp[k] = v[0];
      } else {
        jp[k] = v;
      }
    }
    j["parameters"] = jp;
  }
  if (!r.shard.whole()) {
    j["shard"] = {
        {"index", r.shard.index}, {"count", r.shard.count}, {"suite_trials", r.suite_trials}};
  }
  return j.dump(2) + "\n";
}

Status WriteSuiteReport(const std::string& dir, const SuiteReport& r) {
  AG_RETURN_IF_ERROR(CreateDirectories(dir, "output directory"));
  std::string lines;
  for (const auto& t : r.trials) lines += TrialToJsonLine(t) + "\n";
  AG_RETURN_IF_ERROR(WriteFileAtomic(dir + "/trials.jsonl", lines));
  Result<std::string> png = SummaryPng(r);
  if (!png.ok()) return png.status();
  AG_RETURN_IF_ERROR(WriteFileAtomic(dir + "/summary.png", *png));
  return WriteFileAtomic(dir + "/summary.json", SummaryJson(r));
}

}  // namespace autograsp::eval
