#include "autograsp/common/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace autograsp::log {
namespace {
spdlog::logger& Logger() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto l = spdlog::stderr_color_mt("autograsp");
    l->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    return l;
  }();
  return *logger;
}
}  // namespace

void SetLevel(Level level) {
  switch (level) {
    case Level::kDebug: Logger().set_level(spdlog::level::debug); break;
    case Level::kInfo: Logger().set_level(spdlog::level::info); break;
    case Level::kWarn: Logger().set_level(spdlog::level::warn); break;
    case Level::kError: Logger().set_level(spdlog::level::err); break;
  }
}
void Debug(const std::string& m) { Logger().debug(m); }
void Info(const std::string& m) { Logger().info(m); }
void Warn(const std::string& m) { Logger().warn(m); }
void Error(const std::string& m) { Logger().error(m); }

}  // namespace autograsp::log
