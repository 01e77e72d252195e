#pragma once
/// Value types of behavior-tree ports and blackboard entries: the name a type
/// shows in error messages, and the conversion from a port's literal XML text
/// to its declared type (BehaviorTree.CPP's convertFromString).
///
/// double, int, bool and std::string convert from text. Other C++ types (a
/// pose, a grasp plan) can be stored on the blackboard and passed between
/// nodes through `{key}` references; to also accept them as literals,
/// specialize StringConversion<T> with kSupported = true and a Parse().
#include <string>
#include <typeinfo>

#include "autograsp/common/status.h"

namespace autograsp::task {

/// Readable name of T for messages ("double", or the demangled C++ name).
std::string DemangledTypeName(const std::type_info& type);

template <typename T>
std::string TypeName() {
  return DemangledTypeName(typeid(T));
}
template <>
inline std::string TypeName<std::string>() {
  return "string";
}

/// Conversion from a port's text. The primary template converts nothing.
template <typename T>
struct StringConversion {
  static constexpr bool kSupported = false;
};

/// Errors of the Parse functions read "cannot convert 'TEXT' to TYPE" (the
/// caller prefixes file, line, node and port).
template <>
struct StringConversion<double> {
  static constexpr bool kSupported = true;
  /// A finite decimal number.
  static Result<double> Parse(const std::string& text);
};
template <>
struct StringConversion<int> {
  static constexpr bool kSupported = true;
  /// A base-10 integer within the range of int.
  static Result<int> Parse(const std::string& text);
};
template <>
struct StringConversion<bool> {
  static constexpr bool kSupported = true;
  /// "true"/"false" (any case) or "1"/"0".
  static Result<bool> Parse(const std::string& text);
};
template <>
struct StringConversion<std::string> {
  static constexpr bool kSupported = true;
  static Result<std::string> Parse(const std::string& text) { return text; }
};

/// True for "{key}" (a blackboard reference); sets `key` to the name inside.
bool IsBlackboardReference(const std::string& text, std::string* key = nullptr);

}  // namespace autograsp::task
