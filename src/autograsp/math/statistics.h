#pragma once
/// Summary statistics used by eval reports.
#include <utility>
#include <vector>

namespace autograsp {

/// Mean, median, 95th percentile (linear interpolation) and max of a sample.
struct SampleSummary {
  double mean = 0, median = 0, p95 = 0, max = 0, stddev = 0;
  int n = 0;
};

/// Summarizes `values`; an empty sample gives n = 0 and zeros.
SampleSummary Summarize(std::vector<double> values);
/// Quantile q in [0, 1] with linear interpolation between order statistics.
double Quantile(std::vector<double> values, double q);
/// Wilson score interval at 95 % for `successes` out of `trials`.
std::pair<double, double> Wilson95(int successes, int trials);

}  // namespace autograsp
