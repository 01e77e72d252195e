// The simulated drivers behind robot::Robot: arms, the parallel-jaw hand, F/T
// sensors, tactile pads and cameras, with streamed samples' lag and losses.
#include <algorithm>
#include <cmath>

#include "autograsp/common/check.h"
#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {
namespace internal {

double ClipToCtrlRange(const mjModel* m, int a, double u) {
  if (!m->actuator_ctrllimited[a]) return u;
  return std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
}

void CheckCommand(const std::string& who, robot::ControlMode expected, robot::ControlMode mode,
                  size_t expected_size, const Eigen::VectorXd& values) {
  if (mode != expected) {
    throw UsageError(who + ": runs in " + robot::ControlModeName(expected) + " mode; a " +
                     robot::ControlModeName(mode) + " command cannot be taken");
  }
  if (static_cast<size_t>(values.size()) != expected_size) {
    throw UsageError(who + ": expected " + std::to_string(expected_size) + " values, got " +
                     std::to_string(values.size()));
  }
  if (!values.allFinite()) {
    throw UsageError(who +
                     ": non-finite command; hint: check the controller output before sending it");
  }
}

bool TouchesOutsideRobot(const SimWorld::Impl& w, int body) {
  const mjModel* m = w.m;
  const mjData* d = w.d;
  for (int k = 0; k < d->ncon; ++k) {
    const int b1 = m->geom_bodyid[d->contact[k].geom1];
    const int b2 = m->geom_bodyid[d->contact[k].geom2];
    const int other = b1 == body ? b2 : (b2 == body ? b1 : -1);
    if (other >= 0 && m->body_rootid[other] != w.base_body) return true;
  }
  return false;
}

}  // namespace internal

namespace {
using internal::CheckCommand;
using internal::ClipToCtrlRange;

template <class Named>
std::string KnownNames(const std::vector<std::unique_ptr<Named>>& drivers) {
  std::string known;
  for (const auto& d : drivers) known += (known.empty() ? "" : ", ") + d->name();
  return known.empty() ? "none" : known;
}

template <class Named>
Named& FindDriver(const std::vector<std::unique_ptr<Named>>& drivers, const std::string& name,
                  const char* kind) {
  for (const auto& d : drivers) {
    if (d->name() == name) return *d;
  }
  throw UsageError(std::string("SimWorld: no ") + kind + " '" + name +
                   "'; the robot has: " + KnownNames(drivers));
}

}  // namespace

