#pragma once
/// `--record DIR`: the stereo pair with detections drawn (stereo_pair.png),
/// the hand camera's view (hand_camera.png), a plot of the planned and the
/// executed grasp-frame path (path.png: top and side views, metres in B), and
/// the trial's record with every action (trial.json).
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/eval/pick_place_trial.h"

namespace autograsp::eval {

/// Writes the files; returns the list of paths written, one per line.
Result<std::string> RecordTrial(const std::string& dir, const PickPlaceTrialResult& result);

}  // namespace autograsp::eval
