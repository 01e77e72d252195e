// autograsp calibrate hand-eye: the stereo calibration, then the robot measures
// its camera mounts and encoder zeros itself (eval::CalibrateAndSave).
#include "apps/calibration_session_command.h"
#include "apps/commands.h"

namespace autograsp::apps {

Command AddCalibrateHandEyeCommand(CLI::App& calibrate) {
  return AddCalibrationSessionCommand(
      calibrate, "hand-eye",
      "stereo calibration, then the robot measures its camera mounts itself (hand camera over "
      "a board on the table, robot-world-hand-eye; the fixed camera from the same board)",
      /*calibrate_mounts=*/true);
}

}  // namespace autograsp::apps