namespace internal {

// ---- SimArm ---------------------------------------------------------------------

SimArm::SimArm(SimWorld::Impl& world, size_t chain, const SensorStreamOptions& stream)
    : StreamedDriver(world, stream), chain_(chain) {}

const std::string& SimArm::name() const { return w_.chains[chain_].description->name; }

int SimArm::num_joints() const { return static_cast<int>(w_.chains[chain_].qadr.size()); }

robot::ControlMode SimArm::control_mode() const { return w_.chains[chain_].description->control; }

void SimArm::Command(robot::ControlMode mode, const Eigen::VectorXd& values) {
  const ChainIds& c = w_.chains[chain_];
  CheckCommand("SimWorld arm " + name(), control_mode(), mode, c.qadr.size(), values);
  if (mode == robot::ControlMode::kPosition) {
    w_.SetServoTargets(c, values);
    return;
  }
  for (size_t i = 0; i < c.act.size(); ++i) {
    const double u = values[static_cast<int>(i)];
    const int a = c.act[i];
    w_.d->ctrl[a] = ClipToCtrlRange(w_.m, a, u);
    if (w_.limits.active && w_.m->actuator_ctrllimited[a]) {
      // A torque the motor cannot give (the command is clipped to its range).
      const double lo = w_.m->actuator_ctrlrange[2 * a], hi = w_.m->actuator_ctrlrange[2 * a + 1];
      w_.RecordLimit(SimWorld::Impl::Limits::kJointTorque, u < 0 ? -u : u, u < 0 ? -lo : hi,
                     [&] { return c.description->actuators[i]; });
    }
  }
}

void SimArm::Sample(Rng& rng) {
  const ChainIds& c = w_.chains[chain_];
  const int n = num_joints();
  robot::ArmState s;
  s.stamp_s = w_.d->time;
  s.q.resize(n);
  s.qd.resize(n);
  s.tau.resize(n);
  for (int i = 0; i < n; ++i) {
    s.q[i] = w_.d->qpos[c.qadr[i]] + c.encoder_offset[i];
    if (w_.options.faults.encoder_noise_rad > 0) {
      s.q[i] += w_.sweep_fault_rng.Normal(w_.options.faults.encoder_noise_rad);
    }
    s.qd[i] = w_.d->qvel[c.dadr[i]];
    s.tau[i] = c.applied.empty() ? 0.0 : c.applied[i];
  }
  stream_.Push(std::move(s), w_.d->time, rng);
}

// ---- SimParallelJaw -----------------------------------------------------

SimParallelJaw::SimParallelJaw(SimWorld::Impl& world, const SensorStreamOptions& stream)
    : StreamedDriver(world, stream) {}

const std::string& SimParallelJaw::name() const { return w_.jaw.description->name; }

const std::vector<std::string>& SimParallelJaw::actuator_names() const {
  return w_.jaw.description->actuators;
}

const std::vector<std::string>& SimParallelJaw::joint_names() const {
  return w_.jaw.description->joints;
}

void SimParallelJaw::CommandActuators(robot::ControlMode mode, const Eigen::VectorXd& values) {
  CheckCommand("SimWorld hand " + name(), control_mode(), mode, 2, values);
  const int dead = w_.options.faults.dead_hand_actuator;
  // The finger motors push along the opening axis; a closing force is its negative.
  for (int i = 0; i < 2; ++i) {
    // A dead motor (FaultOptions::dead_hand_actuator) gives no force.
    w_.d->ctrl[w_.jaw.act[i]] = i == dead ? 0.0 : ClipToCtrlRange(w_.m, w_.jaw.act[i], -values[i]);
  }
}

void SimParallelJaw::Sample(Rng& rng) {
  const JawIds& j = w_.jaw;
  const mjData* d = w_.d;
  robot::HandState s;
  s.stamp_s = d->time;
  s.q.resize(2);
  s.qd.resize(2);
  s.actuator_effort.resize(2);
  s.finger_contact.assign(2, 0);
  for (int i = 0; i < 2; ++i) {
    s.q[i] = d->qpos[j.qadr[i]];
    s.qd[i] = d->qvel[j.dadr[i]];
    s.actuator_effort[i] = -j.applied_force[i];
  }
  for (int i = 0; i < 2; ++i) s.finger_contact[i] = TouchesOutsideRobot(w_, j.finger_body[i]);
  s.jaw.stamp_s = s.stamp_s;
  s.jaw.width_m = j.gap0_m + s.q[0] + s.q[1];
  s.jaw.width_rate_mps = s.qd[0] + s.qd[1];
  s.jaw.force_N = 0.5 * (s.actuator_effort[0] + s.actuator_effort[1]);
  stream_.Push(std::move(s), d->time, rng);
}

// ---- SimForceTorque -------------------------------------------------------------

SimForceTorque::SimForceTorque(SimWorld::Impl& world, size_t index,
                               const SensorStreamOptions& stream)
    : StreamedDriver(world, stream), index_(index) {}

const std::string& SimForceTorque::name() const { return w_.ft_sensors[index_].description->name; }

void SimForceTorque::Sample(Rng& rng) {
  // d->cfrc_int is current (SampleStreams ran mj_rnePostConstraint).
  const ForceTorqueIds& f = w_.ft_sensors[index_];
  const mjModel* m = w_.m;
  const mjData* d = w_.d;
  mjtNum local[6];
  mju_transformSpatial(local, d->cfrc_int + 6 * f.body, 1, d->site_xpos + 3 * f.site,
                       d->subtree_com + 3 * m->body_rootid[f.body], d->site_xmat + 9 * f.site);
  robot::Wrench s;
  s.stamp_s = d->time;
  s.torque_Nm = Vec3(local[0], local[1], local[2]);
  s.force_N = Vec3(local[3], local[4], local[5]);
  stream_.Push(std::move(s), d->time, rng);
}

// ---- SimTactile -----------------------------------------------------------------

SimTactile::SimTactile(SimWorld::Impl& world, size_t index, const SensorStreamOptions& stream)
    : StreamedDriver(world, stream), index_(index) {}

const std::string& SimTactile::name() const { return w_.tactile_pads[index_].description->name; }
int SimTactile::rows() const { return w_.tactile_pads[index_].description->rows; }
int SimTactile::cols() const { return w_.tactile_pads[index_].description->cols; }

void SimTactile::Sample(Rng& rng) {
  const TactileIds& t = w_.tactile_pads[index_];
  const robot::TactileArrayDescription& desc = *t.description;
  const mjModel* m = w_.m;
  const mjData* d = w_.d;
  robot::TactileFrame s;
  s.stamp_s = d->time;
  s.rows = desc.rows;
  s.cols = desc.cols;
  s.pressure_Pa.assign(static_cast<size_t>(desc.rows) * desc.cols, 0.0f);
  const double pitch = desc.cell_m;
  const Mat3 R_WS = RowMajor(d->site_xmat + 9 * t.site);
  const Vec3 p_WS(d->site_xpos + 3 * t.site);
  for (int k = 0; k < d->ncon; ++k) {
    const mjContact& c = d->contact[k];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if ((b1 == t.body) == (b2 == t.body)) continue;  // not on the pad's link, or self
    // Only contacts on the pad's surface: within a cell pitch of its plane.
    const Vec3 p_S = R_WS.transpose() * (Vec3(c.pos) - p_WS);
    if (std::fabs(p_S.z()) > pitch) continue;
    const int col = static_cast<int>(std::floor(p_S.x() / pitch + 0.5 * desc.cols));
    const int row = static_cast<int>(std::floor(p_S.y() / pitch + 0.5 * desc.rows));
    if (col < 0 || col >= desc.cols || row < 0 || row >= desc.rows) continue;
    mjtNum f[6];
    mj_contactForce(m, d, k, f);  // contact frame: f[0] is the normal force
    s.pressure_Pa[static_cast<size_t>(row) * desc.cols + col] +=
        static_cast<float>(std::max(0.0, f[0]) / (pitch * pitch));
  }
  stream_.Push(std::move(s), d->time, rng);
}

// ---- SimCamera ------------------------------------------------------------------

SimCamera::SimCamera(SimWorld::Impl& world, size_t index) : w_(world), index_(index) {}
const std::string& SimCamera::name() const { return w_.camera_names[index_]; }
int SimCamera::width() const { return w_.scene.image_width; }
int SimCamera::height() const { return w_.scene.image_height; }
Result<robot::CameraImage> SimCamera::Capture(bool with_depth) {
  return w_.Capture(static_cast<int>(index_), with_depth);
}

}  // namespace internal

