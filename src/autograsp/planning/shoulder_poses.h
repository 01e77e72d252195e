#pragma once
/// The shoulder positions a robot can take (paper 000 Fig. 4 right: sit,
/// stand, lean left, lean right) as poses of a reachability map's shoulder
/// frame S in the robot's base frame B. They come from the robot's package:
/// the chain whose tip is the mapped arm's root body (nao_like's "torso"
/// chain) and its named poses (robot.json "poses").
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning {

struct ShoulderPose {
  std::string name;               ///< the pose's name in robot.json
  Eigen::VectorXd q;              ///< the carrying chain's joint values
  Pose X_B_S = Pose::Identity();  ///< the map's shoulder frame in B, m
};

/// The shoulder poses for `map` on `package`, sorted by name. If no chain
/// ends at the arm chain's root body and that body is the base (an arm on a
/// fixed base), one pose named "fixed". kInvalidInput if the map's chain is
/// not in the package, the arm's root is neither carried nor the base, or the
/// carrying chain does not start at the base body or has no named poses.
Result<std::vector<ShoulderPose>> ShoulderPoses(const robot::RobotPackage& package,
                                                const ReachabilityMap& map);

}  // namespace autograsp::planning
