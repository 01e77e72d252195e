// autograsp view DIR: where the replay pages of a recording are, as file://
// URLs to open in a browser (they work offline).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/command_options.h"
#include "apps/commands.h"

namespace autograsp::apps {

Command AddViewCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  Command command;
  command.app = app.add_subcommand(
      "view",
      "print the file:// URL of a recorded trial's replay page (DIR/replay.html), or of "
      "every trial's in an eval recording (DIR/trial_<i>/replay.html)");
  command.app->add_option("dir", *dir, "a --record directory")->required();
  command.run = [dir](const std::string&) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(*dir, ec)) {
      return Fail(NotFound(*dir + ": not a directory"));
    }
    std::vector<fs::path> pages;
    if (fs::exists(fs::path(*dir) / "replay.html")) pages.push_back(fs::path(*dir) / "replay.html");
    for (const auto& entry : fs::directory_iterator(*dir, ec)) {
      const fs::path page = entry.path() / "replay.html";
      if (entry.is_directory() && fs::exists(page)) pages.push_back(page);
    }
    if (pages.empty()) {
      return Fail(NotFound(*dir + ": no replay.html here or in its trial folders (record with "
                                  "run --record DIR, or eval --record DIR)"));
    }
    std::sort(pages.begin(), pages.end());
    for (const fs::path& p : pages) {
      std::printf("file://%s\n", fs::absolute(p).lexically_normal().c_str());
    }
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
