#pragma once
/// Helpers shared by the robot tests: the Baxter-like model, the paper's DH
/// table (paper 002, Table 1) and temp-file MJCF writing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "autograsp/math/pose.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::robot::testing {

inline std::string BaxterPath() {
  return std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/baxter_like/model.xml";
}

/// The robot model, loaded once per test binary.
inline const RobotModel& Baxter() {
  static const RobotModel model = [] {
    Result<RobotModel> m = RobotModel::LoadMjcf(BaxterPath());
    if (!m.ok()) throw std::runtime_error(m.status().ToString());
    return std::move(m).value();
  }();
  return model;
}

/// Right arm from the base body B to the grasp site G.
inline const ArmKinematics& RightArm() {
  static const ArmKinematics arm = ArmKinematics::Create(Baxter(), "base", "r_grip").value();
  return arm;
}

/// Rz(theta) Tz(d) Tx(a) Rx(alpha): one row of a standard DH table.
inline Pose DhRow(double theta, double d, double a, double alpha) {
  return MakePose(RotZ(theta), Vec3::Zero()) * Translation(Vec3(0, 0, d)) *
         Translation(Vec3(a, 0, 0)) * MakePose(RotX(alpha), Vec3::Zero());
}

/// X_B_E of Baxter's right arm from paper 002 Table 1, computed independently
/// of the MJCF reader: the fixed right_arm_mount pose, then the seven DH rows.
inline Pose DhFlangePose(const Eigen::VectorXd& q) {
  const double a[7] = {0.069, 0, 0.069, 0, 0.010, 0, 0};
  const double d[7] = {0.27035, 0, 0.36435, 0, 0.37429, 0, 0.3945};
  const double alpha[7] = {-M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, 0};
  const double offset[7] = {0, M_PI / 2, 0, 0, 0, 0, 0};
  Pose X = MakePose(QuatFromWxyz({0.92387953, 0, 0, -0.38268343}).toRotationMatrix(),
                    Vec3(0.064, -0.259, 1.0));
  for (int i = 0; i < 7; ++i) X = X * DhRow(q[i] + offset[i], d[i], a[i], alpha[i]);
  return X;
}

/// X_B_G: the flange pose times the E -> G offset (0.09 m along E's z).
inline Pose DhGripPose(const Eigen::VectorXd& q) {
  return DhFlangePose(q) * Translation(Vec3(0, 0, 0.09));
}

/// A fresh temp directory for one test, removed when it goes out of scope.
class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("autograsp_robot_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScopedTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to dir/name (creating subfolders) and returns the path.
inline std::string WriteFile(const std::filesystem::path& dir, const std::string& name,
                             const std::string& text) {
  const std::filesystem::path p = dir / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace autograsp::robot::testing
