#pragma once
/// Where the run-time data is found: the folder holding models/ (robot
/// packages, scenes, objects), tasks/ (behaviour trees) and data/
/// (calibrations, the orientation CNN's weights). Relative paths in the
/// options of eval/, sim/scenarios/ and the command line start there.
#include <string>

namespace autograsp {

/// The data root: the environment variable AUTOGRASP_DATA_DIR if it is set
/// and not empty; else the source tree this library was built from, if it
/// still holds models/robots; else the installed data folder
/// (<install prefix>/share/autograsp, as configured at build time). Checked
/// on every call (an environment lookup and one stat).
std::string DataRoot();

/// DataRoot's choice from its inputs: `env_value` (null or empty: unset),
/// the source tree `source_dir`, the installed `installed_dir`.
std::string ChooseDataRoot(const char* env_value, const std::string& source_dir,
                           const std::string& installed_dir);

/// The source tree compiled in ("" for a build without one).
std::string SourceDataRoot();
/// The installed data folder compiled in.
std::string InstalledDataRoot();

}  // namespace autograsp
