#pragma once
/// A picture of a reachability map like paper 000's Fig. 4 ("Grab a Mug"):
/// every reachable cell coloured by how well it is reached (red well, blue
/// less well, green badly), seen along the shoulder frame's three axes (top:
/// along -z, front: along +x, side: along +y), each pixel showing the best
/// cell on its line of sight.
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/planning/reachability_map.h"

namespace autograsp::eval {

/// Writes the picture as a PNG at `png_path` (atomically).
Status WriteReachabilityFigure(const planning::ReachabilityMap& map, const std::string& png_path);

}  // namespace autograsp::eval
