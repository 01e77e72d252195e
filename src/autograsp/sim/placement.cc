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
  const auto index = [&](const std::string& name) {
    for (size_t i = 0; i < out.size(); ++i) {
      if (scene.objects[i].name == name) return i;
    }
    return out.size();  // LoadSceneConfig guarantees an earlier object
  };
  for (const SceneObject& o : scene.objects) {
    const PlacementRule& rule = o.placement;
    if (rule.kind == PlacementRule::Kind::kRegion) {
      out.push_back(SampleIn(rule.region, rng));
      continue;
    }
    const size_t a = index(rule.between_a), b = index(rule.between_b);
    PlanarPose p;
    if (a < out.size() && b < out.size()) {
      const double j = rule.jitter_m;
      p.x_m = 0.5 * (out[a].x_m + out[b].x_m) + rng.Uniform(-j, j);
      p.y_m = 0.5 * (out[a].y_m + out[b].y_m) + rng.Uniform(-j, j);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace autograsp::sim
