#pragma once
// What `autograsp calibrate stereo` and `autograsp calibrate hand-eye` share:
// both run eval::CalibrateAndSave (pick_place_suite.h), hand-eye with the camera
// mounts as well.
#include <CLI/CLI.hpp>

#include "apps/commands.h"

namespace autograsp::apps {

/// Registers `calibrate <name>` with the options of both commands
/// (--seed, --views, --out, --noise, --robot, --scene, --instance-errors).
/// `calibrate_mounts`: after the stereo pair, the robot measures its camera
/// mounts and encoder zeros itself (eval::CalibrationSessionOptions).
Command AddCalibrationSessionCommand(CLI::App& calibrate, const std::string& name,
                                     const std::string& description, bool calibrate_mounts);

}  // namespace autograsp::apps
