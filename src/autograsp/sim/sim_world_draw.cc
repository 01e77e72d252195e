/// SimWorld::Impl::DrawScene: the scene generator's draws, their table and
/// reach checks, and the resized geoms (sim_world_internal.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/math/convex_hull.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {
namespace {

/// Does the manipulator reach tool pose X_BG (by IK from q_seed, inside the
/// limits by `margin`)? The solution becomes the next seed.
bool Reaches(const robot::ArmKinematics& arm, const Pose& X_BG, double margin,
             Eigen::VectorXd* q_seed) {
  robot::IkOptions ik;
  ik.restarts = 8;
  Result<robot::IkSolution> s = robot::SolveIk(arm, X_BG, *q_seed, ik);
  if (!s.ok()) return false;
  for (int i = 0; i < arm.num_joints(); ++i) {
    const double lo = arm.lower_limits()[i], hi = arm.upper_limits()[i];
    if (std::isfinite(lo) && s->q[i] - lo < margin) return false;
    if (std::isfinite(hi) && hi - s->q[i] < margin) return false;
  }
  *q_seed = s->q;
  return true;
}

/// Tool pointing down (G z = -W z) with G x along `yaw` about W z, in W.
Mat3 ToolDown(double yaw) {
  const Vec3 x(std::cos(yaw), std::sin(yaw), 0), z(0, 0, -1);
  Mat3 R;
  R << x, z.cross(x), z;
  return R;
}

}  // namespace

