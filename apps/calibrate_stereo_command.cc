// autograsp calibrate stereo: chessboard stereo calibration of the robot's
// cameras and the table frame by PnP (eval::CalibrateAndSave).
#include "apps/calibration_session_command.h"
#include "apps/commands.h"

namespace autograsp::apps {

Command AddCalibrateStereoCommand(CLI::App& calibrate) {
  return AddCalibrationSessionCommand(calibrate, "stereo",
                                      "chessboard stereo calibration + table PnP",
                                      /*calibrate_mounts=*/false);
}

}  // namespace autograsp::apps
