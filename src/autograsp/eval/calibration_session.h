#pragma once
/// The stereo calibration session of paper 002 (Sec. 3.2), played in the sim:
/// a person holds a chessboard in front of the two stereo cameras in many
/// poses, then lays it flat on the cleared table. The sim moves the board; the
/// stack's perception sees only the images (perception::CalibrateStereo,
/// AddTableFrame). Ground truth is read only to report how good the result is.
#include <cstdint>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/task/camera_mount_calibration.h"

namespace autograsp::sim {
class SimWorld;
}

namespace autograsp::eval {

struct CalibrationSessionOptions {
  /// The stereo pair; empty: the cameras of the scene's robot package with the
  /// roles "stereo_reference" and "stereo_second".
  std::string camera1;
  std::string camera2;
  int num_views = 24;              ///< board poses shown to both cameras
  double min_distance_m = 0.45;    ///< board centre distance from the cameras, m
  double max_distance_m = 0.85;
  double max_tilt_rad = 0.45;      ///< board tilt about its x and y axes, rad
  double max_roll_rad = 0.3;       ///< board rotation in its plane, rad
  uint64_t seed = 1;               ///< board poses
  /// After the stereo views, with the board on the table: the robot
  /// calibrates its camera mounts itself (task::CalibrateCameraMounts), and
  /// the mounts go into the calibration.
  bool calibrate_mounts = true;
  task::CameraMountCalibrationOptions mounts;
  std::string root_dir = DataRoot();  ///< resolves the robot stack's data files
  Status Check() const;
};

/// How far a calibrated mount is from the camera's true mount (EVAL ONLY truth).
struct MountError {
  std::string camera;
  double position_mm = 0;   ///< |p_est - p_true| of the optical centre, mm
  double rotation_deg = 0;  ///< angle between the estimated and true optical frames, deg
};

/// What the session produced and how it compares with the truth.
struct CalibrationSessionResult {
  perception::StereoCalibration calibration;
  double baseline_true_m = 0;      ///< |p_C1 - p_C2| from the sim's camera poses, m
  double baseline_estimated_m = 0; ///< |t_21| of the calibration, m
  double baseline_error_mm = 0;    ///< |estimated - true|, mm
  double fx_error_px = 0;          ///< camera 1 fx error, px
  double table_height_error_mm = 0;  ///< height of the estimated table origin above the true table top, mm
  /// Per calibrated mount: the fixed camera's pose in B and the hand camera's
  /// pose in G against the truth (empty without calibrate_mounts).
  std::vector<MountError> mount_errors;
  std::vector<std::string> events;  ///< the mount calibration's skipped views
};

/// Runs the session in `world` (its table is cleared for the table view and
/// the board hidden at the end; use a world made for calibration).
Result<CalibrationSessionResult> RunCalibrationSession(sim::SimWorld& world,
                                                       const CalibrationSessionOptions& options);

}  // namespace autograsp::eval
