#pragma once
// The `autograsp` subcommands that live in their own files. Each Add*Command
// registers its subcommand and its options on `app`; after parsing, main runs
// the one that was given.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace autograsp::apps {

/// A registered subcommand.
struct Command {
  CLI::App* app = nullptr;  ///< true (operator bool) once parsed
  /// Runs it; `root` is the project directory (models/, tasks/, data/).
  /// Returns the process exit status.
  std::function<int(const std::string& root)> run;
};

/// `autograsp robots [--dir DIR]`: lists the robot packages with their chains,
/// hands and sensors; exit status 1 if a package does not load.
Command AddRobotsCommand(CLI::App& app);

/// `autograsp calibrate stereo-head [--seed S] [--views N] [--out FILE]`: the
/// mug scenes' camera head calibrated from rendered chessboards.
Command AddCalibrateStereoHeadCommand(CLI::App& calibrate);

}  // namespace autograsp::apps
