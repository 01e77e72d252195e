#pragma once
/// Seeded placement of the scene's items on the table (world frame W).
#include <cstdint>

#include "autograsp/sim/scene_config.h"

namespace autograsp::sim {

/// An item's centre on the table plane and its yaw about W z (m, rad).
struct PlanarPose {
  double x_m = 0;      ///< W x of the centre, m
  double y_m = 0;      ///< W y of the centre, m
  double yaw_rad = 0;  ///< rotation about W z, rad
};

/// Where the object, the obstacle and the pad go in one trial.
struct ItemPlacements {
  PlanarPose object;    ///< yaw of its major axis (body x)
  PlanarPose obstacle;  ///< yaw 0
  PlanarPose pad;
};

/// Samples placements from the scene's regions: object and pad uniform in their
/// regions; the obstacle at the midpoint of object and pad plus a uniform offset
/// in [-obstacle_jitter_m, obstacle_jitter_m] in x and in y. The same seed gives
/// the same placements.
ItemPlacements SampleItemPlacements(const SceneConfig& scene, uint64_t seed);

}  // namespace autograsp::sim
