// Sharded evals (--shard I/N) and `report merge`: the shards partition the
// trials, and their merged report equals the unsharded run's apart from
// wall-clock times (checked on real suites: mug-detect, mug-convergence,
// orientation); bad shard sets and malformed reports are refused by name.
#include "autograsp/eval/report_merge.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "autograsp/eval/mug_convergence.h"
#include "autograsp/eval/mug_detect.h"
#include "autograsp/eval/orientation_suite.h"
#include "autograsp/eval/shard.h"

namespace ev = autograsp::eval;
using nlohmann::json;

namespace {

std::string Scratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/report_merge_test_" + name + "_" +
                          std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// summary.json without its wall-clock part.
json SummaryWithoutTimes(const std::string& dir) {
  json j = json::parse(ReadText(dir + "/summary.json"));
  j.erase("timings_ms");
  return j;
}

// trials.jsonl without wall-clock fields, one object a line.
std::vector<json> TrialsWithoutTimes(const std::string& dir) {
  std::vector<json> out;
  std::istringstream in(ReadText(dir + "/trials.jsonl"));
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    j.erase("timings_ms");
    j.erase("wall_time_s");
    out.push_back(j);
  }
  return out;
}

// Reads the shard reports back from their directories and merges them into `out`.
void MergeDirs(const std::vector<std::string>& dirs, const std::string& out) {
  std::vector<ev::SuiteReport> reports;
  for (const std::string& d : dirs) {
    auto r = ev::ReadSuiteReport(d);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    reports.push_back(std::move(r).value());
  }
  auto merged = ev::MergeShardReports(reports, dirs);
  ASSERT_TRUE(merged.ok()) << merged.status().ToString();
  const autograsp::Status w = ev::FinishMergedReport(std::move(merged).value(), out);
  ASSERT_TRUE(w.ok()) << w.ToString();
}

void ExpectSameReport(const std::string& whole, const std::string& merged) {
  EXPECT_EQ(SummaryWithoutTimes(whole), SummaryWithoutTimes(merged));
  EXPECT_EQ(TrialsWithoutTimes(whole), TrialsWithoutTimes(merged));
}

TEST(Shard, ParsesAndRejects) {
  auto s = ev::ParseShard("2/5");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 5);
  for (const char* bad : {"", "3", "5/5", "-1/4", "1/0", "a/4", "1/4x", "1/ 4", "0/100001"}) {
    auto r = ev::ParseShard(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.status().message().find("--shard"), std::string::npos) << r.status().message();
  }
}

TEST(Shard, ShardsPartitionTheTrials) {
  for (int count : {1, 2, 3, 7}) {
    for (int total : {0, 1, 5, 20}) {
      std::multiset<int> seen;
      int sizes = 0;
      for (int index = 0; index < count; ++index) {
        const ev::Shard shard{index, count};
        int mine = 0;
        for (int t = 0; t < total; ++t) {
          if (shard.Contains(t)) {
            seen.insert(t);
            ++mine;
          }
        }
        EXPECT_EQ(mine, shard.Size(total)) << index << "/" << count << " of " << total;
        sizes += mine;
      }
      EXPECT_EQ(sizes, total);
      for (int t = 0; t < total; ++t) EXPECT_EQ(seen.count(t), 1u) << t;
    }
  }
}

ev::MugDetectOptions SmallMugDetect() {
  ev::MugDetectOptions o;
  o.seed = 31;
  o.images = 5;
  return o;
}

TEST(ReportMerge, MugDetectShardsEqualTheWholeRun) {
  const std::string root = Scratch("mug_detect");
  auto whole = ev::RunMugDetect(SmallMugDetect());
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  ASSERT_TRUE(ev::WriteMugDetect(root + "/whole", *whole).ok());
  std::vector<std::string> dirs;
  for (int i : {2, 0, 1}) {  // any order
    ev::MugDetectOptions o = SmallMugDetect();
    o.shard = {i, 3};
    auto part = ev::RunMugDetect(o);
    ASSERT_TRUE(part.ok()) << part.status().ToString();
    EXPECT_EQ(static_cast<int>(part->report.trials.size()), o.shard.Size(o.images));
    dirs.push_back(root + "/shard" + std::to_string(i));
    ASSERT_TRUE(ev::WriteMugDetect(dirs.back(), *part).ok());
    EXPECT_TRUE(SummaryWithoutTimes(dirs.back()).contains("shard"));
  }
  MergeDirs(dirs, root + "/merged");
  ExpectSameReport(root + "/whole", root + "/merged");
  EXPECT_FALSE(SummaryWithoutTimes(root + "/merged").contains("shard"));
  EXPECT_EQ(ReadText(root + "/whole/pr_curve.csv"), ReadText(root + "/merged/pr_curve.csv"));
  std::filesystem::remove_all(root);
}

TEST(ReportMerge, MugConvergenceShardsEqualTheWholeRun) {
  const std::string root = Scratch("mug_convergence");
  ev::MugConvergenceOptions o;
  o.seed = 12;
  o.angles_deg = {0, 10};
  o.offsets_diameter = {0, 0.5};
  o.trials_per_cell = 2;
  o.images = 1;
  auto whole = ev::RunMugConvergence(o);
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  ASSERT_TRUE(ev::WriteMugConvergence(root + "/whole", *whole, o.cup_diameter_m).ok());
  std::vector<std::string> dirs;
  for (int i : {0, 1}) {
    o.shard = {i, 2};
    auto part = ev::RunMugConvergence(o);
    ASSERT_TRUE(part.ok()) << part.status().ToString();
    dirs.push_back(root + "/shard" + std::to_string(i));
    ASSERT_TRUE(ev::WriteMugConvergence(dirs.back(), *part, o.cup_diameter_m).ok());
  }
  MergeDirs(dirs, root + "/merged");
  ExpectSameReport(root + "/whole", root + "/merged");
  EXPECT_EQ(ReadText(root + "/whole/convergence.csv"),
            ReadText(root + "/merged/convergence.csv"));
  std::filesystem::remove_all(root);
}

