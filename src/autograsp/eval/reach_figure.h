#pragma once
/// A picture of a reachability map like paper 000's Fig. 4 ("Grab a Mug"):
/// cells coloured by how well they are reached (red well, blue less well,
/// green badly). Left: two slices of the map through the shoulder (the
/// horizontal one, S z = 0, and the vertical one along the arm's forward
/// axis, S y = 0). Right, when shoulder poses are given (Fig. 4 right): the
/// union of the map placed at every pose, in the robot's base frame B, seen
/// from above and from the side, each pixel the best cell on its line of
/// sight.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/planning/shoulder_poses.h"

namespace autograsp::eval {

/// Writes the picture as a PNG at `png_path` (atomically).
Status WriteReachabilityFigure(const planning::ReachabilityMap& map,
                               const std::vector<planning::ShoulderPose>& poses,
                               const std::string& png_path);

}  // namespace autograsp::eval
