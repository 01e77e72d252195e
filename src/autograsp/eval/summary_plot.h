#pragma once
/// summary.png: a suite report at a glance, next to summary.json (every eval
/// writes it through WriteSuiteReport). Top to bottom: the success rate as a
/// bar with its Wilson 95 % interval; histograms of up to four metrics (those
/// in mm, deg, px, s or ms first, then by name; each over every trial's
/// samples); the stages' median timings as bars, p95 beside them.
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"

namespace autograsp::eval {

/// Where the success bar is drawn (for tests): its left end, length and the
/// middle row of the bar, px.
struct SummaryPlotLayout {
  static constexpr int kWidth = 800;
  static constexpr int kBarX0 = 40, kBarLength = 720, kBarMidRow = 70;
};

/// The PNG bytes of the report's picture. Errors: Internal if encoding fails.
Result<std::string> SummaryPng(const SuiteReport& report);

}  // namespace autograsp::eval
