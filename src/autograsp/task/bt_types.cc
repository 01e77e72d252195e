#include "autograsp/task/bt_types.h"

#include <cxxabi.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace autograsp::task {
namespace {

Status CannotConvert(const std::string& text, const std::string& type) {
  return InvalidInput("cannot convert '" + text + "' to " + type);
}

}  // namespace

std::string DemangledTypeName(const std::type_info& type) {
  if (type == typeid(double)) return "double";
  if (type == typeid(int)) return "int";
  if (type == typeid(bool)) return "bool";
  if (type == typeid(std::string)) return "string";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

Result<double> StringConversion<double>::Parse(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
    return CannotConvert(text, "double");
  }
  return v;
}

Result<int> StringConversion<int>::Parse(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || v < INT_MIN ||
      v > INT_MAX) {
    return CannotConvert(text, "int");
  }
  return static_cast<int>(v);
}

Result<bool> StringConversion<bool>::Parse(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "true" || lower == "1") return true;
  if (lower == "false" || lower == "0") return false;
  return CannotConvert(text, "bool");
}

bool IsBlackboardReference(const std::string& text, std::string* key) {
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  if (key) *key = text.substr(1, text.size() - 2);
  return true;
}

}  // namespace autograsp::task
