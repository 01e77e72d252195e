#pragma once
/// The one logging wrapper (spdlog behind it). Libraries return diagnostics
/// and do not log; apps and the task executor's progress lines use this.
#include <string>

namespace autograsp::log {

enum class Level { kDebug, kInfo, kWarn, kError };

/// Sets the minimum level printed (to stderr).
void SetLevel(Level level);
void Debug(const std::string& message);
void Info(const std::string& message);
void Warn(const std::string& message);
void Error(const std::string& message);

}  // namespace autograsp::log
