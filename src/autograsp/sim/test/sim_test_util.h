#pragma once
/// Helpers shared by the sim tests.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace autograsp::sim::testing {

/// A scratch directory under the system's temp directory, unique per process
/// and instance, removed at the end of its scope.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("autograsp_sim_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

}  // namespace autograsp::sim::testing
