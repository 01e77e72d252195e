#pragma once
/// Actions: the leaves of a task tree. Each runs its control primitives until
/// one of its end conditions holds (target reached, force limit, timeout) and
/// returns ok or a failure Status whose message is the failure reason.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/task/ports.h"

namespace autograsp::task {

class TaskContext;

class Action {
 public:
  virtual ~Action() = default;
  /// Runs to an end condition. Blocking: advances the robot as it goes.
  virtual Status Run(TaskContext& ctx) = 0;
  /// Called for every action of the tree before its first tick (the context
  /// initialized, nothing moved yet): a robot the action cannot work with
  /// (e.g. a package without the limits it needs) fails the task here, before
  /// it picks anything up, instead of midway.
  virtual Status CheckBeforeStart(const TaskContext& /*ctx*/) const { return Status::Ok(); }
};

/// Builds an action from its ports; reads every port it knows, so that the
/// registry can reject unknown ones.
using ActionFactory = std::function<Result<std::unique_ptr<Action>>(PortReader& ports)>;

/// Tag -> factory. Actions are chosen by name from the task XML.
class ActionRegistry {
 public:
  /// Registers a factory; a duplicate tag is a UsageError.
  void Register(const std::string& tag, ActionFactory factory);
  bool Has(const std::string& tag) const { return factories_.count(tag) > 0; }
  const ActionFactory* Find(const std::string& tag) const;
  /// Comma-separated known tags, for error messages.
  std::string KnownTags() const;

 private:
  std::map<std::string, ActionFactory> factories_;
};

}  // namespace autograsp::task
