#pragma once
/// Private to sim/: the state behind SimWorld (MuJoCo model and data, resolved
/// ids, contact flags, renderer). Only sim_world*.cc include this.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/rng.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/offscreen_renderer_internal.h"
#include "autograsp/sim/sim_devices_internal.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/sim/trial_replay_internal.h"

namespace autograsp::sim {

/// Ids of one box item in the compiled model.
struct ItemIds {
  int body = -1;
  int geom = -1;
  int qpos_adr = -1;  ///< free joint's qpos address, or -1 (fixed / mocap)
  int qvel_adr = -1;  ///< free joint's qvel address, or -1
  int mocap = -1;     ///< mocap index, or -1
};

/// One chain of the robot package in the compiled model.
struct ChainIds {
  const robot::ChainDescription* description = nullptr;
  std::vector<int> qadr, dadr, act;  ///< base to tip
  Eigen::VectorXd
      encoder_offset;           ///< added to every reading, rad (the manipulator's instance error)
  std::vector<double> applied;  ///< actuator effort on each joint during the last step, N m
};

/// The parallel-jaw hand: two slide joints, positive opens.
struct JawIds {
  const robot::HandDescription* description = nullptr;
  std::array<int, 2> qadr{}, dadr{}, act{}, pad_geom{}, finger_body{};
  double gap0_m = 0;                      ///< pad gap with both finger joints at 0, m
  double home_m = 0;                      ///< each finger joint at start, m
  std::array<double, 2> applied_force{};  ///< N along each finger's opening axis, last step
};

/// One finger of a multi-finger hand. Its joints close in their positive
/// direction; the coupling of its later joints to the first is the model's
/// (mjEQ_JOINT equality constraints between the finger's joints, with the
/// finger's motor on a fixed tendon over them), and the sim emulates the
/// breakaway clutch by switching those constraints off (see
/// SimWorld::Impl::UpdateBreakaway).
struct FingerIds {
  const robot::FingerDescription* description = nullptr;
  std::vector<int> qadr, dadr, body;   ///< per joint, proximal first
  int act = -1;                        ///< the finger's motor
  std::vector<int> couplings;          ///< its joint equality constraints
  std::vector<double> nominal_offset;  ///< each constraint's polycoef a0 in the model, rad
  int strain_dof = -1;                 ///< dof of the strain-gauged joint, or -1
  bool broken_away = false;            ///< the clutch has slipped: couplings off
};

/// The manipulator's multi-finger hand.
struct MultiHandIds {
  const robot::HandDescription* description = nullptr;
  std::vector<FingerIds> fingers;
  int spread_qadr = -1, spread_dadr = -1, spread_act = -1;
  std::vector<std::string> actuator_names, joint_names;  ///< HandDriver order
  std::vector<int> actuators;                            ///< ids, actuator_names order
  std::vector<double> applied;                           ///< actuator_force per actuator, last step
};

/// A device at a site of the robot (an F/T sensor's frame, a tactile pad's):
/// its description, the site and the body carrying it.
template <class Description>
struct SiteDeviceIds {
  const Description* description = nullptr;
  int site = -1, body = -1;
};
using ForceTorqueIds = SiteDeviceIds<robot::ForceTorqueSensorDescription>;
using TactileIds = SiteDeviceIds<robot::TactileArrayDescription>;

struct SimWorld::Impl {
  SimOptions options;
  SceneConfig scene;
  /// The robot package the scene names: which MJCF parts are the manipulator
  /// chain, its hand, the held chains and the cameras.
  std::unique_ptr<robot::RobotPackage> robot;
  std::vector<PlanarPose> placements;  ///< per scene object, drawn at creation
  SceneDraw scene_draw;                ///< the draw they come from (sizes, rejections)

  mjModel* m = nullptr;
  mjData* d = nullptr;
  mjData* scratch = nullptr;  ///< for computations off the world's state (SetServoTargets)
  int steps_per_period = 1;

  int base_body = -1, table_body = -1, table_top_geom = -1;
  int grip_site = -1;            ///< the tool frame G when it is a site, else -1
  int grip_body = -1;            ///< the tool frame G when it is a body (URDF tool link), else -1
  double table_top_z_m = 0;      ///< world z of the table's support plane
  std::vector<ItemIds> objects;  ///< per scene object (SceneConfig::objects order)
  std::vector<int> body_object;  ///< per MJCF body: its scene object index, or -1
  int board_body = -1, board_mocap = -1;
  bool board_visible = false;

