#pragma once
/// Where a person shows a calibration chessboard to a pair of cameras: in
/// front of both, at a random distance, tilt and roll, with all its corners in
/// both images (the person watches the cameras' screens). EVAL SIDE: the
/// cameras' true poses choose the views; the stack sees only the images.
#include "autograsp/common/rng.h"
#include "autograsp/math/pose.h"
#include "autograsp/sim/ground_truth.h"

namespace autograsp::sim::scenarios {

/// The ranges of the board poses shown. The viewpoint V lies midway between
/// the two cameras and looks along their mean optical axis (x along camera
/// 1's x); the board centre is at (offset_x, offset_y, distance) in V.
struct BoardViewRanges {
  double min_distance_m = 0.45, max_distance_m = 0.85;  ///< board centre along V's z, m
  double max_offset_x_m = 0.12, max_offset_y_m = 0.08;  ///< board centre off V's axis, m
  double max_tilt_rad = 0.45;  ///< board rotation about its x and y axes, rad
  double max_roll_rad = 0.3;   ///< board rotation in its plane, rad
  double margin_px = 25;       ///< the outer inner corners this far inside each image, px
  /// The outer inner corners this high in W at least, m (a table below).
  double min_height_m = -1e9;
};

/// True if the outer inner corners of a board spanning span_B (board frame,
/// z = 0) project inside `cam`'s image with margin_px to spare.
bool BoardInView(const sim::CameraTruth& cam, const Pose& X_W_board, const Vec3& span_B,
                 double margin_px);

/// The pose X_W_board of one view drawn from `rng` within `ranges`, with the
/// board in both cameras' images and above min_height_m; after 200 draws
/// that all miss, the last draw. span_B: the outer inner corner (cols - 1,
/// rows - 1) * square in the board frame, m.
Pose SampleBoardView(const sim::CameraTruth& cam1, const sim::CameraTruth& cam2,
                     const Vec3& span_B, const BoardViewRanges& ranges, Rng* rng);

}  // namespace autograsp::sim::scenarios
