#pragma once
/// Splitting an eval suite's trials over processes (`--shard I/N`), e.g. the
/// tasks of a Slurm job array: shard I of N runs the trials whose index t has
/// t mod N == I (interleaved, so that slow and fast trials spread evenly), and
/// the union of the N shards is exactly the unsharded run. Every trial keeps
/// the seed it has in the unsharded run; `autograsp report merge` joins the
/// shards' reports (report_merge.h).
#include <string>

#include "autograsp/common/status.h"

namespace autograsp::eval {

/// One shard of a suite: index in [0, count). The default {0, 1} is the whole suite.
struct Shard {
  int index = 0;
  int count = 1;
  /// True if trial `trial` (0-based, in the unsharded numbering) is this shard's.
  bool Contains(int trial) const { return trial % count == index; }
  bool whole() const { return count == 1; }
  /// How many of trials [0, total) are this shard's.
  int Size(int total) const { return total > index ? (total - index + count - 1) / count : 0; }
  /// InvalidInput naming `what` unless 1 <= count <= 100000 and 0 <= index < count.
  Status Check(const std::string& what = "shard") const;
};

/// Parses "I/N" (decimal, 0 <= I < N <= 100000), e.g. "0/4". Errors:
/// InvalidInput naming `what` and the text.
Result<Shard> ParseShard(const std::string& text, const std::string& what = "--shard");

}  // namespace autograsp::eval
