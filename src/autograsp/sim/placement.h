#pragma once
/// Seeded draws of the scene's objects: their sizes and places on the table
/// (world frame W), checked and redrawn as the scene's generator says.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "autograsp/common/rng.h"
#include "autograsp/common/status.h"
#include "autograsp/sim/scene_config.h"

namespace autograsp::sim {

/// An item's centre on the table plane and its yaw about W z (m, rad).
struct PlanarPose {
  double x_m = 0;      ///< W x of the centre, m
  double y_m = 0;      ///< W y of the centre, m
  double yaw_rad = 0;  ///< rotation about W z, rad
};

/// One object of a draw.
struct DrawnObject {
  PlanarPose pose;
  /// Full extents x, y, z of its box, m: drawn (SceneObject::has_size_range)
  /// or the geom's own (filled in by the caller before the checks).
  double size_m[3] = {0, 0, 0};
  bool resized = false;  ///< the size was drawn
};

/// Checks a whole draw (scene order); returns the reason class of a rejection
/// ("off the table", "out of reach: red_box", ...) or "" to accept it.
using DrawCheck = std::function<std::string(const std::vector<DrawnObject>&)>;

/// What the generator drew and what it threw away.
struct SceneDraw {
  std::vector<DrawnObject> objects;     ///< scene order
  int draws = 0;                        ///< draws made, the accepted one included
  std::map<std::string, int> rejected;  ///< rejected draws by reason
};

/// Where each of the scene's objects goes in one draw, in scene order
/// (SceneConfig::objects): kRegion objects uniform in their region (x, then
/// y, then yaw), kBetween objects on or beside the segment between the two
/// named ones (PlacementRule), yaw 0. The same seed gives the same placements.
/// `geom_size_m` (scene order, full extents) is the size of objects without a
/// drawn size; a drawn one draws x, y, z after the places.
std::vector<DrawnObject> DrawObjects(const SceneConfig& scene,
                                     const std::vector<std::array<double, 3>>& geom_size_m,
                                     Rng& rng);

/// Up to scene.generator.max_draws draws from one stream seeded by `seed`;
/// the first draw that passes the footprint-gap rule (generator.min_gap_m)
/// and `check` is returned with the count of rejections by reason. The first
/// draw is the one DrawObjects gives, so a scene without checks draws as
/// before the generator existed. kNoSolution naming the scene file and the
/// rejection counts when every draw fails.
Result<SceneDraw> DrawScene(const SceneConfig& scene,
                            const std::vector<std::array<double, 3>>& geom_size_m, uint64_t seed,
                            const DrawCheck& check);

/// Smallest distance between two drawn footprints' bounding circles (half the
/// x-y diagonal each), m; negative when they overlap.
double FootprintGap(const DrawnObject& a, const DrawnObject& b);

}  // namespace autograsp::sim
