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
