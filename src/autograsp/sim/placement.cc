#include "autograsp/sim/placement.h"

#include "autograsp/common/rng.h"

namespace autograsp::sim {
namespace {

PlanarPose SampleIn(const PlanarRegion& r, Rng& rng) {
  PlanarPose p;
  p.x_m = rng.Uniform(r.x_min_m, r.x_max_m);
  p.y_m = rng.Uniform(r.y_min_m, r.y_max_m);
  p.yaw_rad = rng.Uniform(r.yaw_min_rad, r.yaw_max_rad);
  return p;
}

}  // namespace

ItemPlacements SampleItemPlacements(const SceneConfig& scene, uint64_t seed) {
  Rng rng(seed);
  ItemPlacements out;
  out.object = SampleIn(scene.object_region, rng);
  out.pad = SampleIn(scene.pad_region, rng);
  const double j = scene.obstacle_jitter_m;
  out.obstacle.x_m = 0.5 * (out.object.x_m + out.pad.x_m) + rng.Uniform(-j, j);
  out.obstacle.y_m = 0.5 * (out.object.y_m + out.pad.y_m) + rng.Uniform(-j, j);
  out.obstacle.yaw_rad = 0;
  return out;
}

}  // namespace autograsp::sim
