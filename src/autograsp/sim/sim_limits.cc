// The safety-limit monitor of a simulated world (LimitMonitorOptions): joint
// ranges and speeds, torque commands beyond the motors' range, contact forces
// on the robot and speed near the table, checked every physics step after
// settling. EVAL ONLY: it reads the simulator's state.
#include <cmath>
#include <cstdio>

#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {
namespace {

const char* NameOr(const mjModel* m, mjtObj type, int id, const char* fallback) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : fallback;
}

}  // namespace

std::string LimitViolation::ToString() const {
  char buf[160];
  std::snprintf(buf, sizeof(buf), ": %.4g > %.4g (first at t = %.3f s)", value, limit, time_s);
  return kind + " at " + where + buf;
}

void SimWorld::Impl::StartLimitMonitor() {
  limits = Limits{};
  if (!options.limits.enabled) return;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    if (m->body_rootid[m->jnt_bodyid[j]] != base_body) continue;
    Limits::Joint lj;
    lj.name = NameOr(m, mjOBJ_JOINT, j, "(unnamed joint)");
    lj.qadr = m->jnt_qposadr[j];
    lj.dadr = m->jnt_dofadr[j];
    lj.limited = m->jnt_limited[j];
    lj.lower = m->jnt_range[2 * j];
    lj.upper = m->jnt_range[2 * j + 1];
    for (const ChainIds& c : chains) {
      const Eigen::VectorXd& vmax = c.description->max_velocity_rad_s;
      for (size_t i = 0; i < c.qadr.size(); ++i) {
        if (c.qadr[i] == lj.qadr && static_cast<Eigen::Index>(i) < vmax.size()) {
          lj.max_velocity = vmax[static_cast<Eigen::Index>(i)];
        }
      }
    }
    limits.joints.push_back(lj);
  }
  // Bodies that a joint outside every chain (a hand joint) moves.
  std::vector<char> chain_dof(static_cast<size_t>(m->nv), 0);
  for (const ChainIds& c : chains) {
    for (int dof : c.dadr) chain_dof[static_cast<size_t>(dof)] = 1;
  }
  const auto moved_by_hand = [&](int body) {
    for (int k = 0; k < m->body_jntnum[body]; ++k) {
      if (!chain_dof[static_cast<size_t>(m->jnt_dofadr[m->body_jntadr[body] + k])]) return true;
    }
    return false;
  };
  for (int g = 0; g < m->ngeom; ++g) {
    int body = m->geom_bodyid[g];
    if (m->body_rootid[body] != base_body) continue;
    limits.robot_geoms.push_back(g);
    // Up to the first body no hand joint moves, relative to the arm.
    for (int b = body; b != base_body && b > 0; b = m->body_parentid[b]) {
      if (moved_by_hand(b)) body = m->body_parentid[b];
    }
    limits.carrier_body.push_back(body);
  }
  limits.active = true;
}

const char* SimWorld::Impl::Limits::KindName(Kind kind) {
  static const char* const kNames[kKinds] = {"joint_position", "joint_velocity", "joint_torque",
                                             "contact_force", "table_speed"};
  return kNames[kind];
}

void SimWorld::Impl::AddViolation(Limits::Kind kind, const std::string& where, double value,
                                  double limit) {
  const std::string name = Limits::KindName(kind);
  const auto key = std::make_pair(name, where);
  auto it = limits.index.find(key);
  if (it == limits.index.end()) {
    limits.index.emplace(key, limits.report.violations.size());
    limits.report.violations.push_back({name, where, d->time, value, limit});
    return;
  }
  LimitViolation& v = limits.report.violations[it->second];
  v.value = std::max(v.value, value);
}

LimitReport SimWorld::Impl::ReadLimits() const {
  LimitReport r = limits.report;
  for (int k = 0; k < Limits::kKinds; ++k) {
    const auto kind = static_cast<Limits::Kind>(k);
    if (limits.checked[k]) r.peak_ratio[Limits::KindName(kind)] = limits.peak_ratio[k];
  }
  return r;
}

void SimWorld::Impl::UpdateLimits() {
  const LimitMonitorOptions& o = options.limits;
  for (const Limits::Joint& j : limits.joints) {
    if (j.limited) {
      const double q = d->qpos[j.qadr];
      const double excess = std::max(j.lower - q, q - j.upper);
      RecordLimit(Limits::kJointPosition, std::max(excess, 0.0),
                  std::max(o.position_tolerance_rad, 1e-12), [&] { return j.name; });
    }
    if (j.max_velocity > 0) {
      RecordLimit(Limits::kJointVelocity, std::abs(d->qvel[j.dadr]),
                  j.max_velocity * (1 + o.velocity_tolerance), [&] { return j.name; });
    }
  }
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const bool r1 = m->body_rootid[b1] == base_body, r2 = m->body_rootid[b2] == base_body;
    if (!r1 && !r2) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    const int robot_body = r1 ? b1 : b2, other = r1 ? b2 : b1;
    RecordLimit(Limits::kContactForce, std::abs(f[0]), o.max_contact_force_N, [&] {
      return std::string(NameOr(m, mjOBJ_BODY, robot_body, "robot")) + " on " +
             NameOr(m, mjOBJ_BODY, other, "(unnamed body)");
    });
  }
  const double zone_top = table_top_z_m + o.table_zone_m;
  for (size_t k = 0; k < limits.robot_geoms.size(); ++k) {
    const int g = limits.robot_geoms[k];
    // Bounding sphere below the zone's top: near the table (conservative).
    if (d->geom_xpos[3 * g + 2] - m->geom_rbound[g] > zone_top) continue;
    mjtNum v[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, limits.carrier_body[k], v, 0);
    const double speed = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    RecordLimit(Limits::kTableSpeed, speed, o.table_zone_speed_m_s, [&] {
      return std::string(NameOr(m, mjOBJ_BODY, m->geom_bodyid[g], "robot"));
    });
  }
}

}  // namespace autograsp::sim
