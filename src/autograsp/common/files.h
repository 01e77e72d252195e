#pragma once
/// Paths and files for the tools that write results (eval, scenes, the
/// command line): relative paths against a root, directories, atomic writes.
#include <string>

#include "autograsp/common/status.h"

namespace autograsp {

/// `path` if absolute (or empty), else `root`/`path`.
std::string ResolvePath(const std::string& root, const std::string& path);
/// Creates `dir` and its parents (nothing if they exist). Errors:
/// InvalidInput "<dir>: cannot create <what>: <reason>".
Status CreateDirectories(const std::string& dir, const std::string& what = "directory");
/// Writes `text` to `path` atomically (temp file + rename).
Status WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace autograsp