// ---- Impl: drivers and streams ------------------------------------------------------

void SimWorld::Impl::CreateDrivers() {
  const SensorStreamsOptions& st = options.streams;
  device_names = robot::DeviceNames{};
  for (size_t c = 0; c < chains.size(); ++c) {
    arm_drivers.push_back(std::make_unique<internal::SimArm>(*this, c, st.encoders));
    device_names.arms.push_back(arm_drivers.back()->name());
  }
  if (jaw.description) {
    jaw_driver = std::make_unique<internal::SimParallelJaw>(*this, st.hands);
    hand_drivers.push_back(jaw_driver.get());
  } else {
    multi_driver = std::make_unique<internal::SimMultiFingerHand>(*this, st.hands);
    hand_drivers.push_back(multi_driver.get());
  }
  device_names.hands.push_back(hand_drivers.back()->name());
  for (size_t i = 0; i < ft_sensors.size(); ++i) {
    ft_drivers.push_back(std::make_unique<internal::SimForceTorque>(*this, i, st.force_torque));
    device_names.ft_sensors.push_back(ft_drivers.back()->name());
  }
  for (size_t i = 0; i < tactile_pads.size(); ++i) {
    tactile_drivers.push_back(std::make_unique<internal::SimTactile>(*this, i, st.tactile));
    device_names.tactile_arrays.push_back(tactile_drivers.back()->name());
  }
  for (size_t i = 0; i < camera_names.size(); ++i) {
    camera_drivers.push_back(std::make_unique<internal::SimCamera>(*this, i));
    device_names.cameras.push_back(camera_names[i]);
  }
}

