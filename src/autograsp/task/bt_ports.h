#pragma once
/// Declared ports of behavior-tree nodes (BehaviorTree.CPP's providedPorts):
/// name, direction, type and default. The builder rejects attributes that
/// name no declared port, literals that do not convert to the port's type, and
/// output ports given a literal instead of a `{key}`.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/task/bt_types.h"

namespace autograsp::task {

enum class PortDirection { kInput, kOutput, kInOut };

struct PortSpec {
  std::string name;
  PortDirection direction = PortDirection::kInput;
  std::string type_name;                    ///< TypeName<T>() of the declared type
  std::optional<std::string> default_text;  ///< used when the XML leaves the port out
  /// Converts a literal to the declared type, ok or the conversion error;
  /// empty when the type has no StringConversion (only `{key}` then).
  std::function<Status(const std::string&)> check_literal;
};

using PortList = std::vector<PortSpec>;

namespace internal {
template <typename T>
PortSpec MakePort(const std::string& name, PortDirection direction,
                  std::optional<std::string> default_text) {
  PortSpec p;
  p.name = name;
  p.direction = direction;
  p.type_name = TypeName<T>();
  p.default_text = std::move(default_text);
  if constexpr (StringConversion<T>::kSupported) {
    p.check_literal = [](const std::string& text) -> Status {
      Result<T> v = StringConversion<T>::Parse(text);
      return v.ok() ? Status::Ok() : v.status();
    };
  }
  return p;
}
}  // namespace internal

/// An input port of type T, required unless `default_text` is given.
template <typename T>
PortSpec InputPort(const std::string& name, std::optional<std::string> default_text = {}) {
  return internal::MakePort<T>(name, PortDirection::kInput, std::move(default_text));
}
/// An output port of type T; the XML must give it a `{key}`.
template <typename T>
PortSpec OutputPort(const std::string& name) {
  return internal::MakePort<T>(name, PortDirection::kOutput, std::nullopt);
}
/// A port read and written through the same `{key}`.
template <typename T>
PortSpec BidirectionalPort(const std::string& name) {
  return internal::MakePort<T>(name, PortDirection::kInOut, std::nullopt);
}

}  // namespace autograsp::task
