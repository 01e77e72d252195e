#include "autograsp/eval/summary_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "autograsp/eval/plot_internal.h"
#include "autograsp/math/statistics.h"

namespace autograsp::eval {
namespace {

using L = SummaryPlotLayout;
const cv::Scalar kBlack(0, 0, 0), kGrey(225, 225, 225), kGreen(60, 170, 60), kBlue(200, 80, 0),
    kRed(40, 40, 210);

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The pooled samples without the non-finite ones.
MetricSamples Finite(MetricSamples pooled) {
  for (auto& [name, v] : pooled) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
  }
  return pooled;
}

// The metrics to draw: at least two samples, not all equal; physical units first.
std::vector<std::string> ChooseMetrics(const SuiteReport& r, const MetricSamples& pooled) {
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [name, v] : pooled) {
    if (v.size() < 2 ||
        *std::min_element(v.begin(), v.end()) == *std::max_element(v.begin(), v.end())) {
      continue;
    }
    const auto unit = r.metric_units.find(name);
    const std::string u = unit == r.metric_units.end() ? "" : unit->second;
    const bool physical = u == "mm" || u == "deg" || u == "px" || u == "s" || u == "ms";
    const auto ends_with = [&](const char* tail) {
      const std::string t = tail;
      return name.size() >= t.size() && name.compare(name.size() - t.size(), t.size(), t) == 0;
    };
    // The task's own errors first (position, then other _error_ metrics).
    const int rank = name.rfind("position_error", 0) == 0                  ? 0
                     : (ends_with("_error_mm") || ends_with("_error_deg")) ? 1
                     : physical                                            ? 2
                                                                           : 3;
    ranked.push_back({rank, name});
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (size_t k = 0; k < ranked.size() && k < 4; ++k) out.push_back(ranked[k].second);
  return out;
}

void Histogram(cv::Mat* img, const cv::Rect& box, const std::string& title,
               const std::string& stats, const std::vector<double>& v) {
  constexpr int kBins = 20;
  const double lo = *std::min_element(v.begin(), v.end());
  const double hi = *std::max_element(v.begin(), v.end());
  std::vector<int> counts(kBins, 0);
  for (double x : v) {
    const int b = std::min(kBins - 1, static_cast<int>((x - lo) / (hi - lo) * kBins));
    ++counts[b];
  }
  const int peak = *std::max_element(counts.begin(), counts.end());
  cv::rectangle(*img, box, kBlack);
  const double bw = static_cast<double>(box.width) / kBins;
  for (int b = 0; b < kBins; ++b) {
    const int h =
        static_cast<int>(std::lround(static_cast<double>(counts[b]) / peak * (box.height - 4)));
    if (h == 0) continue;
    cv::rectangle(*img, cv::Point(box.x + static_cast<int>(b * bw) + 1, box.y + box.height - h),
                  cv::Point(box.x + static_cast<int>((b + 1) * bw) - 1, box.y + box.height - 1),
                  kBlue, cv::FILLED);
  }
  internal::PutLabel(img, title, cv::Point(box.x, box.y - 6), 0.42);
  internal::PutLabel(img, stats,
                     cv::Point(box.x + box.width / 2 - 4 * static_cast<int>(stats.size()),
                               box.y + box.height + 14),
                     0.38);
  internal::PutLabel(img, Fmt("%.4g", lo), cv::Point(box.x, box.y + box.height + 14), 0.38);
  const std::string right = Fmt("%.4g", hi);
  internal::PutLabel(
      img, right,
      cv::Point(box.x + box.width - 8 * static_cast<int>(right.size()), box.y + box.height + 14),
      0.38);
}

}  // namespace