Status SimWorld::Impl::DrawScene(uint64_t seed) {
  Impl& w = *this;
  const SceneConfig& s = w.scene;
  std::vector<std::array<double, 3>> geom_size(w.objects.size());
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const Vec3 h = GeomHalfExtents(w.m, w.objects[i].geom);
    geom_size[i] = {2 * h.x(), 2 * h.y(), 2 * h.z()};
    if (s.objects[i].has_size_range && w.m->geom_type[w.objects[i].geom] != mjGEOM_BOX) {
      return InvalidInput("scene file " + s.json_path + ": field 'objects[" + std::to_string(i) +
                          "].size_m': object " + s.objects[i].name +
                          " is not a box geom; only boxes are resized");
    }
  }
  // The table top's rectangle (level: checked by the caller) in W.
  const int tg = w.table_top_geom;
  const Vec3 table_c(w.d->geom_xpos + 3 * tg);
  const Mat3 table_R = RowMajor(w.d->geom_xmat + 9 * tg);
  const Vec3 table_h = GeomHalfExtents(w.m, tg);
  // The manipulator, as its description gives it (the nominal robot).
  const robot::RobotDescription& rd = w.robot->description;
  std::optional<robot::ArmKinematics> arm;
  bool needs_reach = false;
  for (const SceneObject& o : s.objects) {
    needs_reach = needs_reach || !o.placement.reach_above_table_m.empty() ||
                  !o.placement.reach_above_top_m.empty();
  }
  if (needs_reach) {
    Result<robot::ArmKinematics> a =
        robot::ArmKinematics::Create(w.robot->model, rd.manipulator_chain().base, rd.tool_frame);
    if (!a.ok()) return a.status();
    arm = std::move(a).value();
  }
  const int base = w.base_body;
  const Pose X_WB = MakePose(RowMajor(w.d->xmat + 9 * base), Vec3(w.d->xpos + 3 * base));
  const Pose X_BW = X_WB.inverse();
  const Eigen::VectorXd q_home = rd.manipulator_chain().home_q;
  const double margin = s.generator.reach_joint_margin_rad;
  // The cameras the objects must be seen by, as they are mounted now (home
  // posture, this instance's mounts).
  struct View {
    std::string name;
    Pose X_CW;  ///< world in the OpenCV optical frame
    double f = 0;
  };
  std::vector<View> views;
  for (const std::string& role : s.generator.visible_in) {
    auto it = rd.camera_roles.find(role);
    const int index = it == rd.camera_roles.end() ? -1 : [&] {
      for (size_t k = 0; k < w.camera_names.size(); ++k) {
        if (w.camera_names[k] == it->second) return static_cast<int>(k);
      }
      return -1;
    }();
    if (index < 0) {
      return InvalidInput("scene file " + s.json_path + ": field 'generator.visible_in': '" + role +
                          "' is not a camera role of robot " + rd.name + " (" + rd.path + ")");
    }
    const int c = w.camera_ids[index];
    const Mat3 R_W_C = RowMajor(w.d->cam_xmat + 9 * c) * Eigen::Vector3d(1, -1, -1).asDiagonal();
    const Pose X_WC = MakePose(R_W_C, Vec3(w.d->cam_xpos + 3 * c));
    views.push_back({it->second, X_WC.inverse(),
                     0.5 * s.image_height / std::tan(0.5 * w.m->cam_fovy[c] * M_PI / 180.0)});
  }
  const double px_margin = s.generator.visible_margin_px;
  const double max_hidden_share = s.generator.max_hidden_share;

  const DrawCheck check = [&](const std::vector<DrawnObject>& objects) -> std::string {
    if (!s.generator.enabled) return "";
    for (size_t i = 0; i < objects.size(); ++i) {
      const DrawnObject& o = objects[i];
      // Footprint (bounding circle) inside the table top.
      const Vec3 p_T = table_R.transpose() * (Vec3(o.pose.x_m, o.pose.y_m, table_c.z()) - table_c);
      const double r = 0.5 * std::hypot(o.size_m[0], o.size_m[1]);
      if (std::fabs(p_T.x()) + r > table_h.x() || std::fabs(p_T.y()) + r > table_h.y()) {
        return "off the table: " + s.objects[i].name;
      }
    }
    // Per camera: every box's points (a 3 x 3 x 3 grid over it: corners,
    // edge and face centres, centre) in pixels with their depths.
    const size_t n = objects.size();
    std::vector<std::vector<double>> hidden_share(n, std::vector<double>(views.size(), 0.0));
    for (size_t c = 0; c < views.size(); ++c) {
      const View& v = views[c];
      std::vector<std::vector<Eigen::Vector3d>> uvz(n);  // u, v, depth
      for (size_t i = 0; i < n; ++i) {
        const DrawnObject& o = objects[i];
        const Mat3 R = ToolDown(o.pose.yaw_rad) * Eigen::Vector3d(1, -1, -1).asDiagonal();
        const Vec3 centre(o.pose.x_m, o.pose.y_m, w.table_top_z_m + o.size_m[2] / 2);
        for (int k = 0; k < 27; ++k) {
          const Vec3 p_O((k % 3 - 1) * 0.5 * o.size_m[0], (k / 3 % 3 - 1) * 0.5 * o.size_m[1],
                         (k / 9 - 1) * 0.5 * o.size_m[2]);
          const Vec3 p_C = v.X_CW * (centre + R * p_O);
          const double u = v.f * p_C.x() / p_C.z() + 0.5 * s.image_width - 0.5;
          const double vv = v.f * p_C.y() / p_C.z() + 0.5 * s.image_height - 0.5;
          if (p_C.z() <= 0 || u < px_margin || vv < px_margin ||
              u > s.image_width - 1 - px_margin || vv > s.image_height - 1 - px_margin) {
            return "out of view of " + v.name + ": " + s.objects[i].name;
          }
          uvz[i].emplace_back(u, vv, p_C.z());
        }
      }
      // The share of each box's points behind another box's silhouette
      // (inside its projected hull, farther than that box's nearest point).
      for (size_t j = 0; j < n; ++j) {
        std::vector<Eigen::Vector2d> pts;
        double nearest = 1e300;
        for (const Eigen::Vector3d& q : uvz[j]) {
          pts.push_back(q.head<2>());
          nearest = std::min(nearest, q.z());
        }
        const std::vector<Eigen::Vector2d> hull = ConvexHull(pts);
        for (size_t i = 0; i < n; ++i) {
          if (i == j) continue;
          int behind = 0;
          for (const Eigen::Vector3d& q : uvz[i]) {
            behind += q.z() > nearest && InsideConvexPolygon(hull, q.head<2>()) ? 1 : 0;
          }
          hidden_share[i][c] = std::max(hidden_share[i][c], behind / 27.0);
        }
      }
    }
    // The stack locates an item hidden in one camera from the other and the
    // table plane; it has no step that moves a camera to look again.
    if (views.size() >= 2) {
      for (size_t i = 0; i < n; ++i) {
        const double a = hidden_share[i][0], b = hidden_share[i][1];
        if ((a > 0 && b > 0) || std::max(a, b) > max_hidden_share) {
          return "hidden in the stereo views: " + s.objects[i].name;
        }
      }
    }
    if (!arm) return "";
    for (size_t i = 0; i < objects.size(); ++i) {
      const PlacementRule& rule = s.objects[i].placement;
      if (rule.reach_above_table_m.empty() && rule.reach_above_top_m.empty()) continue;
      const DrawnObject& o = objects[i];
      std::vector<double> heights = rule.reach_above_table_m;
      for (double h : rule.reach_above_top_m) heights.push_back(h + o.size_m[2]);
      const bool own_yaw = rule.kind == PlacementRule::Kind::kRegion &&
                           rule.region.yaw_max_rad > rule.region.yaw_min_rad;
      std::vector<double> yaws;
      if (own_yaw) {
        yaws = {o.pose.yaw_rad, o.pose.yaw_rad + M_PI};
      } else {
        for (int k = 0; k < 4; ++k) {
          yaws.push_back(k * M_PI / 4);
          yaws.push_back(k * M_PI / 4 + M_PI);
        }
      }
      const double z_top = w.table_top_z_m;
      bool reached = false;
      for (double yaw : yaws) {
        Eigen::VectorXd q = q_home;
        bool all = true;
        for (double h : heights) {
          const Pose X_WG = MakePose(ToolDown(yaw), Vec3(o.pose.x_m, o.pose.y_m, z_top + h));
          if (!Reaches(*arm, X_BW * X_WG, margin, &q)) {
            all = false;
            break;
          }
        }
        if (all) {
          reached = true;
          break;
        }
      }
      if (!reached) return "out of reach: " + s.objects[i].name;
    }
    return "";
  };
  Result<SceneDraw> draw = sim::DrawScene(s, geom_size, seed, check);
  if (!draw.ok()) return draw.status();
  w.scene_draw = std::move(draw).value();
  w.placements.clear();
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const DrawnObject& o = w.scene_draw.objects[i];
    w.placements.push_back(o.pose);
    if (!o.resized) continue;
    const int g = w.objects[i].geom, b = w.objects[i].body;
    const double x = o.size_m[0], y = o.size_m[1], z = o.size_m[2];
    w.m->geom_size[3 * g + 0] = x / 2;
    w.m->geom_size[3 * g + 1] = y / 2;
    w.m->geom_size[3 * g + 2] = z / 2;
    w.m->geom_rbound[g] = 0.5 * std::sqrt(x * x + y * y + z * z);
    // The body's inertia about its centre: a solid box of its current mass
    // (the geom is the body's only one, at its origin).
    const double mass = w.m->body_mass[b];
    w.m->body_inertia[3 * b + 0] = mass / 12 * (y * y + z * z);
    w.m->body_inertia[3 * b + 1] = mass / 12 * (x * x + z * z);
    w.m->body_inertia[3 * b + 2] = mass / 12 * (x * x + y * y);
  }
  return Status::Ok();
}

}  // namespace autograsp::sim
