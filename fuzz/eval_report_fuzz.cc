// The eval report reader (`autograsp report merge`): the input is a
// summary.json and a trials.jsonl separated by a NUL byte; whatever reads
// back is merged as a one-shard run and summarized as its suite does.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "autograsp/eval/mug_convergence.h"
#include "autograsp/eval/mug_detect.h"
#include "autograsp/eval/report_merge.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir =
      (std::filesystem::temp_directory_path() / ("autograsp_fuzz_report_" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(dir);
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t nul = text.find('\0');
  std::ofstream(dir + "/summary.json", std::ios::binary | std::ios::trunc) << text.substr(0, nul);
  std::ofstream(dir + "/trials.jsonl", std::ios::binary | std::ios::trunc)
      << (nul == std::string::npos ? std::string() : text.substr(nul + 1));
  auto report = autograsp::eval::ReadSuiteReport(dir);
  if (report.ok()) {
    (void)autograsp::eval::MergeShardReports({*report}, {dir});
    (void)autograsp::eval::SummaryJson(*report);
    // The suite-wide figures `report merge` computes again (without writing).
    if (report->suite == "mug-convergence") {
      (void)autograsp::eval::SummarizeMugConvergence(*report);
    } else if (report->suite == "mug-detect") {
      (void)autograsp::eval::SummarizeMugDetect(*report, 0.65, 0.02);
    }
  }
  return 0;
}
