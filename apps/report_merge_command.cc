// autograsp report merge: joins the reports of an eval's shards (--shard I/N,
// e.g. the tasks of a Slurm job array) into the report of the unsharded run.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/eval/report_merge.h"

namespace autograsp::apps {

Command AddReportMergeCommand(CLI::App& report) {
  struct Settings {
    std::string out;
    std::vector<std::string> shards;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = report.add_subcommand(
      "merge",
      "join the reports of an eval's shards (--shard I/N) into one summary.json and "
      "trials.jsonl, equal to the unsharded run's apart from wall-clock times");
  CLI::App* cmd = command.app;
  cmd->add_option("--out", s->out, "output directory of the merged report")->required();
  cmd->add_option("shards", s->shards, "the shards' output directories, one per shard")->required();
  command.run = [s](const std::string&) {
    std::vector<eval::SuiteReport> reports;
    for (const std::string& dir : s->shards) {
      Result<eval::SuiteReport> r = eval::ReadSuiteReport(dir);
      if (!r.ok()) return Fail(r.status());
      reports.push_back(std::move(r).value());
    }
    Result<eval::SuiteReport> merged = eval::MergeShardReports(reports, s->shards);
    if (!merged.ok()) return Fail(merged.status());
    const int failed =
        static_cast<int>(merged->trials.size()) - eval::CountSuccesses(merged->trials);
    const std::string suite = merged->suite;
    const size_t trials = merged->trials.size();
    if (const Status w = eval::FinishMergedReport(std::move(merged).value(), s->out); !w.ok()) {
      return Fail(w);
    }
    std::printf(
        "merged %zu shards of %s: %zu trials, %d failed; wrote %s/summary.json, summary.png and "
        "%s/trials.jsonl\n",
        s->shards.size(), suite.c_str(), trials, failed, s->out.c_str(), s->out.c_str());
    return failed == 0 ? 0 : 3;
  };
  return command;
}

}  // namespace autograsp::apps
