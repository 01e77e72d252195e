// The simulated multi-finger hand: per-finger motors, coupled joints and the
// breakaway clutch (BH8 TorqueSwitch-like), strain gauges and finger contacts.
#include <algorithm>
#include <cmath>
#include <vector>

#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {
namespace internal {

SimMultiFingerHand::SimMultiFingerHand(SimWorld::Impl& world, const SensorStreamOptions& stream)
    : StreamedDriver(world, stream) {}

const std::string& SimMultiFingerHand::name() const { return w_.multi.description->name; }

robot::ControlMode SimMultiFingerHand::control_mode() const {
  return w_.multi.description->control;
}

const std::vector<std::string>& SimMultiFingerHand::actuator_names() const {
  return w_.multi.actuator_names;
}

const std::vector<std::string>& SimMultiFingerHand::joint_names() const {
  return w_.multi.joint_names;
}

void SimMultiFingerHand::CommandActuators(robot::ControlMode mode, const Eigen::VectorXd& values) {
  const MultiHandIds& h = w_.multi;
  CheckCommand("SimWorld hand " + name(), control_mode(), mode, h.actuators.size(), values);
  const int dead = w_.options.faults.dead_hand_actuator;  // a dead motor gives no force
  for (size_t i = 0; i < h.actuators.size(); ++i) {
    w_.d->ctrl[h.actuators[i]] =
        static_cast<int>(i) == dead
            ? 0.0
            : ClipToCtrlRange(w_.m, h.actuators[i], values[static_cast<int>(i)]);
  }
}

void SimMultiFingerHand::Sample(Rng& rng) {
  const MultiHandIds& h = w_.multi;
  const mjModel* m = w_.m;
  mjData* d = w_.d;
  robot::HandState s;
  s.stamp_s = d->time;
  const int nj = static_cast<int>(h.joint_names.size());
  s.q.resize(nj);
  s.qd.resize(nj);
  int j = 0;
  for (const FingerIds& f : h.fingers) {
    for (size_t k = 0; k < f.qadr.size(); ++k, ++j) {
      s.q[j] = d->qpos[f.qadr[k]];
      s.qd[j] = d->qvel[f.dadr[k]];
    }
  }
  if (h.spread_qadr >= 0) {
    s.q[j] = d->qpos[h.spread_qadr];
    s.qd[j] = d->qvel[h.spread_dadr];
  }
  s.actuator_effort = Eigen::Map<const Eigen::VectorXd>(h.applied.data(),
                                                        static_cast<int>(h.applied.size()));
  s.finger_contact.assign(h.fingers.size(), 0);
  for (size_t f = 0; f < h.fingers.size(); ++f) {
    for (int body : h.fingers[f].body) {
      if (TouchesOutsideRobot(w_, body)) s.finger_contact[f] = 1;
    }
  }
  // Strain gauges: the drive's torque on the gauged joint = its actuator
  // (tendon) share plus the coupling constraints' force on it.
  const bool gauged = std::any_of(h.fingers.begin(), h.fingers.end(),
                                  [](const FingerIds& f) { return f.strain_dof >= 0; });
  if (gauged) {
    s.strain_Nm = Eigen::VectorXd::Zero(static_cast<int>(h.fingers.size()));
    std::vector<mjtNum> f_eq(static_cast<size_t>(d->nefc), 0.0), tau(static_cast<size_t>(m->nv));
    for (size_t f = 0; f < h.fingers.size(); ++f) {
      const FingerIds& finger = h.fingers[f];
      if (finger.strain_dof < 0) continue;
      std::fill(f_eq.begin(), f_eq.end(), 0.0);
      for (int r = 0; r < d->nefc; ++r) {
        if (d->efc_type[r] == mjCNSTR_EQUALITY &&
            std::find(finger.couplings.begin(), finger.couplings.end(), d->efc_id[r]) !=
                finger.couplings.end()) {
          f_eq[static_cast<size_t>(r)] = d->efc_force[r];
        }
      }
      if (d->nefc > 0) mj_mulJacTVec(m, d, tau.data(), f_eq.data());
      s.strain_Nm[static_cast<int>(f)] =
          d->qfrc_actuator[finger.strain_dof] + (d->nefc > 0 ? tau[finger.strain_dof] : 0.0);
    }
  }
  stream_.Push(std::move(s), d->time, rng);
}

}  // namespace internal

void SimWorld::Impl::UpdateBreakaway() {
  if (!multi.description || !multi.description->breakaway) return;
  const double dt = m->opt.timestep;
  for (FingerIds& f : multi.fingers) {
    if (f.couplings.empty()) continue;
    const double effort = d->actuator_force[f.act];
    if (!f.broken_away) {
      const bool stopped = std::fabs(d->qvel[f.dadr[0]]) < 0.05;
      if (effort > 0 && stopped && internal::TouchesOutsideRobot(*this, f.body[0])) {
        f.broken_away = true;
        for (int e : f.couplings) m->eq_active[e] = 0;
      }
      continue;
    }
    if (effort >= 0) continue;
    // Opening: couple again where the joints are, then return to the model's offset.
    for (size_t c = 0; c < f.couplings.size(); ++c) {
      const int e = f.couplings[c];
      mjtNum* poly = m->eq_data + e * mjNEQDATA;
      const int j1 = m->eq_obj1id[e], j2 = m->eq_obj2id[e];
      const double y = d->qpos[m->jnt_qposadr[j1]] - m->qpos0[m->jnt_qposadr[j1]];
      const double x = d->qpos[m->jnt_qposadr[j2]] - m->qpos0[m->jnt_qposadr[j2]];
      double rest = 0, xp = x;
      for (int k = 1; k < 5; ++k, xp *= x) rest += poly[k] * xp;
      poly[0] = y - rest;
      m->eq_active[e] = 1;
    }
    f.broken_away = false;
  }
  // Opening, coupled fingers return to the model's offsets (one step's worth).
  for (FingerIds& f : multi.fingers) {
    if (f.broken_away || f.act < 0 || d->actuator_force[f.act] >= 0) continue;
    for (size_t c = 0; c < f.couplings.size(); ++c) {
      mjtNum& a0 = m->eq_data[f.couplings[c] * mjNEQDATA];
      const double to = f.nominal_offset[c];
      a0 = a0 > to ? std::max(to, a0 - dt) : std::min(to, a0 + dt);
    }
  }
}

}  // namespace autograsp::sim