  /// Every chain of the package, in its order; chains[manipulator] is under
  /// torque control, the others under position servos (held at home_q until
  /// commanded).
  std::vector<ChainIds> chains;
  size_t manipulator = 0;
  JawIds jaw;          ///< the manipulator's hand when a parallel jaw (description set)
  MultiHandIds multi;  ///< the manipulator's hand when multi-finger (description set)
  std::vector<ForceTorqueIds> ft_sensors;
  std::vector<TactileIds> tactile_pads;
  std::vector<std::string> camera_names;  ///< the robot's cameras, then the scene's
  std::vector<int> camera_ids;            ///< MJCF camera id per camera_names entry

  /// The drivers (sim_devices.cc), one per device, in robot::DeviceNames order.
  robot::DeviceNames device_names;
  std::vector<std::unique_ptr<internal::SimArm>> arm_drivers;
  std::unique_ptr<internal::SimParallelJaw> jaw_driver;  ///< or
  std::unique_ptr<internal::SimMultiFingerHand> multi_driver;
  std::vector<robot::HandDriver*> hand_drivers;  ///< the one above
  std::vector<std::unique_ptr<internal::SimForceTorque>> ft_drivers;
  std::vector<std::unique_ptr<internal::SimTactile>> tactile_drivers;
  std::vector<std::unique_ptr<internal::SimCamera>> camera_drivers;
  Rng stream_rng{0};  ///< lost samples of the streamed sensors

  InstanceTruth instance;  ///< this robot instance's errors (EVAL ONLY)

  /// Sticky contacts by scene object index, updated every physics step
  /// (ReadGroundTruth names them as ContactFlags).
  struct Contacts {
    std::vector<std::pair<int, int>> object_pairs;  ///< i < j, first-touch order
    std::vector<char> pair_seen;                    ///< n x n, row-major
    std::vector<int> robot_touched;                 ///< first-touch order
    std::vector<int> robot_touched_body;            ///< the robot body of each first touch
    std::vector<double> robot_touched_time;         ///< its sim time, s
    std::vector<char> robot_seen;                   ///< per object
    bool robot_touched_table = false;
  } contacts;
  Rng sweep_fault_rng{0};  ///< FaultOptions' draws (mount directions, encoder noise, pushes)
  int push_body = -1;      ///< body being pushed this step, or -1
  bool pushed = false;     ///< the push fault has fired
  /// The image-latency fault's past states, one per control period, oldest
  /// first (time, qpos, mocap poses), reaching back image_latency_s.
  struct PastState {
    double time_s = 0;
    std::vector<mjtNum> qpos, mocap_pos, mocap_quat;
  };
  std::deque<PastState> past_states;
  /// Keeps the state for the image-latency fault (after each Advance()).
  void RecordPastState();
  /// `scratch` set to the world as it was image_latency_s ago (positions
  /// only); returns that time.
  double PrepareLatentFrame();
  /// Applies the faults that change the model (extra mount errors, joint
  /// friction; sim_faults.cc), after the instance errors.
  void ApplyModelFaults();
  /// The push fault after a physics step: fires once at the robot's first
  /// touch of a movable object, for one step.
  void UpdatePushFault();
  /// Clears the contacts (after settling).
  void ResetContacts();
  /// The limit monitor's findings (SimOptions::limits), updated every physics
  /// step after settling (sim_limits.cc).
  struct Limits {
    bool active = false;  ///< off during settling
    /// The kinds of LimitMonitorOptions, in LimitReport's names.
    enum Kind { kJointPosition, kJointVelocity, kJointTorque, kContactForce, kTableSpeed, kKinds };
    static const char* KindName(Kind kind);
    /// Per kind, the largest value / limit so far, and whether any was checked.
    std::array<double, kKinds> peak_ratio{};
    std::array<bool, kKinds> checked{};
    LimitReport report;  ///< the violations (peak_ratio filled in when read)
    std::map<std::pair<std::string, std::string>, size_t> index;  ///< (kind, where) -> violation
    struct Joint {
      std::string name;
      int qadr = -1, dadr = -1;
      bool limited = false;
      double lower = 0, upper = 0;  ///< model range, rad or m
      double max_velocity = 0;      ///< rad/s (or m/s); 0: none given
    };
    std::vector<Joint> joints;     ///< every hinge and slide joint of the robot
    std::vector<int> robot_geoms;  ///< geoms of the robot's bodies
    /// Per robot geom: the body whose speed counts near the table, the geom's
    /// own body or, for a finger, the first body up the tree that the hand's
    /// joints do not move (the finger's motion in the hand is the hand's
    /// business, not a motion of the robot toward the table).
    std::vector<int> carrier_body;
  } limits;
  /// Resolves the robot's geoms and starts monitoring (after settling).
  void StartLimitMonitor();
  /// Checks the state after a physics step against the limits.
  void UpdateLimits();
  /// Records `value` of `kind` against `limit`: the kind's peak ratio, and a
  /// violation at where() if value > limit. Called every physics step per
  /// joint, contact and geom: where() (a name to build) only runs on a violation.
  template <class Where>
  void RecordLimit(Limits::Kind kind, double value, double limit, Where&& where) {
    limits.checked[kind] = true;
    limits.peak_ratio[kind] = std::max(limits.peak_ratio[kind], value / limit);
    if (value > limit) AddViolation(kind, where(), value, limit);
  }
  /// The violation of `kind` at `where`: a new one, or its worst value raised.
  void AddViolation(Limits::Kind kind, const std::string& where, double value, double limit);
  /// The report with every checked kind's peak ratio.
  LimitReport ReadLimits() const;
  /// The contacts by name.
  ContactFlags NamedContacts() const;
  std::array<int, mjNWARNING> warning_seen{};  ///< warning counts already accounted for
  Status diverged;                             ///< ok until the physics diverged
  bool forward_dirty = true;                   ///< derived quantities lag qpos (after mj_step)

