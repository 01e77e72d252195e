#include "autograsp/task/ports.h"

#include <cmath>
#include <cstdlib>

namespace autograsp::task {

std::string PortReader::Where() const {
  std::string w = source_ + ":" + std::to_string(node_.line) + ": <" + node_.tag;
  if (node_.name != node_.tag) w += " name=\"" + node_.name + "\"";
  return w + ">: ";
}

Result<double> PortReader::Number(const std::string& port, double fallback, double lo,
                                  double hi) {
  used_.insert(port);
  auto it = node_.attributes.find(port);
  if (it == node_.attributes.end()) return fallback;
  const std::string& text = it->second;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
    return InvalidInput(Where() + "port '" + port + "' must be a finite number, got \"" + text +
                        "\"");
  }
  if (v < lo || v > hi) {
    return InvalidInput(Where() + "port '" + port + "' = " + text + " is outside [" +
                        std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

std::string PortReader::String(const std::string& port, const std::string& fallback) {
  used_.insert(port);
  auto it = node_.attributes.find(port);
  return it == node_.attributes.end() ? fallback : it->second;
}

Result<std::string> PortReader::RequiredString(const std::string& port, const std::string& what) {
  used_.insert(port);
  auto it = node_.attributes.find(port);
  if (it == node_.attributes.end() || it->second.empty()) {
    return InvalidInput(Where() + "port '" + port + "' is required: " + what);
  }
  return it->second;
}

Status PortReader::CheckAllUsed() const {
  for (const auto& [key, value] : node_.attributes) {
    if (!used_.count(key)) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      return InvalidInput(Where() + "unknown port '" + key + "' (known: " + known + ")");
    }
  }
  return Status::Ok();
}

}  // namespace autograsp::task
