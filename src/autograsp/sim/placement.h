#pragma once
/// Seeded placement of the scene's items on the table (world frame W).
#include <cstdint>
#include <vector>

#include "autograsp/sim/scene_config.h"

namespace autograsp::sim {

/// An item's centre on the table plane and its yaw about W z (m, rad).
struct PlanarPose {
  double x_m = 0;      ///< W x of the centre, m
  double y_m = 0;      ///< W y of the centre, m
  double yaw_rad = 0;  ///< rotation about W z, rad
};

/// Where each of the scene's objects goes in one trial, in scene order
/// (SceneConfig::objects): kRegion objects uniform in their region (x, then
/// y, then yaw), kBetween objects at the midpoint of the two named ones plus
/// a uniform offset in [-jitter_m, jitter_m] in x and then in y, yaw 0. The
/// same seed gives the same placements.
std::vector<PlanarPose> SampleObjectPlacements(const SceneConfig& scene, uint64_t seed);

}  // namespace autograsp::sim