void SimWorld::Impl::SampleStreams() {
  // After mj_step, mjData's kinematics and contacts describe the state the step
  // started from, and qpos/qvel the state it ended in; every sample mixes
  // them as a real bus does not, but within one physics step (<= 2 ms).
  for (auto& a : arm_drivers) a->Sample(stream_rng);
  if (jaw_driver) jaw_driver->Sample(stream_rng);
  if (multi_driver) multi_driver->Sample(stream_rng);
  if (!ft_drivers.empty()) {
    mj_rnePostConstraint(m, d);  // body interaction forces (cfrc_int)
    for (auto& f : ft_drivers) f->Sample(stream_rng);
  }
  for (auto& t : tactile_drivers) t->Sample(stream_rng);
}

void SimWorld::Impl::SetServoTargets(const ChainIds& c, const Eigen::VectorXd& q) {
  // ctrl = q + g(q) / kp: at rest kp (ctrl - q) balances gravity at q, as a
  // drive's gravity compensation does. g(q) from the current state with the
  // chain at q, at rest, on scratch data.
  if (!scratch) scratch = mj_makeData(m);
  std::copy(d->qpos, d->qpos + m->nq, scratch->qpos);
  std::fill(scratch->qvel, scratch->qvel + m->nv, 0.0);
  for (size_t i = 0; i < c.qadr.size(); ++i) scratch->qpos[c.qadr[i]] = q[static_cast<int>(i)];
  mj_forward(m, scratch);
  for (size_t i = 0; i < c.act.size(); ++i) {
    const int a = c.act[i];
    const double kp = m->actuator_gainprm[a * mjNGAIN];
    const double ctrl =
        q[static_cast<int>(i)] + (kp > 0 ? scratch->qfrc_bias[c.dadr[i]] / kp : 0.0);
    d->ctrl[a] = ClipToCtrlRange(m, a, ctrl);
  }
}

// ---- SimWorld: devices ----------------------------------------------------------

const robot::DeviceNames& SimWorld::devices() const { return impl_->device_names; }

robot::ArmDriver& SimWorld::arm(const std::string& chain) {
  return FindDriver(impl_->arm_drivers, chain, "chain");
}

robot::HandDriver& SimWorld::hand(const std::string& hand) {
  for (robot::HandDriver* h : impl_->hand_drivers) {
    if (h->name() == hand) return *h;
  }
  throw UsageError("SimWorld: no hand '" + hand +
                   "'; the robot has: " + impl_->hand_drivers.front()->name());
}

robot::ForceTorqueDriver& SimWorld::ft_sensor(const std::string& sensor) {
  return FindDriver(impl_->ft_drivers, sensor, "force/torque sensor");
}

robot::TactileDriver& SimWorld::tactile(const std::string& pad) {
  return FindDriver(impl_->tactile_drivers, pad, "tactile pad");
}

robot::CameraDriver& SimWorld::camera(const std::string& camera) {
  return FindDriver(impl_->camera_drivers, camera, "camera");
}

robot::ArmDriver& SimWorld::manipulator_arm() { return *impl_->arm_drivers[impl_->manipulator]; }

robot::HandDriver& SimWorld::manipulator_hand() { return *impl_->hand_drivers.front(); }

}  // namespace autograsp::sim
