#pragma once
/// Reading eval reports back and joining shards (`autograsp report merge`).
///
/// A shard's report (shard.h) holds its own trials and a "shard" block;
/// MergeShardReports checks that the shards belong to one run (same suite,
/// seed, shard count, parameters and suite constants, each index once, every
/// trial of the whole suite exactly once and in its own shard) and joins them
/// in trial order. FinishMergedReport then computes the suite-wide figures
/// again over all trials, with the same code the suite itself uses, and
/// writes the report: apart from wall-clock times ("timings_ms", "wall_time_s")
/// it equals the unsharded run's.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"

namespace autograsp::eval {

/// Reads DIR/summary.json (suite, seed, shard, parameters, suite metrics,
/// units) and DIR/trials.jsonl. Errors: NotFound for a missing file;
/// InvalidInput naming the file, line and field for a malformed one.
Result<SuiteReport> ReadSuiteReport(const std::string& dir);

/// Joins the shards (in any order; `names` name them in errors, one per
/// report). Errors: InvalidInput naming the shard and what does not match.
Result<SuiteReport> MergeShardReports(const std::vector<SuiteReport>& shards,
                                      const std::vector<std::string>& names);

/// Computes the suite-wide figures of a merged report again over its trials
/// (mug-detect's precision/recall curve, mug-convergence's grid) and writes
/// the suite's files to `dir` as the suite does. Errors: those of the writers;
/// InvalidInput if a parameter the suite needs is missing.
Status FinishMergedReport(SuiteReport report, const std::string& dir);

}  // namespace autograsp::eval
