#pragma once
/// Options of a simulated world (docs/design.md convention 4: FooOptions with Check()).
#include <cstdint>
#include <string>

#include "autograsp/common/rng.h"
#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"

namespace autograsp::sim {

/// Sensor noise of the rendered cameras. Zero means off. Noise is drawn from a
/// stream seeded by SimOptions::seed, so the same seed gives the same images.
struct CameraNoiseOptions {
  double pixel_sigma = 0;    ///< Gaussian noise on each RGB channel, intensity units (0..255)
  double depth_sigma_m = 0;  ///< Gaussian noise on each depth pixel, m
};

/// Robot-instance errors: how this particular robot and these particular items
/// differ from their nominal descriptions (what a robot's drawings and an
/// object library say). Drawn once per world from SimOptions::seed, from a
/// stream of their own (the other streams, and so the scene, are the same with
/// them on or off). On by default: evals measure the robot a lab would have.
struct InstanceErrorOptions {
  bool enabled = true;
  /// Each camera's true mount = nominal mount * (rotation, translation) error
  /// in the camera's frame, each axis N(0, sigma).
  double camera_position_sigma_m = 0.003;
  double camera_rotation_sigma_rad = 0.5 * 3.14159265358979323846 / 180;
  /// A constant offset per manipulator joint encoder, N(0, sigma): the encoder
  /// reads q_true + offset, rad.
  double encoder_offset_sigma_rad = 0.001;
  /// Every free item's mass (and inertia) is scaled by U(min, max).
  double mass_scale_min = 0.7, mass_scale_max = 1.4;
  /// Every item geom's sliding friction is scaled by U(min, max).
  double friction_scale_min = 0.5, friction_scale_max = 1.2;
  /// Ok, or kInvalidInput naming the bad field.
  Status Check() const;
};

/// Timing faults of one kind of streamed sensor (encoders, hands, F/T,
/// tactile): every sample arrives lag_s after it was measured, and each is lost
/// with drop_probability (the previous one then stays the latest). Drawn from a
/// stream of its own seeded by SimOptions::seed. Zero means off.
struct SensorStreamOptions {
  double lag_s = 0;             ///< delivery delay, s, in [0, 1]
  double drop_probability = 0;  ///< in [0, 1)
  /// Ok, or kInvalidInput naming `field` (e.g. "SimOptions.streams.encoders").
  Status Check(const std::string& field) const;
};

/// The streamed sensors' timing faults, by kind.
struct SensorStreamsOptions {
  SensorStreamOptions encoders;      ///< every chain's encoders
  SensorStreamOptions hands;         ///< hand joint, effort and contact readings
  SensorStreamOptions force_torque;  ///< wrist F/T sensors
  SensorStreamOptions tactile;       ///< tactile pads
};

/// Faults injected into a trial world beyond its robot instance (fault
/// sweeps: `autograsp sweep`). Zero means off. Drawn from a stream of their
/// own seeded by SimOptions::seed, so the scene and every other stream are
/// the same with them on or off. The calibration world never has them: they
/// are what the robot's calibration does not see.
struct FaultOptions {
  /// Every robot camera's mount moved by this distance after calibration, in
  /// a random direction (per camera), m, in [0, 0.1].
  double extra_mount_error_m = 0;
  /// Gaussian noise on every chain joint reading (each sample), rad, in [0, 0.1].
  double encoder_noise_rad = 0;
  /// Dry friction on every manipulator joint (MuJoCo frictionloss), N m, in [0, 100].
  double joint_friction_Nm = 0;
  /// When the robot first touches a movable object, that object gets a
  /// horizontal impulse of this size in a random direction (one physics
  /// step's force), N s, in [0, 10].
  double push_impulse_Ns = 0;
  /// Every camera frame shows the world as it was this long before it is
  /// grabbed (its stamp says so), s, in [0, 0.5]: a camera's exposure,
  /// transfer and driver delay.
  double image_latency_s = 0;
  /// A failed hand motor: the manipulator hand's actuator of this index (its
  /// HandDriver order: a jaw's two fingers, a multi-finger hand's finger
  /// motors then spread) takes no command and gives no force; -1: none.
  int dead_hand_actuator = -1;
  /// Ok, or kInvalidInput naming the bad field.
  Status Check() const;
};

/// The safety-limit monitor of a world (EVAL ONLY: it reads the simulator's
/// state, as a robot's own safety controller would read its joints and
/// skin). From the end of settling on, every physics step is checked and the
/// first violation of each kind at each joint, actuator or body is kept with
/// the worst value it reached (GroundTruth::limits):
///  - joint_position: a joint of any chain more than position_tolerance_rad
///    past its model range (MuJoCo's joint limits are soft constraints);
///  - joint_velocity: a chain joint faster than the package's
///    max_velocity_rad_s times (1 + velocity_tolerance);
///  - joint_torque: a torque command to a torque-controlled chain beyond its
///    actuator's range (the motor cannot give it; the sim clips it);
///  - contact_force: a contact between a robot geom and anything else
///    pressing harder than max_contact_force_N (normal force);
///  - table_speed: a robot geom within table_zone_m of the table top (its
///    bounding sphere) moving faster than table_zone_speed_m_s; a finger
///    moves as the hand that carries it (its opening and closing are not
///    counted).
struct LimitMonitorOptions {
  bool enabled = true;
  double position_tolerance_rad = 0.01;  ///< rad (m for slide joints), >= 0
  double velocity_tolerance = 0.05;      ///< fraction, >= 0
  double max_contact_force_N = 200;      ///< N, > 0
  double table_zone_m = 0.02;            ///< m above the table top, >= 0
  double table_zone_speed_m_s = 0.3;     ///< m/s, > 0
  /// Ok, or kInvalidInput naming the bad field.
  Status Check() const;
};

/// How to build a SimWorld.
struct SimOptions {
  std::string scene_path;           ///< scene JSON, e.g. models/scenes/pick_place.json
  uint64_t seed = 0;                ///< item placement, lighting and noise all derive from it
  double control_period_s = 0.002;  ///< one Advance(); a whole multiple of the MJCF timestep
  CameraNoiseOptions noise;
  bool randomize_lighting = false;      ///< jitter every light's intensity once, at creation
  double light_intensity_jitter = 0.3;  ///< relative: intensity *= 1 + U(-j, j); in [0, 1)
  /// Fault injection: each Capture() fails with kSensorFailure (a lost frame)
  /// with this probability, drawn from a stream seeded by `seed`; in [0, 1].
  double frame_drop_probability = 0;
  SensorStreamsOptions streams;
  InstanceErrorOptions instance_errors;
  LimitMonitorOptions limits;
  FaultOptions faults;

  /// Ok, or kInvalidInput naming the bad field.
  Status Check() const;
};

/// One mount error E (true mount = nominal * E): a rotation about a random
/// axis, angle |r| with r ~ N(0, rotation_sigma_rad) per axis, then a
/// translation N(0, position_sigma_m) per axis, both in the mounted frame;
/// the translation is drawn first, each three draws from `rng`.
Pose DrawMountError(double position_sigma_m, double rotation_sigma_rad, Rng* rng);

}  // namespace autograsp::sim
