// summary.png: written beside summary.json by WriteSuiteReport, and its
// success bar as long as the success rate (counted in pixels).
#include "autograsp/eval/summary_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace ev = autograsp::eval;

namespace {

ev::SuiteReport Report(int trials, int successes) {
  ev::SuiteReport r;
  r.suite = "test-suite";
  r.seed = 5;
  r.metric_units = {{"position_error_mm", "mm"}, {"count", "count"}};
  for (int i = 0; i < trials; ++i) {
    ev::TrialRecord t;
    t.trial = i;
    t.success = i < successes;
    t.metrics["position_error_mm"] = {0.1 * i, 0.2 * i};
    t.metrics["count"] = {static_cast<double>(i % 3)};
    t.timings_ms["perceive"] = {5.0 + i};
    t.timings_ms["plan"] = {1.0};
    r.trials.push_back(t);
  }
  return r;
}

// Pixels of the success bar's middle row that are the bar's green.
int GreenPixels(const cv::Mat& img) {
  int n = 0;
  for (int u = 0; u < img.cols; ++u) {
    const cv::Vec3b p = img.at<cv::Vec3b>(ev::SummaryPlotLayout::kBarMidRow, u);
    if (p[0] == 60 && p[1] == 170 && p[2] == 60) ++n;
  }
  return n;
}

cv::Mat Decode(const std::string& png) {
  const std::vector<uchar> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

}  // namespace

TEST(SummaryPng, TheSuccessBarIsAsLongAsTheRate) {
  for (auto [trials, successes] : {std::pair{10, 7}, std::pair{20, 20}, std::pair{4, 0}}) {
    auto png = ev::SummaryPng(Report(trials, successes));
    ASSERT_TRUE(png.ok()) << png.status().ToString();
    const cv::Mat img = Decode(*png);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, ev::SummaryPlotLayout::kWidth);
    const double expected =
        static_cast<double>(successes) / trials * ev::SummaryPlotLayout::kBarLength;
    EXPECT_NEAR(GreenPixels(img), expected, 2) << successes << " of " << trials;
  }
}

TEST(SummaryPng, AnEmptyReportStillDraws) {
  ev::SuiteReport r;
  r.suite = "empty";
  auto png = ev::SummaryPng(r);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(GreenPixels(Decode(*png)), 0);
}

TEST(WriteSuiteReport, WritesSummaryPngBesideTheJson) {
  const std::string dir = ::testing::TempDir() + "/summary_plot_test_" + std::to_string(::getpid());
  ASSERT_TRUE(ev::WriteSuiteReport(dir, Report(10, 7)).ok());
  for (const char* f : {"summary.json", "trials.jsonl", "summary.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  EXPECT_FALSE(cv::imread(dir + "/summary.png").empty());
  std::filesystem::remove_all(dir);
}
