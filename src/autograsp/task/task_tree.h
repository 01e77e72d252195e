#pragma once
/// The task XML dialect: a subset of BehaviorTree.CPP v4 (BTCPP_format="4").
///
///   <root BTCPP_format="4" main_tree_to_execute="PickPlace">
///     <BehaviorTree ID="PickPlace">
///       <Sequence> <Perceive timeout_s="2"/> <Fallback> ... </Fallback> </Sequence>
///     </BehaviorTree>
///   </root>
///
/// Control nodes (one or more children): Sequence, SequenceWithMemory,
/// ReactiveSequence, Fallback, ReactiveFallback, Parallel. Decorators (exactly
/// one child): Inverter, ForceSuccess, ForceFailure, Repeat,
/// RetryUntilSuccessful, Timeout. <SubTree ID="X" .../> (no children) runs the
/// <BehaviorTree ID="X"> of the same file. Every other element is an action
/// (no children). Attributes are ports, typed and checked when the tree is
/// built (see bt_builder.h and docs/behavior_tree.md). A parse error names
/// the file, the line and the problem.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::task {

/// One node of the parsed tree.
struct TaskNode {
  enum class Kind { kControl, kDecorator, kSubTree, kAction };
  Kind kind = Kind::kAction;
  std::string tag;                                ///< element name, e.g. "Perceive"
  std::string name;                               ///< the `name` attribute, or the tag
  std::map<std::string, std::string> attributes;  ///< ports (without `name`)
  int line = 0;                                   ///< line in the source file
  std::vector<TaskNode> children;
};

/// The kind of an element by its tag (control and decorator tags are fixed).
TaskNode::Kind KindOfTag(const std::string& tag);

/// A parsed task file.
struct TaskTree {
  std::string source;   ///< file path (or a label for in-memory text)
  std::string tree_id;  ///< the BehaviorTree ID that runs (main_tree_to_execute)
  TaskNode root;        ///< the root node of that tree
  /// Root node of every <BehaviorTree> in the file by ID (the main one too).
  std::map<std::string, TaskNode> trees;
};

/// Parses a task file. Errors (kInvalidInput) read "FILE:LINE: problem".
Result<TaskTree> ParseTaskFile(const std::string& path);
/// Parses task XML from memory; `source` labels it in error messages.
Result<TaskTree> ParseTaskString(const std::string& xml, const std::string& source);

}  // namespace autograsp::task
