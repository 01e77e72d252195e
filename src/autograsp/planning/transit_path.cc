#include "autograsp/planning/transit_path.h"

#include <algorithm>
#include <cmath>

#include "autograsp/planning/cartesian_segments.h"

namespace autograsp::planning {

Status TransitOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("TransitOptions: " + m); };
  for (const auto& [name, v] :
       {std::pair{"hand_radius_m", hand_radius_m}, std::pair{"hand_below_m", hand_below_m},
        std::pair{"clearance_m", clearance_m}}) {
    if (!(v >= 0) || !std::isfinite(v))
      return bad(std::string(name) + " must be finite and >= 0 m");
  }
  for (const auto& [name, v] :
       {std::pair{"sample_step_m", sample_step_m}, std::pair{"max_speed_mps", max_speed_mps},
        std::pair{"max_angular_speed_radps", max_angular_speed_radps},
        std::pair{"min_duration_s", min_duration_s}}) {
    if (!(v > 0) || !std::isfinite(v)) return bad(std::string(name) + " must be finite and > 0");
  }
  return Status::Ok();
}

bool HandOverlaps(const Vec3& p, const TransitObstacle& o, const TransitOptions& options) {
  const double horizontal = (p.head<2>() - o.p_center.head<2>()).norm();
  const double top = o.p_center.z() + o.height_m / 2;
  return horizontal < o.footprint_radius_m + options.hand_radius_m &&
         p.z() - options.hand_below_m < top + options.clearance_m;
}

Result<TransitPlan> TransitPath(const std::string& name, const Pose& X_start, const Pose& X_goal,
                                const std::vector<TransitObstacle>& obstacles,
                                const TransitOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!IsFinite(X_start) || !IsFinite(X_goal)) {
    return InvalidInput("TransitPath '" + name + "': the start or goal pose is not finite");
  }
  const Vec3 a = X_start.translation(), b = X_goal.translation();
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).norm() / options.sample_step_m)));
  TransitPlan plan;
  double top_needed = -1e300;
  for (const TransitObstacle& o : obstacles) {
    if (!o.p_center.allFinite() || !(o.footprint_radius_m >= 0) || !(o.height_m >= 0)) {
      return InvalidInput("TransitPath '" + name + "': obstacle " + o.name +
                          " has a non-finite centre or a negative size");
    }
    if (HandOverlaps(a, o, options) || HandOverlaps(b, o, options)) continue;
    bool hit = false;
    for (int k = 1; k < steps && !hit; ++k) hit = HandOverlaps(a + (b - a) * k / steps, o, options);
    if (!hit) continue;
    plan.avoided.push_back(o.name);
    top_needed = std::max(top_needed, o.p_center.z() + o.height_m / 2);
  }
  auto duration = [&](const Pose& x0, const Pose& x1) {
    return MinJerkDuration(x0, x1, options.max_speed_mps, options.max_angular_speed_radps,
                           options.min_duration_s);
  };
  plan.path = CartesianPath(X_start);
  if (plan.avoided.empty()) {
    AG_RETURN_IF_ERROR(plan.path.AppendLine(name, X_goal, duration(X_start, X_goal)));
    return plan;
  }
  // Across at the height where the hand's lowest point clears the tallest
  // obstacle in the way (never below the start or the goal).
  plan.via_height_m =
      std::max({a.z(), b.z(), top_needed + options.clearance_m + options.hand_below_m + 1e-3});
  Pose up = X_start, over = X_goal;
  up.translation().z() = plan.via_height_m;
  over.translation().z() = plan.via_height_m;
  // A start or goal already at the via height has no vertical leg.
  if (plan.via_height_m - a.z() > 1e-6) {
    AG_RETURN_IF_ERROR(plan.path.AppendLine(name + "_up", up, duration(X_start, up)));
  }
  AG_RETURN_IF_ERROR(plan.path.AppendLine(name + "_across", over, duration(up, over)));
  if (plan.via_height_m - b.z() > 1e-6) {
    AG_RETURN_IF_ERROR(plan.path.AppendLine(name + "_down", X_goal, duration(over, X_goal)));
  }
  return plan;
}

}  // namespace autograsp::planning
