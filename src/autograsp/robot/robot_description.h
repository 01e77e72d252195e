#pragma once
/// RobotDescription: what a robot package (models/robots/<name>/robot.json)
/// says about its robot beyond the kinematic model: its kinematic chains and
/// how each is controlled, the tool frame, the hand, the cameras (nominal
/// mounts only), force/torque sensors, tactile pads and neck joints, and the
/// roles the tasks look cameras up by. The autonomy stack and the sim both read
/// it; the format is documented in docs/robot_packages.md.
///
/// Units: SI and radians. Frames: every frame name is a body or a site of the
/// package's model (MJCF, or the links of a URDF); "world" names the world body.
#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::robot {

class RobotModel;

/// How a chain or a hand is commanded.
enum class ControlMode {
  kTorque,    ///< joint torques (motor actuators), N m
  kPosition,  ///< joint position servos (position actuators), rad
  kVelocity,  ///< joint velocity servos (velocity actuators), rad/s
  kForce,     ///< finger force along the closing direction (motor actuators), N
};

/// Stable lowercase name: "torque", "position", "velocity", "force".
const char* ControlModeName(ControlMode mode);

/// One serial kinematic chain: an arm, a neck, a torso.
struct ChainDescription {
  std::string name;                    ///< e.g. "right_arm"
  std::string base;                    ///< root body; every pose of the chain is in its frame
  std::string tip;                     ///< tip frame (site or body below the base)
  std::vector<std::string> joints;     ///< hinge/slide joints from base to tip, in order
  std::vector<std::string> actuators;  ///< one per joint, in the same order
  ControlMode control = ControlMode::kTorque;
  Eigen::VectorXd home_q;              ///< start configuration, rad (one per joint)
  /// Joint speed limits, rad/s; empty when the package gives none.
  Eigen::VectorXd max_velocity_rad_s;
  /// Joint acceleration limits, rad/s^2; empty when the package gives none.
  Eigen::VectorXd max_acceleration_rad_s2;
};

/// Kind of hand.
enum class HandKind {
  kParallelJaw,   ///< two fingers sliding apart along one axis
  kMultiFinger,   ///< N fingers of coupled joints (e.g. Barrett BH8, Nao's hand)
};

/// Stable lowercase name: "parallel_jaw", "multi_finger".
const char* HandKindName(HandKind kind);

/// One finger of a multi-finger hand: its joints move together as
/// q_joint[k] = coupling[k] * q_actuator until a link is stopped; with
/// `breakaway` the joints after the first stopped one go on alone (the
/// BH8 TorqueSwitch).
struct FingerDescription {
  std::string name;
  std::vector<std::string> joints;  ///< proximal first
  std::vector<double> coupling;     ///< one ratio per joint (1 for the driven joint)
  std::string actuator;             ///< the finger's one motor
  /// The joint whose drive torque a strain gauge measures (one of `joints`),
  /// or empty.
  std::string strain_sensor;
};

/// The hand (end effector) of a manipulator chain.
struct HandDescription {
  std::string name;
  HandKind kind = HandKind::kParallelJaw;
  std::string mount;                   ///< body the hand is fixed to
  ControlMode control = ControlMode::kForce;
  double max_force_N = 0;              ///< largest closing force per finger, N
  // ---- parallel jaw ----
  std::vector<std::string> joints;     ///< 2 slide joints, positive opens
  std::vector<std::string> actuators;  ///< one per joint
  std::vector<std::string> pads;       ///< 2 box geoms whose inner faces grip (sim only)
  double home_opening_m = 0;           ///< each finger joint at start, m
  double min_opening_m = 0;            ///< pad gap fully closed on nothing, m
  double max_opening_m = 0;            ///< pad gap fully open, m
  // ---- multi-finger ----
  std::vector<FingerDescription> fingers;
  std::string spread_joint;            ///< joint spreading fingers, or empty
  std::string spread_actuator;         ///< its actuator, or empty
  bool breakaway = false;              ///< coupled joints decouple when a link stops
};

/// A camera. The mount is nominal: the pose the robot's drawings give, not the
/// pose a particular robot has (hand-eye calibration measures that).
struct CameraDescription {
  std::string name;           ///< the name the robot's driver captures by
  std::string mount;          ///< body it is fixed to, or "world"
  /// Site whose frame is the nominal optical frame (z forward, x right, y
  /// down); empty when only calibration gives the mount.
  std::string optical_frame;
  int width = 0, height = 0;  ///< pixels
  bool depth = false;         ///< also measures depth
};

