#include "autograsp/planning/grasp_rules.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace autograsp::planning {

Status GraspRule::Check() const {
  if (!p_O.allFinite() || !d_O.allFinite() || !(d_O.norm() > 1e-9))
    return InvalidInput("grasp rule '" + name + "': p_O and d_O must be finite, d_O non-zero");
  if (!(max_angle_rad > 0 && max_angle_rad <= M_PI))
    return InvalidInput("grasp rule '" + name + "': max_angle_rad must be in (0, pi]");
  return Status::Ok();
}

std::vector<GraspRule> MugGraspRules(double radius_m, double height_m, double palm_clearance_m,
                                     double handle_reach_m) {
  std::vector<GraspRule> rules;
  const double z = height_m / 2;
  for (int deg = 0; deg < 360; deg += 30) {
    // Angle of the hand about the axis, from the handle (+x).
    if (deg < 45 || deg > 315) continue;
    const double a = deg * M_PI / 180;
    const Vec3 out(std::cos(a), std::sin(a), 0);
    GraspRule r;
    r.name = "body_" + std::to_string(deg);
    r.p_O = (radius_m + palm_clearance_m) * out + Vec3(0, 0, z);
    r.d_O = -out;
    r.max_angle_rad = 25 * M_PI / 180;
    rules.push_back(r);
  }
  GraspRule handle;
  handle.name = "handle";
  handle.p_O = Vec3(radius_m + handle_reach_m, 0, z);
  handle.d_O = -Vec3::UnitX();
  handle.max_angle_rad = 30 * M_PI / 180;
  rules.push_back(handle);
  return rules;
}

Result<std::vector<GraspMatch>> RankGraspRules(const ReachabilityMap& map,
                                               const std::vector<ShoulderPose>& poses,
                                               const std::vector<GraspRule>& rules,
                                               const Pose& X_B_O) {
  if (!X_B_O.matrix().allFinite()) return InvalidInput("MatchGraspRules: X_B_O is not finite");
  for (const GraspRule& r : rules)
    if (Status s = r.Check(); !s.ok()) return s;
  const ReachGrid& g = map.grid;
  std::vector<GraspMatch> matches;
  for (size_t pi = 0; pi < poses.size(); ++pi) {
    const Pose X_S_O = poses[pi].X_B_S.inverse() * X_B_O;
    for (size_t ri = 0; ri < rules.size(); ++ri) {
      const GraspRule& rule = rules[ri];
      const Vec3 p_S = X_S_O * rule.p_O;
      std::array<int, 3> ijk;
      if (!g.CellOf(p_S, &ijk)) continue;
      const int cell = g.Index(ijk[0], ijk[1], ijk[2]);
      const DirectionSet& set = g.cells[cell];
      if (set.empty()) continue;
      const Vec3 centre_S = (X_S_O.linear() * rule.d_O).normalized();
      const double cos_max = std::cos(rule.max_angle_rad);
      int best_k = -1;
      double best_cos = -2;
      for (int k = 0; k < static_cast<int>(g.directions_S.size()); ++k) {
        if (!set.test(k)) continue;
        const double c = g.directions_S[k].dot(centre_S);
        if (c >= cos_max && c > best_cos) {
          best_cos = c;
          best_k = k;
        }
      }
      if (best_k < 0) continue;
      const double angle = std::acos(std::min(1.0, best_cos));
      const ReachQuality q = map.quality[cell];
      GraspMatch m;
      m.rule = static_cast<int>(ri);
      m.pose = static_cast<int>(pi);
      m.cell = cell;
      m.direction = best_k;
      m.p_S = p_S;
      m.d_S = g.directions_S[best_k];
      m.quality = q;
      m.angle_rad = angle;
      m.score = static_cast<int>(q) + (1 - angle / rule.max_angle_rad);
      matches.push_back(m);
    }
  }
  if (matches.empty()) {
    std::ostringstream os;
    os << "no grasp rule matches the reachability map for the object at ("
       << X_B_O.translation().transpose() << ") m in B at any of " << poses.size()
       << " shoulder poses";
    return NoSolution(os.str());
  }
  // Best first; equal scores keep the rule-major order they were found in.
  std::stable_sort(matches.begin(), matches.end(), [](const GraspMatch& a, const GraspMatch& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.rule != b.rule ? a.rule < b.rule : a.pose < b.pose;
  });
  return matches;
}

Result<GraspMatch> MatchGraspRules(const ReachabilityMap& map,
                                   const std::vector<ShoulderPose>& poses,
                                   const std::vector<GraspRule>& rules, const Pose& X_B_O) {
  auto ranked = RankGraspRules(map, poses, rules, X_B_O);
  if (!ranked.ok()) return ranked.status();
  return ranked->front();
}

}  // namespace autograsp::planning
