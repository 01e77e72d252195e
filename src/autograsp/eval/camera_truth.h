#pragma once
/// Ideal calibrations from simulated cameras, for perception experiments that
/// assume a perfect calibration (the mug detector's evals). Eval side only:
/// CameraTruth is ground truth.
#include "autograsp/perception/calibration.h"
#include "autograsp/perception/cns_global_search.h"
#include "autograsp/sim/ground_truth.h"

namespace autograsp::eval {

/// The pinhole intrinsics (no distortion) and image size of a simulated camera.
perception::CameraIntrinsics IntrinsicsFromTruth(const sim::CameraTruth& camera);

/// The rig of two simulated cameras: intrinsics and X_LR = X_WL^-1 X_WR.
perception::StereoRig RigFromTruth(const sim::CameraTruth& left, const sim::CameraTruth& right);

}  // namespace autograsp::eval
