// Faults a trial world can have beyond its robot instance (FaultOptions): a
// camera mount moved after calibration, dry joint friction, a push on the
// first object the robot touches. Encoder noise is added where the encoders
// are read (sim_devices.cc).
#include <cmath>

#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {

void SimWorld::Impl::ApplyModelFaults() {
  const FaultOptions& f = options.faults;
  if (f.extra_mount_error_m > 0) {
    // In the camera body's frame: a camera knocked after calibration.
    for (int c : camera_ids) {
      Vec3 dir(sweep_fault_rng.Normal(1), sweep_fault_rng.Normal(1), sweep_fault_rng.Normal(1));
      if (dir.norm() < 1e-9) dir = Vec3::UnitX();
      dir.normalize();
      for (int k = 0; k < 3; ++k) m->cam_pos[3 * c + k] += f.extra_mount_error_m * dir[k];
    }
  }
  if (f.joint_friction_Nm > 0) {
    for (int dof : chains[manipulator].dadr) m->dof_frictionloss[dof] = f.joint_friction_Nm;
  }
}

void SimWorld::Impl::RecordPastState() {
  PastState s;
  s.time_s = d->time;
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  s.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  s.mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  past_states.push_back(std::move(s));
  // Keep the newest state at least image_latency_s old, and all after it.
  const double oldest_needed = d->time - options.faults.image_latency_s;
  while (past_states.size() > 1 && past_states[1].time_s <= oldest_needed) {
    past_states.pop_front();
  }
}

double SimWorld::Impl::PrepareLatentFrame() {
  // The newest recorded state at least the latency old (the oldest kept if
  // the world is younger than that: the start).
  const double wanted = d->time - options.faults.image_latency_s;
  const PastState* s = past_states.empty() ? nullptr : &past_states.front();
  for (const PastState& p : past_states) {
    if (p.time_s <= wanted) s = &p;
  }
  mj_copyData(scratch, m, d);
  if (s) {
    std::copy(s->qpos.begin(), s->qpos.end(), scratch->qpos);
    std::copy(s->mocap_pos.begin(), s->mocap_pos.end(), scratch->mocap_pos);
    std::copy(s->mocap_quat.begin(), s->mocap_quat.end(), scratch->mocap_quat);
    scratch->time = s->time_s;
  }
  mj_fwdPosition(m, scratch);
  return scratch->time;
}

void SimWorld::Impl::UpdatePushFault() {
  if (push_body >= 0) {  // the push lasted one step
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * push_body + k] = 0;
    push_body = -1;
  }
  if (pushed || contacts.robot_touched.empty()) return;
  pushed = true;
  const ItemIds& item = objects[static_cast<size_t>(contacts.robot_touched.front())];
  if (item.qvel_adr < 0) return;  // fixed: cannot be pushed
  const double heading = sweep_fault_rng.Uniform(0, 2 * M_PI);
  const double force_N = options.faults.push_impulse_Ns / m->opt.timestep;
  push_body = item.body;
  d->xfrc_applied[6 * push_body + 0] = force_N * std::cos(heading);
  d->xfrc_applied[6 * push_body + 1] = force_N * std::sin(heading);
}

}  // namespace autograsp::sim
