#pragma once
/// Plain sensor data, free of OpenCV and MuJoCo, that crosses RobotInterface.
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

}  // namespace autograsp::robot
