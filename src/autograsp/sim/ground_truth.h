#pragma once
/// Simulator ground truth. EVAL ONLY: the autonomy stack never sees these values
/// (docs/design.md, "the one rule of honesty"); only sim/, scenes/ and eval/ include
/// this file, to draw scenes, score a trial or check the sim itself. Units: metres, radians, seconds.
#include <string>
#include <vector>

#include "autograsp/math/pose.h"

namespace autograsp::sim {

/// A box-shaped body: its pose in world W and its half-sizes along its own axes.
struct BoxTruth {
  std::string name;                 ///< MJCF body name
  Pose X_WO = Pose::Identity();     ///< pose of the box's geom frame (its centre) in W
  Vec3 half_size_m = Vec3::Zero();  ///< along the box's x, y, z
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
  double object_mass_scale = 1, object_friction_scale = 1;  ///< the item to pick
};

/// Sticky contact flags: set once a contact of that kind exists after any physics
/// step since the world was created (settling excluded).
struct ContactFlags {
  bool object_touched_obstacle = false;
  bool robot_touched_obstacle = false;  ///< any robot geom (either arm, gripper)
  bool robot_touched_table = false;     ///< any robot geom with any table geom
};

/// The world's state as the simulator knows it, at time_s.
struct GroundTruth {
  double time_s = 0;             ///< sim clock, s (same clock as RobotInterface::time_s)
  Pose X_WB = Pose::Identity();  ///< robot base frame B in W
  Pose X_WG = Pose::Identity();  ///< gripper frame G (the tool frame: a site or a body) in W
  BoxTruth object;               ///< the red box
  BoxTruth obstacle;             ///< the blue box
  BoxTruth pad;                  ///< the green pad
  BoxTruth table_top;            ///< the table's top slab; its top face is the support plane
  ContactFlags contacts;
  bool object_on_pad = false;         ///< the object touches the pad now
  double object_tilt_rad = 0;         ///< angle between the object's z axis and W z (0 = upright)
  bool chessboard_visible = false;    ///< false while hidden
  Pose X_W_board = Pose::Identity();  ///< board frame in W (see ChessboardSpec), if visible
};

}  // namespace autograsp::sim
