#pragma once
// What the mug evals' subcommands (mug-convergence, mug-detect, mug-track) share.
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace autograsp::apps {

/// Help of their --calibration option.
inline constexpr const char* kHeadCalibrationHelp =
    "the head's stereo calibration (autograsp calibrate stereo-head)";

/// The mug scenes' robot instance is the head's mount: --instance-errors off
/// leaves it at its nominal pose.
inline void UseIdealHead(sim::scenarios::ClutterSceneOptions* scene) {
  scene->head_mount_position_sigma_m = 0;
  scene->head_mount_rotation_sigma_rad = 0;
}

}  // namespace autograsp::apps
