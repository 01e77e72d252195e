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

std::vector<PlanarPose> SampleObjectPlacements(const SceneConfig& scene, uint64_t seed) {
  Rng rng(seed);
  std::vector<PlanarPose> out;
  for (const SceneObject& o : scene.objects) {
    const PlacementRule& rule = o.placement;
    if (rule.kind == PlacementRule::Kind::kRegion) {
      out.push_back(SampleIn(rule.region, rng));
      continue;
    }
    // LoadSceneConfig guarantees both are listed (and so placed) before.
    const int a = scene.ObjectIndex(rule.between_a), b = scene.ObjectIndex(rule.between_b);
    PlanarPose p;
    if (a >= 0 && b >= 0 && a < static_cast<int>(out.size()) && b < static_cast<int>(out.size())) {
      const double j = rule.jitter_m;
      p.x_m = 0.5 * (out[a].x_m + out[b].x_m) + rng.Uniform(-j, j);
      p.y_m = 0.5 * (out[a].y_m + out[b].y_m) + rng.Uniform(-j, j);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace autograsp::sim
