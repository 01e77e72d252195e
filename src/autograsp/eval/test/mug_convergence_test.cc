#include "autograsp/eval/mug_convergence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ag = autograsp;
namespace ev = autograsp::eval;

namespace {

ev::MugConvergenceOptions Tiny() {
  ev::MugConvergenceOptions o;
  o.seed = 11;
  o.angles_deg = {0, 10};
  o.offsets_diameter = {0, 0.5};
  o.trials_per_cell = 2;
  o.images = 2;
  return o;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(MugConvergence, TinyGridWritesItsFiles) {
  int calls = 0;
  auto r = ev::RunMugConvergence(Tiny(), [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 8);
    EXPECT_EQ(done, calls);
  });
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(calls, 8);
  ASSERT_EQ(r->cells.size(), 4u);
  EXPECT_EQ(r->report.trials.size(), 8u);
  // Starting at the truth the search stays there: the (0 deg, 0) cell converges.
  EXPECT_EQ(r->cells[0].angle_deg, 0);
  EXPECT_EQ(r->cells[0].offset_diameter, 0);
  EXPECT_EQ(r->cells[0].converged, 2);
  EXPECT_EQ(r->summary_offset_diameter, 0.5);
  // The headline metric is the rate over the 0.5-diameter column (angles <= 20 deg).
  const double expected = (r->cells[1].converged + r->cells[3].converged) / 4.0;
  EXPECT_DOUBLE_EQ(r->convergence_at_half_diameter, expected);
  for (const auto& t : r->report.trials) {
    EXPECT_EQ(t.success, t.failure_reason.empty());
    ASSERT_EQ(t.metrics.count("position_error_mm"), 1u);
    ASSERT_EQ(t.timings_ms.count("refine_pose"), 1u);
  }

  const auto dir = (std::filesystem::temp_directory_path() / "ag_mug_convergence_test").string();
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(ev::WriteMugConvergence(dir, *r).ok());
  const std::string csv = ReadAll(dir + "/convergence.csv");
  EXPECT_EQ(csv.rfind("angle_deg,offset_diameter,offset_m,tries,converged,probability\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("0.00,0.0000,0.0000,2,2,1.0000"), std::string::npos) << csv;
  const std::string png = ReadAll(dir + "/convergence.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto j = nlohmann::json::parse(ReadAll(dir + "/summary.json"));
  EXPECT_EQ(j["suite"], "mug-convergence");
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["trials"], 8);
  EXPECT_DOUBLE_EQ(j["metrics"]["convergence_at_half_diameter"]["mean"].get<double>(), expected);
  EXPECT_EQ(j["metrics"]["convergence_at_half_diameter"]["unit"], "fraction");
  EXPECT_TRUE(std::filesystem::exists(dir + "/trials.jsonl"));
  std::filesystem::remove_all(dir);
}

TEST(MugConvergence, SameSeedSameResult) {
  ev::MugConvergenceOptions o = Tiny();
  o.angles_deg = {10};
  o.offsets_diameter = {0.25};
  auto a = ev::RunMugConvergence(o);
  auto b = ev::RunMugConvergence(o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->report.trials.size(), b->report.trials.size());
  for (size_t i = 0; i < a->report.trials.size(); ++i) {
    EXPECT_EQ(a->report.trials[i].seed, b->report.trials[i].seed);
    EXPECT_EQ(a->report.trials[i].metrics.at("position_error_mm"),
              b->report.trials[i].metrics.at("position_error_mm"));
  }
}

TEST(MugConvergence, RejectsBadOptions) {
  ev::MugConvergenceOptions o = Tiny();
  EXPECT_TRUE(o.Check().ok());
  o.angles_deg.clear();
  EXPECT_EQ(ev::RunMugConvergence(o).status().code(), ag::StatusCode::kInvalidInput);
  o = Tiny();
  o.offsets_diameter = {-0.1};
  EXPECT_FALSE(o.Check().ok());
  o = Tiny();
  o.trials_per_cell = 0;
  EXPECT_FALSE(o.Check().ok());
  o = Tiny();
  o.cup_diameter_m = 0;
  EXPECT_FALSE(o.Check().ok());
  o = Tiny();
  o.search.max_rounds = 0;
  EXPECT_FALSE(o.Check().ok());
  o = Tiny();
  o.scene = "models/scenes/does_not_exist.xml";
  EXPECT_FALSE(ev::RunMugConvergence(o).ok());
}
