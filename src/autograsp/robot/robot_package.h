#pragma once
/// A robot package: models/robots/<name>/ with a description (robot.json, see
/// robot_description.h) and the model it names (MJCF, or URDF when its name
/// ends in .urdf). Loading one reads both and checks them against each other,
/// so that everything the stack and the sim later look up by name exists.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_description.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::robot {

/// A loaded and checked package. Const after loading.
struct RobotPackage {
  std::string dir;  ///< the package folder
  RobotDescription description;
  RobotModel model;
};

/// Loads the package at `path`: a package folder (holding robot.json) or the
/// robot.json file itself. Errors name the file, the field and the problem
/// (kNotFound for a missing folder or file, kInvalidInput otherwise).
Result<RobotPackage> LoadRobotPackage(const std::string& path);

/// The kinematics of `package`'s chain `chain_name` from its base to its tip.
/// kInvalidInput naming robot.json and the chains it has if there is no such
/// chain; the errors of ArmKinematics::Create otherwise.
Result<ArmKinematics> ChainKinematics(const RobotPackage& package, const std::string& chain_name);

/// The package folders directly under `robots_dir` (those holding a
/// robot.json), sorted by name. kNotFound if `robots_dir` is not a folder.
Result<std::vector<std::string>> FindRobotPackages(const std::string& robots_dir);

}  // namespace autograsp::robot