Result<std::string> SummaryPng(const SuiteReport& r) {
  const MetricSamples metrics = Finite(PoolMetrics(r.trials));
  const MetricSamples timings = Finite(PoolTimings(r.trials));
  const std::vector<std::string> chosen = ChooseMetrics(r, metrics);
  // Stages by median time, longest first, at most 10.
  struct Stage {
    std::string name;
    SampleSummary time;
  };
  std::vector<Stage> stages;
  for (const auto& [name, v] : timings) {
    if (!v.empty()) stages.push_back({name, Summarize(v)});
  }
  std::stable_sort(stages.begin(), stages.end(),
                   [](const Stage& a, const Stage& b) { return a.time.median > b.time.median; });
  if (stages.size() > 10) stages.resize(10);

  const int hist_rows = (static_cast<int>(chosen.size()) + 1) / 2;
  const int hist_top = 150, hist_h = 150, hist_gap = 50;
  const int timing_top = hist_top + hist_rows * (hist_h + hist_gap) + 20;
  const int height = timing_top + 30 + 24 * static_cast<int>(stages.size()) + 10;
  cv::Mat img(height, L::kWidth, CV_8UC3, cv::Scalar(255, 255, 255));

  // Success rate and its interval.
  const int successes = CountSuccesses(r.trials);
  const int n = static_cast<int>(r.trials.size());
  const double rate = n > 0 ? static_cast<double>(successes) / n : 0;
  const auto [lo, hi] = Wilson95(successes, n);
  internal::PutLabel(&img,
                     r.suite + ", seed " + std::to_string(r.seed) + ": " +
                         std::to_string(successes) + " / " + std::to_string(n) +
                         " trials succeeded" + Fmt(" (%.3f;", rate) +
                         Fmt(" Wilson 95 %%: %.3f", lo) + Fmt("-%.3f)", hi),
                     cv::Point(L::kBarX0, 30), 0.55);
  const int bar_top = L::kBarMidRow - 12, bar_bottom = L::kBarMidRow + 12;
  const auto X = [](double f) {
    return L::kBarX0 + static_cast<int>(std::lround(f * L::kBarLength));
  };
  cv::rectangle(img, cv::Point(L::kBarX0, bar_top), cv::Point(X(1.0), bar_bottom), kGrey,
                cv::FILLED);
  if (rate > 0) {
    cv::rectangle(img, cv::Point(L::kBarX0, bar_top), cv::Point(X(rate) - 1, bar_bottom), kGreen,
                  cv::FILLED);
  }
  cv::line(img, cv::Point(X(lo), bar_bottom + 8), cv::Point(X(hi), bar_bottom + 8), kBlack, 2);
  for (double f : {lo, hi}) {
    cv::line(img, cv::Point(X(f), bar_bottom + 3), cv::Point(X(f), bar_bottom + 13), kBlack, 2);
  }
  internal::PutLabel(&img, "0", cv::Point(L::kBarX0 - 4, bar_bottom + 30), 0.4);
  internal::PutLabel(&img, "1", cv::Point(X(1.0) - 4, bar_bottom + 30), 0.4);

  // Metric histograms, two a row.
  for (size_t k = 0; k < chosen.size(); ++k) {
    const std::string& name = chosen[k];
    const std::vector<double>& v = metrics.at(name);
    const auto unit = r.metric_units.find(name);
    const SampleSummary s = Summarize(v);
    std::string title = name;
    if (unit != r.metric_units.end() && !unit->second.empty()) title += " (" + unit->second + ")";
    const std::string stats =
        Fmt("median %.3g", s.median) + Fmt(", p95 %.3g", s.p95) + ", n " + std::to_string(v.size());
    const int col = static_cast<int>(k % 2), row = static_cast<int>(k / 2);
    Histogram(&img,
              cv::Rect(L::kBarX0 + col * 380, hist_top + row * (hist_h + hist_gap), 340, hist_h),
              title, stats, v);
  }

  // Stage timings.
  internal::PutLabel(&img,
                     stages.empty() ? "no stage timings" : "stage timings, ms: median (bar), p95",
                     cv::Point(L::kBarX0, timing_top + 10), 0.45);
  const double longest = stages.empty() ? 1 : std::max(1e-9, stages.front().time.median);
  for (size_t k = 0; k < stages.size(); ++k) {
    const auto& [name, time] = stages[k];
    const double median = time.median;
    const int y = timing_top + 24 + 24 * static_cast<int>(k);
    const int len = static_cast<int>(std::lround(median / longest * 360));
    cv::rectangle(img, cv::Point(L::kBarX0 + 200, y),
                  cv::Point(L::kBarX0 + 200 + std::max(1, len), y + 16), kRed, cv::FILLED);
    internal::PutLabel(&img, name, cv::Point(L::kBarX0, y + 13), 0.4);
    internal::PutLabel(&img, Fmt("%.3g", median) + Fmt(" (p95 %.3g)", time.p95),
                       cv::Point(L::kBarX0 + 210 + std::max(1, len), y + 13), 0.4);
  }
  return internal::EncodePng(img, "summary.png");
}

}  // namespace autograsp::eval