  ReplayFrames replay;  ///< kept for SimWorld::TakeReplay (period_s 0: none)

  Rng noise_rng{0};
  Rng fault_rng{0};  ///< injected sensor faults (frame drops)
  std::unique_ptr<internal::OffscreenRenderer> renderer;
  RenderStats stats;
  std::vector<unsigned char> rgb_buffer;
  std::vector<float> depth_buffer;

  ~Impl();

  /// Recomputes positions, contacts etc. for the current state (mj_forward)
  /// without disturbing the solver warm start, so that observing the world does
  /// not change its future.
  void EnsureForward();
  /// One mj_step plus applied efforts, contact flags and divergence checks.
  Status Step();
  /// Draws this robot instance and applies it to the model: camera mounts
  /// (cam_pos/cam_quat in their parent bodies), encoder offsets (kept here,
  /// added on reading), the object's mass and friction.
  void ApplyInstanceErrors(const InstanceErrorOptions& options, Rng& rng);
  /// Draws the objects' sizes and places (scene.generator; sim_world_draw.cc)
  /// with the table and reach checks, resizes the drawn box geoms in the
  /// model (size, bounding radius, the body's inertia from its current mass)
  /// and fills `placements` and `scene_draw`. Needs the table top's pose
  /// (mj_forward done). kNoSolution when no draw passes.
  Status DrawScene(uint64_t seed);
  /// Sets the sticky flags from the contacts of the last step.
  void UpdateContactFlags();
  /// kInternal if MuJoCo raised a divergence warning since the last call.
  Status CheckWarnings();
  /// Index into camera_names of `camera`; throws UsageError if unknown.
  int CameraIndex(const std::string& camera) const;
  /// The breakaway clutches of the multi-finger hand after a physics step: a
  /// finger whose proximal link touches something outside the robot and has
  /// stopped (< 0.05 rad/s) while its motor closes slips (its couplings go
  /// off, so the motor's tendon drives the later joints alone); when its motor
  /// opens, the couplings come back with the offset they have then, which
  /// returns to the model's at 1 rad/s while it keeps opening.
  void UpdateBreakaway();
  /// Creates the drivers (after the ids are resolved).
  void CreateDrivers();
  /// Measures every streamed sensor now and delivers what has arrived (after
  /// creation and after every Advance()).
  void SampleStreams();
  /// Renders camera `index` now (sim_world_capture.cc).
  Result<robot::CameraImage> Capture(int index, bool with_depth);
  /// Position-servo control that holds chain c at q (gravity feed-forward,
  /// so that at rest the servo balances gravity at q), clipped to ctrlrange.
  void SetServoTargets(const ChainIds& c, const Eigen::VectorXd& q);
  /// Whether bodies body_a and body_b touch in the current contact list.
  bool Touching(int body_a, int body_b) const;
};

/// A MuJoCo 3x3 rotation (row-major, e.g. xmat, geom_xmat) as an Eigen matrix.
inline Mat3 RowMajor(const mjtNum* xmat) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat);
}

/// Half-extents of primitive geom g's bounding box in its own frame, m: a
/// box's half-sizes; a cylinder's (r, r, half-length); a sphere's (r, r, r).
inline Vec3 GeomHalfExtents(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_CYLINDER:
      return Vec3(s[0], s[0], s[1]);
    case mjGEOM_SPHERE:
      return Vec3(s[0], s[0], s[0]);
    default:
      return Vec3(s[0], s[1], s[2]);
  }
}

}  // namespace autograsp::sim
