#pragma once
/// The stereo calibration of a camera head in a SceneRenderer world (the mug
/// evals' Nao-like head, models/scenes/mug_clutter.xml): before the table
/// work, the head looks level and a person holds the chessboard in front of
/// it in many poses; perception::CalibrateStereo sees only the rendered
/// images, with the evals' camera model (lens blur, pixel noise). The mug
/// evals take their stereo rig (intrinsics and X_LR) from the file this
/// writes, never from the renderer. Truth is read to choose the views and to
/// report how good the result is (EVAL SIDE).
#include <cstdint>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/sim/ground_truth.h"
#include "autograsp/sim/scenarios/board_views.h"
#include "autograsp/sim/sim_options.h"

namespace autograsp::sim {
class SimWorld;
}

namespace autograsp::eval {

struct HeadCalibrationOptions {
  std::string root_dir = DataRoot();  ///< relative paths start here
  /// MJCF with the two cameras on `head_body` (a body without joints whose
  /// parent is the world) and a free body "chessboard" (chessboard_free_body.xml).
  std::string scene = "models/scenes/mug_clutter.xml";
  std::string left_camera = "left", right_camera = "right";
  std::string head_body = "head";
  int num_views = 24;  ///< board poses shown, >= 8
  /// The board poses relative to the level-looking head (min_height_m: above
  /// the table top, z = 0 in the scene).
  sim::scenarios::BoardViewRanges views = [] {
    sim::scenarios::BoardViewRanges r;
    r.min_distance_m = 0.45;
    r.max_distance_m = 0.80;
    r.min_height_m = 0.02;
    return r;
  }();
  double pixel_noise_sigma = 2;       ///< as sim::scenarios::ClutterSceneOptions, levels, [0, 50]
  double optics_blur_sigma_px = 0.8;  ///< as sim::scenarios::ClutterSceneOptions, px, [0, 5]
  uint64_t seed = 1;                  ///< board poses and noise
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

struct HeadCalibrationResult {
  /// Intrinsics of each camera and X_LR (no table frame, no mounts). The
  /// detector's camera model is an ideal pinhole, so radial distortion is held
  /// at zero (StereoCalibrationOptions::zero_radial_dist): the renderer has none.
  perception::StereoCalibration calibration;
  double baseline_error_mm = 0;        ///< | |t_LR| estimated - true |, mm
  double translation_error_mm = 0;     ///< |t_LR estimated - true|, mm
  double rotation_error_deg = 0;       ///< angle of R_LR estimated^-1 R_LR true, deg
  double focal_error_px = 0;           ///< largest |fx - fx_true|, |fy - fy_true| of both, px
  double principal_point_error_px = 0; ///< largest |c - c_true| of both, px
};

/// The detector's stereo rig from the calibration file at `path` (relative
/// to root_dir unless absolute). Errors: those of LoadStereoCalibration
/// (naming the file) and StereoRigFromCalibration.
Result<perception::StereoRig> LoadHeadRig(const std::string& root_dir, const std::string& path);

/// Loads options.scene, turns the head level, shows the board, calibrates.
/// Errors: InvalidInput for bad options or a head looking straight up or
/// down; those of SceneRenderer (file, cameras, bodies) and CalibrateStereo
/// (NotFound if too few views show the board in both images).
Result<HeadCalibrationResult> CalibrateStereoHead(const HeadCalibrationOptions& options);

/// The result's errors: `calibration` against the true cameras `left`,
/// `right` (EVAL ONLY truth).
HeadCalibrationResult ScoreHeadCalibration(perception::StereoCalibration calibration,
                                           const sim::CameraTruth& left,
                                           const sim::CameraTruth& right);

/// The stereo calibration of a robot's own head pair (nao_like): in a
/// SimWorld of the robot's mug scene, the robot turns its neck to the named
/// pose in which the pair looks level (robot.json poses.<neck>.<neck_pose>),
/// the table is cleared, a person holds the scene's chessboard in front of the
/// head in num_views poses, and perception::CalibrateStereo estimates both
/// cameras' intrinsics and X_LR from the images alone (distortion held at
/// zero, the detector's pinhole model), with the evals' camera model (lens
/// blur, pixel noise) applied to every image. Each camera's mount error of
/// the robot instance (instance_errors) changes X_LR, which the calibration
/// measures. Truth is read to choose the views and to score (EVAL SIDE).
struct RobotHeadCalibrationOptions {
  std::string root_dir = DataRoot();  ///< relative paths start here
  std::string robot = "nao_like";     ///< package models/robots/<robot>/
  /// Scene JSON with the robot and a chessboard; empty: robot.json scenes.mug.
  std::string scene;
  /// The neck chain's named pose (robot.json poses) the views are taken in.
  std::string neck_pose = "calibration";
  double neck_move_s = 1.5;  ///< time to ramp the neck there and settle, s, in [0.1, 10]
  int num_views = 24;        ///< board poses shown, >= 8
  /// Board poses relative to the head in its calibration pose, at Nao's scale
  /// (a 9 x 6 board of 15 mm squares); min_height_m is replaced by the table
  /// top plus 0.03 m.
  sim::scenarios::BoardViewRanges views = [] {
    sim::scenarios::BoardViewRanges r;
    r.min_distance_m = 0.22;
    r.max_distance_m = 0.42;
    r.max_offset_x_m = 0.05;
    r.max_offset_y_m = 0.035;
    return r;
  }();
  double pixel_noise_sigma = 2;       ///< as sim::scenarios::ClutterSceneOptions, levels, [0, 50]
  double optics_blur_sigma_px = 0.8;  ///< as sim::scenarios::ClutterSceneOptions, px, [0, 5]
  uint64_t seed = 1;                  ///< the robot instance (world seed), board poses and noise
  sim::InstanceErrorOptions instance_errors;  ///< on by default
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// The scene of options: `scene` resolved, or the robot package's scenes.mug.
/// Errors: as robot::LoadRobotDescription; InvalidInput if the package has no
/// scenes.mug and no scene is given.
Result<std::string> RobotHeadScene(const RobotHeadCalibrationOptions& options);

/// The session in `world` (a world of the robot's scene made for calibration:
/// its table is cleared and the neck left in the calibration pose; options'
/// seed draws the board poses and the noise, the world's own seed is its
/// robot instance). Errors: InvalidInput for bad options or a robot without
/// a neck chain, stereo roles or the named neck pose; those of
/// CalibrateStereo (NotFound if too few views show the board in both images).
Result<HeadCalibrationResult> CalibrateRobotHead(sim::SimWorld& world,
                                                 const RobotHeadCalibrationOptions& options);

/// Creates the world of options (scene, seed, instance errors, no sim noise)
/// and runs the session in it. Errors: as SimWorld::Create and the above.
Result<HeadCalibrationResult> CalibrateRobotHead(const RobotHeadCalibrationOptions& options);

}  // namespace autograsp::eval
