#pragma once
/// eval nao-detect: the paper-000 mug detector on Nao's own head (paper 000
/// "Grab a Mug", Sec. III and V-A, on the nao_like package). Each trial is a
/// robot instance (the world's seed: camera mounts, encoders) standing at the
/// table of models/scenes/nao_mug_wide.json with the mug at a random place and
/// handle direction within the right arm's reach, the head at its home_q. The
/// robot's stack (perception::HeadMugDetector) gets the two images (lens blur,
/// pixel noise), the head pair's calibration (made by the robot itself per
/// trial with instance errors on, or a file) and the left camera's pose in B
/// from its own kinematics (torso and neck encoders, the description's
/// optical frame) and returns the mug in B. Frame 0 is the detection (global
/// search); then track_frames frames follow while the head turns by
/// track_yaw_step_rad a frame, tracked by the tracker. Truth is read only to
/// score: centre error in B (mm), handle angle error (deg, when the handle is
/// not hidden behind the body), whether the mug was in both images.
#include <cstdint>
#include <functional>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/head_calibration.h"
#include "autograsp/eval/report.h"
#include "autograsp/eval/shard.h"
#include "autograsp/perception/contour/head_mug_detector.h"
#include "autograsp/sim/sim_options.h"

namespace autograsp::eval {

/// Choices for RunNaoDetect.
struct NaoDetectOptions {
  uint64_t seed = 1;    ///< all random choices
  int trials = 20;      ///< robot instances and mug placements, in [1, 100000]
  std::string out_dir;  ///< summary.json, trials.jsonl, summary.png; empty: none written
  std::string root_dir = DataRoot();                      ///< relative paths start here
  std::string robot = "nao_like";                         ///< package models/robots/<robot>/
  std::string scene = "models/scenes/nao_mug_wide.json";  ///< robot, table, mug region
  std::string mesh = "models/objects/mug.obj";            ///< the detector's model
  std::string asymmetric_label = "handle";                ///< removed for the symmetric model
  /// The head pair's calibration file. Empty: with instance errors on, each
  /// trial's robot calibrates its own head first (head_calibration, the
  /// world's seed its instance); off, the package's calibrations.stereo.
  std::string calibration;
  RobotHeadCalibrationOptions head_calibration;  ///< its root_dir, robot, seed are replaced
  sim::InstanceErrorOptions instance_errors;     ///< on by default
  perception::HeadMugDetectorOptions detector;   ///< the detector under test
  double pixel_noise_sigma = 2;            ///< per channel, levels, [0, 50] (as eval mug-detect)
  double optics_blur_sigma_px = 0.8;       ///< lens blur, px, [0, 5] (as eval mug-detect)
  int track_frames = 5;                    ///< frames tracked after the detection frame, [0, 1000]
  double track_yaw_step_rad = 0.01;        ///< HeadYaw change per tracked frame, rad, |.| <= 0.1
  double frame_period_s = 0.1;             ///< sim time between frames, s, in [0.01, 2]
  double true_positive_distance_m = 0.02;  ///< a detection within this of the centre is true, m
  /// The handle counts as hidden (no handle error scored) when it points
  /// within this of straight away from the left camera (horizontally), deg, [0, 180].
  double handle_hidden_within_deg = 45;
  Shard shard;  ///< the trials of this process; each keeps its unsharded seed
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// Called after each trial.
using NaoDetectProgress = std::function<void(const TrialRecord&)>;

/// Runs the trials and, if out_dir is set, writes the report. A trial
/// succeeds if the mug is detected on frame 0 within true_positive_distance_m
/// of its centre. Errors: InvalidInput for bad options; those of the files
/// (calibration, mesh, scene) and of SimWorld.
Result<SuiteReport> RunNaoDetect(const NaoDetectOptions& options,
                                 const NaoDetectProgress& progress = {});

/// |a - b| wrapped to [0, pi], rad.
double AngleDistance(double a, double b);

}  // namespace autograsp::eval
