#include "autograsp/eval/report_merge.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "autograsp/common/json_fields_internal.h"
#include "autograsp/eval/mug_convergence.h"
#include "autograsp/eval/mug_detect.h"

namespace autograsp::eval {
namespace {

using internal::FieldError;
using nlohmann::json;

/// A number, or null (how the writer stores a NaN or an infinity) as NaN.
double NumberOrNan(const json& v, const std::string& field) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw FieldError{field, "expected a number, got " + v.dump()};
  return v.get<double>();
}

/// A sample list as the writer stores it: one number, or an array of numbers.
std::vector<double> Samples(const json& v, const std::string& field) {
  std::vector<double> out;
  if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) {
      out.push_back(NumberOrNan(v[i], field + "[" + std::to_string(i) + "]"));
    }
  } else {
    out.push_back(NumberOrNan(v, field));
  }
  return out;
}

MetricSamples SampleMap(const json& j, const std::string& field) {
  if (!j.is_object()) throw FieldError{field, "expected an object, got " + j.dump()};
  MetricSamples out;
  for (const auto& [name, v] : j.items()) out[name] = Samples(v, field + "." + name);
  return out;
}

const json& Member(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) throw FieldError{where.empty() ? key : where + "." + key, "missing"};
  return j.at(key);
}

int Int(const json& j, const std::string& key, const std::string& where = "") {
  const json& v = Member(j, key, where);
  if (!v.is_number_integer()) throw FieldError{key, "expected an integer, got " + v.dump()};
  return v.get<int>();
}

TrialRecord TrialFromJson(const json& j) {
  if (!j.is_object()) throw FieldError{"(line)", "expected an object"};
  TrialRecord t;
  t.trial = Int(j, "trial");
  const json& seed = Member(j, "seed", "");
  if (!seed.is_number_unsigned()) throw FieldError{"seed", "expected an unsigned integer"};
  t.seed = seed.get<uint64_t>();
  const json& success = Member(j, "success", "");
  if (!success.is_boolean()) throw FieldError{"success", "expected true or false"};
  t.success = success.get<bool>();
  const json& reason = Member(j, "failure_reason", "");
  if (!reason.is_string()) throw FieldError{"failure_reason", "expected a string"};
  t.failure_reason = reason.get<std::string>();
  t.metrics = SampleMap(Member(j, "metrics", ""), "metrics");
  t.timings_ms = SampleMap(Member(j, "timings_ms", ""), "timings_ms");
  t.sim_time_s = NumberOrNan(Member(j, "sim_time_s", ""), "sim_time_s");
  t.wall_time_s = NumberOrNan(Member(j, "wall_time_s", ""), "wall_time_s");
  return t;
}

/// The summary's own fields (not the statistics, which are recomputed).
void SummaryInto(const json& j, SuiteReport* r) {
  if (!j.is_object()) throw FieldError{"(top level)", "expected an object"};
  const json& suite = Member(j, "suite", "");
  if (!suite.is_string()) throw FieldError{"suite", "expected a string"};
  r->suite = suite.get<std::string>();
  const json& seed = Member(j, "seed", "");
  if (!seed.is_number_unsigned()) throw FieldError{"seed", "expected an unsigned integer"};
  r->seed = seed.get<uint64_t>();
  const json& metrics = Member(j, "metrics", "");
  if (!metrics.is_object()) throw FieldError{"metrics", "expected an object"};
  for (const auto& [name, m] : metrics.items()) {
    if (m.is_object() && m.contains("unit") && m.at("unit").is_string()) {
      r->metric_units[name] = m.at("unit").get<std::string>();
    }
  }
  if (j.contains("suite_metrics")) {
    const json& sm = j.at("suite_metrics");
    if (!sm.is_object()) throw FieldError{"suite_metrics", "expected an object"};
    for (const auto& [name, m] : sm.items()) {
      const std::string field = "suite_metrics." + name;
      const json& unit = Member(m, "unit", field);
      if (!unit.is_string()) throw FieldError{field + ".unit", "expected a string"};
      r->suite_metrics[name] = {unit.get<std::string>(),
                                NumberOrNan(Member(m, "value", field), field + ".value")};
      r->metric_units.erase(name);
    }
  }
  if (j.contains("parameters")) {
    const json& p = j.at("parameters");
    if (!p.is_object()) throw FieldError{"parameters", "expected an object"};
    for (const auto& [name, v] : p.items()) r->parameters[name] = Samples(v, "parameters." + name);
  }
  r->suite_trials = Int(j, "trials");
  if (j.contains("shard")) {
    const json& s = j.at("shard");
    r->shard.index = Int(s, "index", "shard");
    r->shard.count = Int(s, "count", "shard");
    r->suite_trials = Int(s, "suite_trials", "shard");
    const Status ok = r->shard.Check("shard");
    if (!ok.ok()) throw FieldError{"shard", ok.message()};
  }
}

bool SameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Suite metrics that the suite computes from its trials (FinishMergedReport
/// computes them again); every other suite metric is a constant of the run
/// (e.g. the shared calibration's) that every shard must agree on.
bool IsDerivedSuiteMetric(const std::string& suite, const std::string& name) {
  if (suite == "mug-detect") {
    return name.rfind("precision", 0) == 0 || name.rfind("recall", 0) == 0 ||
           name == "average_precision" || name == "images_with_mug";
  }
  if (suite == "mug-convergence") return name == "convergence_at_half_diameter";
  return false;
}

double Parameter(const SuiteReport& r, const std::string& name, bool* found) {
  auto it = r.parameters.find(name);
  *found = it != r.parameters.end() && it->second.size() == 1;
  return *found ? it->second[0] : 0;
}

}  // namespace

