#pragma once
/// SimWorld: the MuJoCo world of a scene (robot, table, items, cameras) behind
/// robot::Robot. Physics and rendering are headless (OSMesa). MuJoCo stays out
/// of this header (pimpl). Only sim/, eval/ and apps/ use this class; the
/// autonomy stack sees it only as a robot::Robot.
///
/// Devices, from the scene's robot package (robot/robot_package.h):
/// - arm(chain) for every chain: the manipulator chain under joint torques,
///   every other chain (a second arm, a neck) under its position servos, held
///   at home_q until commanded; encoders stream (SimOptions::streams.encoders).
/// - hand(name): the manipulator's hand: a parallel jaw (two finger motors,
///   force) or a multi-finger hand (a motor per finger or one tendon motor
///   for all, coupled joints, breakaway, strain gauges; docs/hardware.md).
/// - ft_sensor(name): the wrench the sensor's body receives from its parent,
///   in the sensor's site frame (MuJoCo's force/torque sensor quantity).
/// - tactile(name): contact normal forces on the pad's link binned into its
///   cells, as pressure.
/// - camera(name): the package's cameras, then the scene's world cameras.
/// Streamed samples are measured at the end of every Advance() (and once at
/// creation) and delivered with the configured lag and losses.
///
/// Frames: world W = robot base B (identity X_WB for the scenes we ship); the
/// gripper frame G is the package's tool frame; camera frames C are OpenCV
/// optical frames (z forward, x right, y down). Units: SI, radians.
#include <memory>
#include <string>
#include <vector>

#include "autograsp/math/pose.h"
#include "autograsp/robot/robot_interface.h"
#include "autograsp/sim/ground_truth.h"
#include "autograsp/sim/placement.h"
#include "autograsp/sim/scene_config.h"
#include "autograsp/sim/sim_options.h"
#include "autograsp/sim/trial_replay.h"

namespace autograsp::sim {

/// Wall-clock cost of Capture() calls so far: per frame, render + read-back +
/// row flip, depth conversion and noise; the one-time renderer set-up apart.
struct RenderStats {
  int frames = 0;
  double setup_ms = 0;  ///< first Capture(): OSMesa + MuJoCo contexts and a warm-up draw, ms
  double last_ms = 0;   ///< last frame, ms
  double mean_ms = 0;   ///< mean over all frames, ms
};

class SimWorld final : public robot::Robot {
 public:
  /// Loads the scene JSON, its robot package and its MJCF, places the items from
  /// options.seed (same seed, same scene), puts the manipulator chain at its
  /// home_q with the hand open at home_opening_m, sets the other chains' servos
  /// to hold their home_q (with gravity feed-forward, so they rest exactly
  /// there), and lets the items settle for settle_s with the arms held in place.
  /// The clock then starts at 0 and the manipulator is limp: with no torque
  /// command it falls under gravity.
  /// Errors: kInvalidInput for bad options, a malformed scene file or robot
  /// package, a device the sim cannot drive, or a name or geometry the MJCF
  /// lacks (message names file and field); kNotFound for a missing file;
  /// kInternal if physics diverges while settling.
  static Result<std::unique_ptr<SimWorld>> Create(const SimOptions& options);
  ~SimWorld() override;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // ---- robot::Robot ----------------------------------------------------------

  /// SimOptions::control_period_s, s.
  double control_period_s() const override;
  /// Sim clock, s since Create() finished settling.
  double time_s() const override;
  /// Steps physics for control_period_s, updating the contact flags every
  /// step, then samples the streamed sensors. kInternal if the physics
  /// diverged (MuJoCo's bad qpos/qvel/qacc warnings, or a full
  /// contact/constraint buffer); once diverged, every later call fails.
  Status Advance() override;
  const robot::DeviceNames& devices() const override;
  robot::ArmDriver& arm(const std::string& chain) override;
  robot::HandDriver& hand(const std::string& hand) override;
  robot::ForceTorqueDriver& ft_sensor(const std::string& sensor) override;
  robot::TactileDriver& tactile(const std::string& pad) override;
  /// Frames: RGB (and depth along the optical axis, m; 0 where nothing is
  /// within the far plane), rows top-down, stamp = time_s(), with the
  /// configured pixel noise; lost with SimOptions::frame_drop_probability.
  /// kSensorFailure if the renderer cannot be set up (it is created on first
  /// use) or fails.
  robot::CameraDriver& camera(const std::string& camera) override;

  /// The manipulator chain's driver and its hand's (the package's
  /// manipulator), for callers that need no names.
  robot::ArmDriver& manipulator_arm();
  robot::HandDriver& manipulator_hand();

  // ---- Calibration support (what a person does with a printed board) ----------

  /// Moves the chessboard so that its board frame (see ChessboardSpec) is X_W_board
  /// in W; takes effect for the next Capture(). To lay it on the table, face down
  /// axis z into the table and keep the origin >= 1 mm above the top (the board
  /// does not collide with anything).
  void SetChessboardPose(const Pose& X_W_board);
  /// Moves the chessboard out of every camera's view.
  void HideChessboard();
  /// Inner-corner layout and square size of the board.
  const ChessboardSpec& chessboard_spec() const;
  /// Clears the table for a calibration view: the object, the obstacle and the
  /// pad go to the floor behind the robot, out of every camera's view, at rest.
  /// The world's pick-and-place trial is void afterwards (use a world made for
  /// calibration).
  void ClearTable();

  // ---- Ground truth: EVAL ONLY (never hand these to the autonomy stack) -------

  /// Poses, sizes, contact flags and board pose now. EVAL ONLY.
  GroundTruth ReadGroundTruth() const;
  /// True extrinsics and intrinsics of `camera` now. Unknown camera: throws
  /// UsageError. EVAL ONLY.
  CameraTruth ReadCameraTruth(const std::string& camera) const;
  /// The robot instance's errors (camera mounts, encoder offsets, the object's
  /// mass and friction). EVAL ONLY.
  const InstanceTruth& ReadInstanceTruth() const;
  /// The item placements sampled from the seed. EVAL ONLY.
  const std::vector<PlanarPose>& placements() const;
  /// The whole draw: each object's place and size (drawn or its geom's), and
  /// the draws the scene generator rejected, by reason. EVAL ONLY.
  const SceneDraw& scene_draw() const;
  /// The scene description this world was built from.
  const SceneConfig& scene() const;
  /// Starts keeping the world's state for a replay (sim/trial_replay.h): now,
  /// then at every Advance() that reaches the next multiple of 1/rate_hz s
  /// after now (so at most one control period late, never drifting). A
  /// second call starts over. Throws UsageError for a rate outside (0, 1000] Hz.
  void StartReplay(double rate_hz = 30);
  /// The replay kept so far, with a copy of the model as it is now; nullptr
  /// if StartReplay() was never called. EVAL ONLY.
  std::unique_ptr<TrialReplay> TakeReplay() const;
  /// Render timings so far (diagnostics).
  RenderStats render_stats() const;

  /// The world's state (sim_world_internal.h; its definition is private to sim/).
  struct Impl;

 private:
  explicit SimWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace autograsp::sim
