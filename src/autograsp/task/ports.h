#pragma once
/// Typed access to an action's ports (its XML attributes), with errors that
/// name the file, line, action and port. Unknown ports are errors too.
#include <set>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {

class PortReader {
 public:
  PortReader(const TaskNode& node, std::string source) : node_(node), source_(std::move(source)) {}

  /// A number port; `fallback` when absent. Non-numeric, non-finite or
  /// outside [lo, hi] is an error.
  Result<double> Number(const std::string& port, double fallback, double lo, double hi);
  /// A string port; `fallback` when absent.
  std::string String(const std::string& port, const std::string& fallback);
  /// A string port the task file must give (e.g. the object a role names):
  /// an error naming the port and `what` it is when absent or empty.
  Result<std::string> RequiredString(const std::string& port, const std::string& what);
  /// Error if the node has a port that no accessor asked for (a typo).
  Status CheckAllUsed() const;
  /// "FILE:LINE: <Tag name=...>: "
  std::string Where() const;

 private:
  const TaskNode& node_;
  std::string source_;
  std::set<std::string> used_;
};

}  // namespace autograsp::task