/// A wrist force/torque sensor: wrench measured in `frame`.
struct ForceTorqueSensorDescription {
  std::string name;
  std::string frame;  ///< site of the sensor frame
  double max_force_N = 0, max_torque_Nm = 0;
};

/// A tactile pad: a grid of pressure cells on one link's surface, laid out in
/// the pad frame's x-y plane around its origin, facing out along its +z (see
/// robot::TactileFrame for the cell layout).
struct TactileArrayDescription {
  std::string name;
  std::string frame;    ///< site of the pad frame; its body is the link carrying the pad
  int rows = 0, cols = 0;
  double cell_m = 0;    ///< cell pitch, m
};

/// The whole description. Lookups by name throw UsageError for unknown names.
struct RobotDescription {
  std::string path;        ///< the robot.json this came from
  std::string name;        ///< package name, e.g. "baxter_like"
  std::string summary;     ///< one line for `autograsp robots`
  std::string model_path;  ///< the model file (MJCF or .urdf), resolved against path's folder
  std::string base;        ///< the robot's base body: frame B
  std::vector<ChainDescription> chains;
  /// The chain that manipulates, its tool frame (frame G) and its hand.
  std::string manipulator;
  std::string tool_frame;
  std::string hand;
  std::vector<HandDescription> hands;
  std::vector<CameraDescription> cameras;
  /// Role -> camera name, e.g. "stereo_reference", "stereo_second", "hand_eye".
  std::map<std::string, std::string> camera_roles;
  std::vector<ForceTorqueSensorDescription> ft_sensors;
  std::vector<TactileArrayDescription> tactile_arrays;
  std::string neck;        ///< name of the chain that moves the head, or empty
  /// Task name -> the scene (models/scenes/*.json) that task runs in with this
  /// robot by default, e.g. "pick_place"; paths resolved against path's folder.
  std::map<std::string, std::string> scenes;
  /// Body-name pairs the collision model never tests against each other
  /// (robot.json "collision": {"allowed_pairs"}): links whose simplified
  /// geometry overlaps where the real robot's does not (docs/collision.md).
  std::vector<std::pair<std::string, std::string>> collision_allowed_pairs;
  /// Calibration kind -> the robot's calibration file, e.g. "stereo" (OpenCV
  /// YAML of its stereo pair); paths resolved against path's folder. The file
  /// need not exist yet (`autograsp calibrate` writes it).
  std::map<std::string, std::string> calibrations;
  /// Named configurations of chains (robot.json "poses"): chain name -> pose
  /// name -> joint values (rad for hinges, m for slides; one per joint of the
  /// chain, in its order, within the joint limits), e.g. the torso chain's
  /// "stand", "sit", "lean_left" and "lean_right" (paper 000, Fig. 4).
  std::map<std::string, std::map<std::string, Eigen::VectorXd>> poses;

  const ChainDescription& chain(const std::string& chain_name) const;
  const ChainDescription& manipulator_chain() const { return chain(manipulator); }
  const HandDescription& manipulator_hand() const;
  const CameraDescription& camera(const std::string& camera_name) const;
  /// The camera playing `role`; kNotFound naming the roles the package has.
  Result<CameraDescription> CameraForRole(const std::string& role) const;
  /// The named pose `pose` of chain `chain_name` (joint values, rad or m);
  /// kNotFound naming the poses the package has for that chain.
  Result<Eigen::VectorXd> NamedPose(const std::string& chain_name, const std::string& pose) const;
};

/// Reads robot.json and checks it on its own (fields, types, names referring
/// to each other, counts, limits). A missing file is kNotFound; anything else
/// kInvalidInput whose message names the file, the field and the problem.
Result<RobotDescription> LoadRobotDescription(const std::string& json_path);

/// Checks a description against its model: every body, site, joint and
/// actuator exists; each chain's joints are exactly the model's chain from base
/// to tip; actuators drive their joints in the declared control mode; home
/// configurations and named poses lie within the joint limits. kInvalidInput naming the file,
/// the field and the problem.
Status CheckAgainstModel(const RobotDescription& description, const RobotModel& model);

}  // namespace autograsp::robot
