#pragma once
/// `--record DIR`: the stereo pair with detections drawn (stereo_pair.png),
/// the hand camera's view (hand_camera.png), a plot of the planned and the
/// executed grasp-frame path (path.png: top and side views, metres in B), and
/// the trial's record with every action, what the robot believed and the
/// behavior tree's status changes (trial.json), and, when the trial kept a
/// replay, the simulated world as an animated glTF 2.0 scene (trial.glb), the
/// page that plays it (replay.html, eval/replay_page.h) and optionally a
/// video (trial.mp4).
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/eval/pick_place_trial.h"

namespace autograsp::eval {

/// The rate recorded trials keep their replay at (PickPlaceTrialOptions::
/// replay_rate_hz): the video's frame rate, Hz.
inline constexpr double kRecordReplayRateHz = 30;

struct RecordOptions {
  bool video = false;  ///< also trial.mp4 (needs the trial's replay)
  sim::ReplayVideoOptions video_options;
};

/// Writes the files; returns the list of paths written, one per line.
Result<std::string> RecordTrial(const std::string& dir, const PickPlaceTrialResult& result,
                                const RecordOptions& options = {});

}  // namespace autograsp::eval
