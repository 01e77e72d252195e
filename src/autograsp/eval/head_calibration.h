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
#include "autograsp/sim/scenarios/board_views.h"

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

}  // namespace autograsp::eval