// A whole suite's report and its shards', made once for the error tests below.
struct OrientationRun {
  std::string root;
  std::vector<std::string> shards;  // 0/3, 1/3, 2/3
};

const OrientationRun& Orientation() {
  static const OrientationRun run = [] {
    OrientationRun r;
    r.root = Scratch("orientation");
    ev::OrientationEvalOptions o;
    o.samples = 7;
    o.seed = 77;
    o.cnns = {};  // the moments estimator alone
    auto whole = ev::RunOrientationEval(o);
    if (!whole.ok() || !ev::WriteSuiteReport(r.root + "/whole", *whole).ok()) {
      throw std::runtime_error("orientation suite failed");
    }
    for (int i = 0; i < 3; ++i) {
      o.shard = {i, 3};
      auto part = ev::RunOrientationEval(o);
      r.shards.push_back(r.root + "/shard" + std::to_string(i));
      if (!part.ok() || !ev::WriteSuiteReport(r.shards.back(), *part).ok()) {
        throw std::runtime_error("orientation shard failed");
      }
    }
    return r;
  }();
  return run;
}

TEST(ReportMerge, OrientationShardsEqualTheWholeRun) {
  const OrientationRun& run = Orientation();
  const std::string out = run.root + "/merged";
  MergeDirs(run.shards, out);
  ExpectSameReport(run.root + "/whole", out);
}

std::vector<ev::SuiteReport> Read(const std::vector<std::string>& dirs) {
  std::vector<ev::SuiteReport> out;
  for (const auto& d : dirs) out.push_back(ev::ReadSuiteReport(d).value());
  return out;
}

std::string MergeError(std::vector<ev::SuiteReport> reports) {
  std::vector<std::string> names;
  for (size_t i = 0; i < reports.size(); ++i) names.push_back("shard_dir_" + std::to_string(i));
  auto merged = ev::MergeShardReports(reports, names);
  return merged.ok() ? "" : merged.status().message();
}

TEST(ReportMerge, RefusesShardSetsThatAreNotOneRun) {
  const OrientationRun& run = Orientation();
  const std::vector<ev::SuiteReport> good = Read(run.shards);
  ASSERT_EQ(MergeError(good), "");

  std::vector<ev::SuiteReport> r = {good[0], good[1]};
  EXPECT_NE(MergeError(r).find("of 3, but 2 shards"), std::string::npos) << MergeError(r);

  r = {good[0], good[1], good[1]};
  EXPECT_NE(MergeError(r).find("given twice"), std::string::npos) << MergeError(r);

  r = good;
  r[2].seed += 1;
  EXPECT_NE(MergeError(r).find("shard_dir_2 differs from shard_dir_0 in seed"), std::string::npos)
      << MergeError(r);

  r = good;
  r[1].suite = "pick-place";
  EXPECT_NE(MergeError(r).find("suite"), std::string::npos) << MergeError(r);

  r = good;
  r[1].trials.pop_back();  // a shard that stopped early
  EXPECT_NE(MergeError(r).find("is missing"), std::string::npos) << MergeError(r);

  r = good;
  r[0].trials.push_back(r[1].trials.front());  // a trial in the wrong shard
  EXPECT_NE(MergeError(r).find("not its own"), std::string::npos) << MergeError(r);

  r = good;
  r[1].suite_metrics["calibration_rms_px"] = {"px", 0.2};  // constants of the run must agree
  r[0].suite_metrics["calibration_rms_px"] = {"px", 0.3};
  EXPECT_NE(MergeError(r).find("calibration_rms_px"), std::string::npos) << MergeError(r);
}

TEST(ReportMerge, MalformedReportsNameFileLineAndField) {
  const OrientationRun& run = Orientation();
  const std::string dir = run.root + "/broken";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(run.shards[0] + "/summary.json", dir + "/summary.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::vector<json> trials = TrialsWithoutTimes(run.shards[0]);
  ASSERT_GE(trials.size(), 2u);
  trials[1]["success"] = "yes";
  {
    std::ofstream out(dir + "/trials.jsonl");
    for (const json& t : trials) {
      json full = t;
      full["timings_ms"] = json::object();
      full["wall_time_s"] = 0.0;
      out << full.dump() << "\n";
    }
  }
  auto r = ev::ReadSuiteReport(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(dir + "/trials.jsonl:2"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("'success'"), std::string::npos) << r.status().message();

  {
    std::ofstream out(dir + "/trials.jsonl");
    out << "{\"trial\": 0, \n";
  }
  r = ev::ReadSuiteReport(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(":1: not valid JSON"), std::string::npos)
      << r.status().message();

  {
    std::ofstream out(dir + "/summary.json");
    out << "{\"suite\": \"orientation\", \"seed\": 1, \"trials\": 3, \"metrics\": {}, "
           "\"shard\": {\"index\": 4, \"count\": 3, \"suite_trials\": 7}}";
  }
  r = ev::ReadSuiteReport(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("summary.json"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("shard index 4"), std::string::npos)
      << r.status().message();

  r = ev::ReadSuiteReport(run.root + "/does_not_exist");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), autograsp::StatusCode::kNotFound);
}

}  // namespace
