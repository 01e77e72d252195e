#pragma once
/// Plain sensor data, free of OpenCV and MuJoCo, that crosses the robot's
/// driver interfaces (robot_interface.h). Every reading carries stamp_s, the
/// robot-clock time it was measured at, s.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace autograsp::robot {

/// One camera frame in OpenCV's optical convention: row 0 is the top of the
/// image, pixel (u, v) = (column, row); the camera frame C has z forward,
/// x right, y down.
struct CameraImage {
  std::string camera;          ///< camera name, e.g. "head_camera"
  double stamp_s = 0;          ///< robot clock time of exposure, s
  int width = 0, height = 0;   ///< pixels
  std::vector<uint8_t> rgb;    ///< width*height*3 bytes, RGB order, row-major
  std::vector<float> depth_m;  ///< width*height metres along the optical axis, or empty
  bool empty() const { return rgb.empty(); }
};

/// Arm joint state as the encoders report it.
struct ArmState {
  double stamp_s = 0;
  Eigen::VectorXd q;    ///< joint angles, rad
  Eigen::VectorXd qd;   ///< joint velocities, rad/s
  Eigen::VectorXd tau;  ///< measured joint torques (applied actuator effort), N m
};

/// Parallel-jaw gripper state.
struct GripperState {
  double stamp_s = 0;
  double width_m = 0;        ///< distance between the finger pads, m
  double width_rate_mps = 0; ///< d(width)/dt, m/s
  double force_N = 0;        ///< measured closing force per finger (positive closes), N
};

/// A hand's state (HandDriver::Read). Vectors follow the driver's
/// joint_names(), actuator_names() and the package's finger order.
struct HandState {
  double stamp_s = 0;
  Eigen::VectorXd q;                ///< joint positions, rad or m
  Eigen::VectorXd qd;               ///< joint velocities, rad/s or m/s
  Eigen::VectorXd actuator_effort;  ///< applied effort per actuator, positive closes, N or N m
  /// Per finger: the strain gauge's joint torque, N m (positive: the finger is
  /// pushed open); empty when the hand has no strain gauges.
  Eigen::VectorXd strain_Nm;
  /// Per finger (a parallel jaw's two pads): 1 if any of its links touches
  /// something other than the hand.
  std::vector<uint8_t> finger_contact;
  /// A parallel jaw's pad gap, its rate and closing force (zero otherwise).
  GripperState jaw;
};

/// A force/torque sensor's reading in its sensor frame S.
struct Wrench {
  double stamp_s = 0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    ///< in S, N
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  ///< about S's origin, in S, N m
};

/// A tactile pad's reading: rows x cols cells, row-major; cell (r, c) is
/// centred at x = (c - (cols-1)/2) pitch, y = (r - (rows-1)/2) pitch in the
/// pad frame, which faces out of the link along +z.
struct TactileFrame {
  double stamp_s = 0;
  int rows = 0, cols = 0;
  std::vector<float> pressure_Pa;  ///< rows*cols normal pressures, Pa (>= 0)
};

}  // namespace autograsp::robot