Result<SuiteReport> ReadSuiteReport(const std::string& dir) {
  SuiteReport r;
  const std::string summary_path = dir + "/summary.json";
  Result<bool> summary = internal::ParseJsonFile<bool>(
      "eval summary", summary_path, [&](const json& root) {
        SummaryInto(root, &r);
        return true;
      });
  if (!summary.ok()) return summary.status();
  const std::string trials_path = dir + "/trials.jsonl";
  std::ifstream in(trials_path);
  if (!in) return NotFound("eval trials " + trials_path + ": cannot be opened");
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::string where = "eval trials " + trials_path + ":" + std::to_string(line_no);
    try {
      r.trials.push_back(TrialFromJson(json::parse(line)));
    } catch (const json::exception& e) {
      return InvalidInput(where + ": not valid JSON: " + e.what());
    } catch (const FieldError& e) {
      return InvalidInput(where + ": field '" + e.field + "': " + e.problem);
    }
  }
  return r;
}

Result<SuiteReport> MergeShardReports(const std::vector<SuiteReport>& shards,
                                      const std::vector<std::string>& names) {
  if (shards.empty()) return InvalidInput("report merge: no shards given");
  if (names.size() != shards.size()) {
    return InvalidInput("report merge: one name per shard needed");
  }
  const SuiteReport& first = shards.front();
  const int count = first.shard.count;
  if (static_cast<int>(shards.size()) != count) {
    return InvalidInput("report merge: " + names[0] + " is shard " +
                        std::to_string(first.shard.index) + " of " + std::to_string(count) +
                        ", but " + std::to_string(shards.size()) + " shards were given");
  }
  SuiteReport merged;
  merged.suite = first.suite;
  merged.seed = first.seed;
  merged.parameters = first.parameters;
  std::set<int> indices;
  for (size_t k = 0; k < shards.size(); ++k) {
    const SuiteReport& s = shards[k];
    const std::string& name = names[k];
    const auto differs = [&](const std::string& what) {
      return InvalidInput("report merge: " + name + " differs from " + names[0] + " in " + what);
    };
    if (s.suite != first.suite) return differs("suite (" + s.suite + " vs " + first.suite + ")");
    if (s.seed != first.seed) return differs("seed");
    if (s.shard.count != count) return differs("shard count");
    if (s.suite_trials != first.suite_trials) return differs("the suite's trial count");
    if (s.parameters != first.parameters) return differs("parameters");
    if (!indices.insert(s.shard.index).second) {
      return InvalidInput("report merge: " + name + " is shard " + std::to_string(s.shard.index) +
                          ", given twice");
    }
    for (const auto& [metric, unit] : s.metric_units) {
      auto [it, inserted] = merged.metric_units.emplace(metric, unit);
      if (!inserted && it->second != unit) return differs("the unit of " + metric);
    }
    for (const auto& [metric, uv] : s.suite_metrics) {
      if (IsDerivedSuiteMetric(s.suite, metric)) continue;
      auto [it, inserted] = merged.suite_metrics.emplace(metric, uv);
      if (!inserted && (it->second.first != uv.first || !SameValue(it->second.second, uv.second))) {
        return differs("suite metric " + metric + " (a constant of the run)");
      }
    }
    for (const TrialRecord& t : s.trials) {
      if (!s.shard.Contains(t.trial)) {
        return InvalidInput("report merge: " + name + " (shard " + std::to_string(s.shard.index) +
                            "/" + std::to_string(count) + ") holds trial " +
                            std::to_string(t.trial) + ", which is not its own");
      }
      merged.trials.push_back(t);
    }
  }
  std::sort(merged.trials.begin(), merged.trials.end(),
            [](const TrialRecord& a, const TrialRecord& b) { return a.trial < b.trial; });
  for (size_t i = 0; i < merged.trials.size(); ++i) {
    if (i > 0 && merged.trials[i].trial == merged.trials[i - 1].trial) {
      return InvalidInput("report merge: trial " + std::to_string(merged.trials[i].trial) +
                          " appears twice");
    }
  }
  const int expected = first.suite_trials;
  if (static_cast<int>(merged.trials.size()) != expected) {
    // Name the first missing trial (a shard that stopped early).
    int missing = 0;
    for (const TrialRecord& t : merged.trials) {
      if (t.trial != missing) break;
      ++missing;
    }
    return InvalidInput("report merge: the shards hold " + std::to_string(merged.trials.size()) +
                        " of the suite's " + std::to_string(expected) + " trials (trial " +
                        std::to_string(missing) + " is missing: in shard " +
                        std::to_string(missing % count) + ")");
  }
  merged.suite_trials = expected;
  return merged;
}

Status FinishMergedReport(SuiteReport report, const std::string& dir) {
  if (report.suite == "mug-detect") {
    bool has_threshold = false, has_distance = false;
    const double threshold = Parameter(report, "threshold", &has_threshold);
    const double distance = Parameter(report, "true_positive_distance_m", &has_distance);
    if (!has_threshold || !has_distance) {
      return InvalidInput("report merge: the mug-detect shards lack the parameters threshold and "
                          "true_positive_distance_m");
    }
    Result<MugDetectResult> r = SummarizeMugDetect(std::move(report), threshold, distance);
    if (!r.ok()) return r.status();
    return WriteMugDetect(dir, *r);
  }
  if (report.suite == "mug-convergence") {
    bool has_diameter = false;
    const double diameter = Parameter(report, "cup_diameter_m", &has_diameter);
    if (!has_diameter) return InvalidInput("report merge: no parameter cup_diameter_m");
    Result<MugConvergenceResult> r = SummarizeMugConvergence(std::move(report));
    if (!r.ok()) return r.status();
    return WriteMugConvergence(dir, *r, diameter);
  }
  return WriteSuiteReport(dir, report);
}

}  // namespace autograsp::eval
