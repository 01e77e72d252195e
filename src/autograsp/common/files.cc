#include "autograsp/common/files.h"

#include <filesystem>
#include <fstream>

namespace autograsp {

std::string ResolvePath(const std::string& root, const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return root + "/" + p;
}

Status CreateDirectories(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return InvalidInput(dir + ": cannot create " + what + ": " + ec.message());
  return Status::Ok();
}

Status WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return InvalidInput(tmp + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) return Internal(tmp + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Internal(path + ": rename failed: " + ec.message());
  return Status::Ok();
}

}  // namespace autograsp
