#include "autograsp/sim/placement.h"

#include <cmath>
#include <sstream>

namespace autograsp::sim {
namespace {

PlanarPose SampleIn(const PlanarRegion& r, Rng& rng) {
  PlanarPose p;
  p.x_m = rng.Uniform(r.x_min_m, r.x_max_m);
  p.y_m = rng.Uniform(r.y_min_m, r.y_max_m);
  p.yaw_rad = rng.Uniform(r.yaw_min_rad, r.yaw_max_rad);
  return p;
}

/// U[lo, hi], drawing nothing for a fixed value (so scenes written before a
/// field existed keep their streams).
double Draw(double lo, double hi, Rng& rng) { return lo == hi ? lo : rng.Uniform(lo, hi); }

}  // namespace

std::vector<DrawnObject> DrawObjects(const SceneConfig& scene,
                                     const std::vector<std::array<double, 3>>& geom_size_m,
                                     Rng& rng) {
  std::vector<DrawnObject> out;
  out.reserve(scene.objects.size());
  for (const SceneObject& o : scene.objects) {
    const PlacementRule& rule = o.placement;
    DrawnObject d;
    if (rule.kind == PlacementRule::Kind::kRegion) {
      d.pose = SampleIn(rule.region, rng);
    } else {
      // LoadSceneConfig guarantees both are listed (and so placed) before.
      const int a = scene.ObjectIndex(rule.between_a), b = scene.ObjectIndex(rule.between_b);
      if (a >= 0 && b >= 0 && a < static_cast<int>(out.size()) &&
          b < static_cast<int>(out.size())) {
        const PlanarPose& pa = out[a].pose;
        const PlanarPose& pb = out[b].pose;
        const double s = Draw(rule.along_min, rule.along_max, rng);
        const double off = Draw(rule.off_line_min_m, rule.off_line_max_m, rng);
        const double dx = pb.x_m - pa.x_m, dy = pb.y_m - pa.y_m;
        const double len = std::hypot(dx, dy);
        const double nx = len > 0 ? -dy / len : 0, ny = len > 0 ? dx / len : 0;
        const double j = rule.jitter_m;
        // (1 - s) a + s b: for s = 0.5 exactly the midpoint 0.5 (a + b).
        d.pose.x_m = (1 - s) * pa.x_m + s * pb.x_m + off * nx + rng.Uniform(-j, j);
        d.pose.y_m = (1 - s) * pa.y_m + s * pb.y_m + off * ny + rng.Uniform(-j, j);
      }
    }
    out.push_back(d);
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    for (int k = 0; k < 3; ++k) {
      out[i].size_m[k] = i < geom_size_m.size() ? geom_size_m[i][k] : 0.0;
    }
    if (!o.has_size_range) continue;
    out[i].resized = true;
    for (int k = 0; k < 3; ++k) {
      out[i].size_m[k] = Draw(o.size_range.lo_m[k], o.size_range.hi_m[k], rng);
    }
  }
  return out;
}

double FootprintGap(const DrawnObject& a, const DrawnObject& b) {
  const double ra = 0.5 * std::hypot(a.size_m[0], a.size_m[1]);
  const double rb = 0.5 * std::hypot(b.size_m[0], b.size_m[1]);
  return std::hypot(a.pose.x_m - b.pose.x_m, a.pose.y_m - b.pose.y_m) - ra - rb;
}

Result<SceneDraw> DrawScene(const SceneConfig& scene,
                            const std::vector<std::array<double, 3>>& geom_size_m, uint64_t seed,
                            const DrawCheck& check) {
  Rng rng(seed);
  SceneDraw draw;
  const double gap = scene.generator.min_gap_m;
  for (int k = 0; k < scene.generator.max_draws; ++k) {
    std::vector<DrawnObject> objects = DrawObjects(scene, geom_size_m, rng);
    ++draw.draws;
    std::string reason;
    if (gap > 0) {
      for (size_t i = 0; i < objects.size() && reason.empty(); ++i) {
        for (size_t j = i + 1; j < objects.size() && reason.empty(); ++j) {
          if (FootprintGap(objects[i], objects[j]) < gap) {
            reason = "too close: " + scene.objects[i].name + ", " + scene.objects[j].name;
          }
        }
      }
    }
    if (reason.empty() && check) reason = check(objects);
    if (reason.empty()) {
      draw.objects = std::move(objects);
      return draw;
    }
    ++draw.rejected[reason];
  }
  std::ostringstream os;
  os << "scene file " << scene.json_path << ": field 'generator.max_draws': no draw of "
     << draw.draws << " passed the checks (rejected:";
  for (const auto& [reason, n] : draw.rejected) os << " " << reason << " x" << n << ";";
  os << ")";
  return NoSolution(os.str());
}

}  // namespace autograsp::sim
