#pragma once
/// The nao_like arm the 5-DOF IK and path tests share: the package, its
/// manipulator chain's kinematics, the shipped reachability map and the IK
/// built on it, each loaded once per test binary.
#include <string>

#include "autograsp/planning/arm5_ik.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning::testing {

inline const robot::RobotPackage& Nao() {
  static const robot::RobotPackage p =
      robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/nao_like")
          .value();
  return p;
}

/// The right arm from the torso to the palm.
inline const robot::ArmKinematics& Arm() {
  static const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(Nao().model, "torso", "palm").value();
  return arm;
}

/// data/reach/nao_like_arm.reach, checked against Arm().
inline const ReachabilityMap& Map() {
  static const ReachabilityMap map =
      LoadReachabilityMapFor(std::string(AUTOGRASP_SOURCE_DIR) + "/data/reach/nao_like_arm.reach",
                             Arm())
          .value();
  return map;
}

inline const Arm5Ik& Ik() {
  static const Arm5Ik ik = Arm5Ik::ForMap(Arm(), Map()).value();
  return ik;
}

inline Eigen::VectorXd Home() { return Nao().description.manipulator_chain().home_q; }

}  // namespace autograsp::planning::testing
