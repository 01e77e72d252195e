#include "autograsp/common/data_root.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

// Both set for this file only (common/CMakeLists.txt).
#ifndef AUTOGRASP_DATA_SOURCE_DIR
#define AUTOGRASP_DATA_SOURCE_DIR ""
#endif
#ifndef AUTOGRASP_DATA_INSTALL_DIR
#define AUTOGRASP_DATA_INSTALL_DIR "/usr/local/share/autograsp"
#endif

namespace autograsp {

std::string SourceDataRoot() { return AUTOGRASP_DATA_SOURCE_DIR; }

std::string InstalledDataRoot() { return AUTOGRASP_DATA_INSTALL_DIR; }

std::string ChooseDataRoot(const char* env_value, const std::string& source_dir,
                           const std::string& installed_dir) {
  if (env_value != nullptr && env_value[0] != '\0') return env_value;
  std::error_code ec;
  if (!source_dir.empty() &&
      std::filesystem::is_directory(std::filesystem::path(source_dir) / "models" / "robots", ec)) {
    return source_dir;
  }
  return installed_dir;
}

std::string DataRoot() {
  return ChooseDataRoot(std::getenv("AUTOGRASP_DATA_DIR"), SourceDataRoot(), InstalledDataRoot());
}

}  // namespace autograsp
