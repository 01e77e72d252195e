#pragma once
/// The blackboard behavior-tree nodes share values through (BehaviorTree.CPP
/// v4 semantics): typed entries by key, one blackboard per tree instance, and
/// per-SubTree scopes whose keys are remapped to the parent's.
///
/// A subtree's blackboard looks a key up in its own entries; a remapped key
/// (`<SubTree ID="X" target="{goal}"/>` maps the subtree's `target` to the
/// parent's `goal`) goes to the parent under the parent's name; with
/// auto-remapping (`_autoremap="true"`) every other key not starting with '_'
/// goes to the parent under the same name. "@key" always means the root
/// blackboard's `key`.
///
/// Entries are typed: an entry keeps the C++ type of the value first stored
/// in it. A string entry (a literal passed to a SubTree, or a value set as
/// text) converts on read to the type the reader asks for; any other
/// mismatch is an error.
#include <any>
#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/task/bt_types.h"

namespace autograsp::task {

class Blackboard {
 public:
  /// A value and its type.
  struct Entry {
    std::any value;
    std::type_index type = typeid(void);
    std::string type_name;  ///< for messages
  };

  /// A root blackboard (no parent) or a subtree scope under `parent`.
  static std::shared_ptr<Blackboard> Create(std::shared_ptr<Blackboard> parent = nullptr);

  /// The subtree's `internal_key` is the parent's `parent_key`.
  void AddRemapping(const std::string& internal_key, const std::string& parent_key);
  /// Keys neither local nor remapped (and not starting with '_') go to the parent.
  void EnableAutoRemapping(bool enabled) { auto_remap_ = enabled; }

  /// The entry `key` resolves to, or nullptr when none is set.
  const Entry* Find(const std::string& key) const;

  /// Stores `value` under `key` (in the blackboard the key resolves to).
  /// kInvalidInput when the entry already holds another type (other than
  /// string, which a typed value replaces).
  template <typename T>
  Status Set(const std::string& key, T value) {
    auto [owner, local] = Resolve(key);
    auto it = owner->entries_.find(local);
    if (it != owner->entries_.end() && it->second.type != typeid(T) &&
        it->second.type != typeid(std::string)) {
      return InvalidInput("blackboard entry '" + key + "' holds " + it->second.type_name +
                          ", cannot store " + TypeName<T>());
    }
    Entry e;
    e.value = std::move(value);
    e.type = typeid(T);
    e.type_name = TypeName<T>();
    owner->entries_[local] = std::move(e);
    return Status::Ok();
  }

  /// The value of `key` as T: the stored T, or a stored string converted to T.
  /// kNotFound when unset; kInvalidInput on a type mismatch or a bad
  /// conversion ("entry 'k' holds int, not double", "cannot convert ...").
  template <typename T>
  Result<T> Get(const std::string& key) const {
    const Entry* e = Find(key);
    if (!e) return NotFound("blackboard entry '" + key + "' is not set");
    if (e->type == typeid(T)) return std::any_cast<T>(e->value);
    if (e->type == typeid(std::string)) {
      if constexpr (StringConversion<T>::kSupported) {
        return StringConversion<T>::Parse(std::any_cast<const std::string&>(e->value));
      }
    }
    return InvalidInput("blackboard entry '" + key + "' holds " + e->type_name + ", not " +
                        TypeName<T>());
  }

  /// Keys stored in this scope (not the parent's), for tests and dumps.
  std::vector<std::string> LocalKeys() const;

 private:
  /// The blackboard a key lives in and its name there, following '@',
  /// remappings and auto-remapping.
  std::pair<Blackboard*, std::string> Resolve(const std::string& key);

  std::shared_ptr<Blackboard> parent_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::string> remapping_;  ///< internal key -> parent key
  bool auto_remap_ = false;
};

}  // namespace autograsp::task
