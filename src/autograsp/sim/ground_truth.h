#pragma once
/// Simulator ground truth. EVAL ONLY: the autonomy stack never sees these values
/// (docs/design.md, "the one rule of honesty"); only sim/, scenes/ and eval/ include
/// this file, to draw scenes, score a trial or check the sim itself. Units: metres, radians,
/// seconds.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/math/pose.h"

namespace autograsp::sim {

/// A box-shaped body: its pose in world W and its half-sizes along its own axes.
struct BoxTruth {
  std::string name;              ///< MJCF body name
  Pose X_WO = Pose::Identity();  ///< pose of the box's geom frame (its centre) in W
  /// Along the geom's x, y, z, m: a box's half-sizes; a cylinder's or
  /// sphere's bounding box (r, r, half-height).
  Vec3 half_size_m = Vec3::Zero();
};

/// A camera's true extrinsics and intrinsics in OpenCV's pinhole convention:
/// frame C has z forward (optical axis), x right, y down in the image; pixel
/// (u, v) = (fx x/z + cx, fy y/z + cy), with (0, 0) the centre of the top-left pixel.
struct CameraTruth {
  std::string name;              ///< MJCF camera name
  Pose X_WC = Pose::Identity();  ///< optical frame C in world W
  int width = 0, height = 0;     ///< pixels
  double fx = 0, fy = 0;         ///< focal lengths, px: (height / 2) / tan(fovy / 2)
  double cx = 0, cy = 0;         ///< principal point, px: (width / 2 - 0.5, height / 2 - 0.5)
};

/// The robot instance a world was built with (see InstanceErrorOptions).
struct InstanceTruth {
  bool enabled = false;
  /// Per camera (camera_names() order): true mount = nominal mount * error,
  /// both as poses of the optical frame in the mount body's frame.
  std::vector<std::string> cameras;
  std::vector<Pose> camera_mount_error;
  Eigen::VectorXd encoder_offset_rad;  ///< per manipulator joint, rad
  /// Per scene object (SceneConfig::objects order) that moves freely (not
  /// fixed/mocap): its true mass and sliding friction over the model's; 1
  /// for fixed objects and with errors off.
  std::vector<double> object_mass_scale, object_friction_scale;
};

/// Sticky contact flags: set once a contact of that kind exists after any physics
/// step since the world was created (settling excluded). Object names as in
/// SceneConfig::objects.
struct ContactFlags {
  /// Pairs of objects that have touched, each pair once, names in scene order.
  std::vector<std::pair<std::string, std::string>> objects_touched;
  std::vector<std::string> robot_touched;  ///< objects any robot geom touched, in first-touch order
  /// For each robot_touched entry (same order): the robot body of the first
  /// touch and its sim time, s.
  std::vector<std::string> robot_touched_by;
  std::vector<double> robot_touched_at_s;
  bool robot_touched_table = false;  ///< any robot geom with any table geom
  /// Whether objects a and b (either order) have touched.
  bool ObjectsTouched(const std::string& a, const std::string& b) const;
  /// Whether the robot has touched object `name`.
  bool RobotTouched(const std::string& name) const;
};

/// One kind of safety limit exceeded at one joint, actuator or body (see
/// LimitMonitorOptions).
struct LimitViolation {
  std::string kind;   ///< joint_position, joint_velocity, joint_torque, contact_force, table_speed
  std::string where;  ///< the joint, actuator, or robot body (and what it touched)
  double time_s = 0;  ///< sim time of the first violation, s
  /// The worst value reached and the limit, in the kind's unit (rad or m past
  /// the range; rad/s; N m or N; N; m/s).
  double value = 0, limit = 0;
  /// "kind at where: value > limit (first at t s)".
  std::string ToString() const;
};

/// What the limit monitor saw since settling (EVAL ONLY).
struct LimitReport {
  std::vector<LimitViolation> violations;  ///< first-violation order
  /// Per kind, the largest value / limit reached anywhere (also below 1):
  /// how close the trial came.
  std::map<std::string, double> peak_ratio;
};

/// One scene object as it is now.
struct ObjectTruth {
  std::string name;  ///< SceneConfig::objects[i].name
  BoxTruth box;      ///< its MJCF body and box geom
  /// The objects it touches now (names, scene order).
  std::vector<std::string> touching;
};

/// The world's state as the simulator knows it, at time_s.
struct GroundTruth {
  double time_s = 0;                 ///< sim clock, s (same clock as robot::Robot::time_s)
  Pose X_WB = Pose::Identity();      ///< robot base frame B in W
  Pose X_WG = Pose::Identity();      ///< gripper frame G (the tool frame: a site or a body) in W
  std::vector<ObjectTruth> objects;  ///< every scene object, SceneConfig::objects order
  BoxTruth table_top;                ///< the table's top slab; its top face is the support plane
  ContactFlags contacts;
  LimitReport limits;                 ///< safety limits exceeded since settling
  bool chessboard_visible = false;    ///< false while hidden
  Pose X_W_board = Pose::Identity();  ///< board frame in W (see ChessboardSpec), if visible
  /// The object named `name`, or nullptr.
  const ObjectTruth* FindObject(const std::string& name) const;
};

}  // namespace autograsp::sim
