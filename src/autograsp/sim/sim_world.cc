// SimWorld: the clock, stepping and contact flags, plus Impl helpers.
#include "autograsp/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "autograsp/common/check.h"
#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {

// ---- Impl ----------------------------------------------------------------------

SimWorld::Impl::~Impl() {
  renderer.reset();  // frees GL objects before the model goes
  if (scratch) mj_deleteData(scratch);
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
}

void SimWorld::Impl::EnsureForward() {
  if (!forward_dirty) return;
  std::vector<mjtNum> warmstart(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  mj_forward(m, d);
  std::copy(warmstart.begin(), warmstart.end(), d->qacc_warmstart);
  forward_dirty = false;
}

Status SimWorld::Impl::Step() {
  mj_step(m, d);
  forward_dirty = true;
  for (ChainIds& c : chains) {
    c.applied.resize(c.dadr.size());
    for (size_t i = 0; i < c.dadr.size(); ++i) c.applied[i] = d->qfrc_actuator[c.dadr[i]];
  }
  if (jaw.description) {
    for (int i = 0; i < 2; ++i) jaw.applied_force[i] = d->actuator_force[jaw.act[i]];
  }
  if (multi.description) {
    for (size_t i = 0; i < multi.actuators.size(); ++i) {
      multi.applied[i] = d->actuator_force[multi.actuators[i]];
    }
    UpdateBreakaway();
  }
  UpdateContactFlags();
  if (limits.active) UpdateLimits();
  if (options.faults.push_impulse_Ns > 0 && limits.active) UpdatePushFault();
  return CheckWarnings();
}

void SimWorld::Impl::UpdateContactFlags() {
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    const bool robot1 = m->body_rootid[b1] == base_body;
    const bool robot2 = m->body_rootid[b2] == base_body;
    const int o1 = body_object[b1], o2 = body_object[b2];
    if (o1 >= 0 && o2 >= 0 && o1 != o2) {
      const int a = std::min(o1, o2), b = std::max(o1, o2);
      char& seen = contacts.pair_seen[a * objects.size() + b];
      if (!seen) contacts.object_pairs.emplace_back(a, b);
      seen = 1;
    }
    for (auto [robot, o, body] : {std::tuple{robot1, o2, b1}, std::tuple{robot2, o1, b2}}) {
      if (robot && o >= 0 && !contacts.robot_seen[o]) {
        contacts.robot_seen[o] = 1;
        contacts.robot_touched.push_back(o);
        contacts.robot_touched_body.push_back(body);
        contacts.robot_touched_time.push_back(d->time);
      }
    }
    if ((robot1 && b2 == table_body) || (robot2 && b1 == table_body)) {
      contacts.robot_touched_table = true;
    }
  }
}

void SimWorld::Impl::ResetContacts() {
  contacts = Contacts{};
  contacts.pair_seen.assign(objects.size() * objects.size(), 0);
  contacts.robot_seen.assign(objects.size(), 0);
}

ContactFlags SimWorld::Impl::NamedContacts() const {
  ContactFlags f;
  for (auto [a, b] : contacts.object_pairs) {
    f.objects_touched.emplace_back(scene.objects[a].name, scene.objects[b].name);
  }
  for (size_t k = 0; k < contacts.robot_touched.size(); ++k) {
    f.robot_touched.push_back(scene.objects[contacts.robot_touched[k]].name);
    const char* body = mj_id2name(m, mjOBJ_BODY, contacts.robot_touched_body[k]);
    f.robot_touched_by.push_back(body ? body
                                      : "#" + std::to_string(contacts.robot_touched_body[k]));
    f.robot_touched_at_s.push_back(contacts.robot_touched_time[k]);
  }
  f.robot_touched_table = contacts.robot_touched_table;
  return f;
}

Status SimWorld::Impl::CheckWarnings() {
  struct Kind {
    int id;
    const char* what;
  };
  static const Kind kFatal[] = {
      {mjWARN_BADQPOS, "NaN, Inf or huge value in qpos"},
      {mjWARN_BADQVEL, "NaN, Inf or huge value in qvel"},
      {mjWARN_BADQACC, "NaN, Inf or huge value in qacc"},
      {mjWARN_CONTACTFULL, "contact buffer full"},
      {mjWARN_CNSTRFULL, "constraint buffer full"},
  };
  for (const Kind& k : kFatal) {
    if (d->warning[k.id].number > warning_seen[k.id]) {
      warning_seen[k.id] = d->warning[k.id].number;
      if (diverged.ok()) {
        std::ostringstream os;
        os << "physics diverged at t=" << d->time << " s: MuJoCo warning '" << k.what << "' (info "
           << d->warning[k.id].lastinfo
           << "); MuJoCo reset the state, so this world is no longer valid";
        diverged = Internal(os.str());
      }
    }
  }
  return diverged;
}

int SimWorld::Impl::CameraIndex(const std::string& camera) const {
  for (size_t i = 0; i < camera_names.size(); ++i) {
    if (camera_names[i] == camera) return static_cast<int>(i);
  }
  std::string known;
  for (const std::string& c : camera_names) known += (known.empty() ? "" : ", ") + c;
  throw UsageError("SimWorld: unknown camera '" + camera + "'; expected one of: " + known);
}

bool ContactFlags::ObjectsTouched(const std::string& a, const std::string& b) const {
  return std::any_of(objects_touched.begin(), objects_touched.end(), [&](const auto& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

bool ContactFlags::RobotTouched(const std::string& name) const {
  return std::find(robot_touched.begin(), robot_touched.end(), name) != robot_touched.end();
}

const ObjectTruth* GroundTruth::FindObject(const std::string& name) const {
  for (const ObjectTruth& o : objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

bool SimWorld::Impl::Touching(int body_a, int body_b) const {
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if ((b1 == body_a && b2 == body_b) || (b1 == body_b && b2 == body_a)) return true;
  }
  return false;
}

// ---- SimWorld: clock --------------------------------------------------------------

SimWorld::SimWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimWorld::~SimWorld() = default;

double SimWorld::control_period_s() const { return impl_->options.control_period_s; }

double SimWorld::time_s() const { return impl_->d->time; }

Status SimWorld::Advance() {
  Impl& w = *impl_;
  AG_RETURN_IF_ERROR(w.diverged);
  for (int k = 0; k < w.steps_per_period; ++k) AG_RETURN_IF_ERROR(w.Step());
  w.SampleStreams();
  if (w.options.faults.image_latency_s > 0) w.RecordPastState();
  if (w.replay.period_s > 0 && w.d->time >= w.replay.next_s - 1e-9) {
    w.replay.Keep(w.m, w.d);
    // The next multiple of the period after now: a frame per period, at most
    // one control period late, never drifting.
    while (w.replay.next_s <= w.d->time + 1e-9) w.replay.next_s += w.replay.period_s;
  }
  return Status::Ok();
}

void SimWorld::StartReplay(double rate_hz) {
  if (!(rate_hz > 0 && rate_hz <= 1000)) {
    throw UsageError("SimWorld::StartReplay: rate_hz must be in (0, 1000], got " +
                     std::to_string(rate_hz));
  }
  Impl& w = *impl_;
  w.replay = ReplayFrames{};
  w.replay.period_s = 1.0 / rate_hz;
  w.replay.Keep(w.m, w.d);
  w.replay.next_s = w.d->time + w.replay.period_s;
}

std::unique_ptr<TrialReplay> SimWorld::TakeReplay() const {
  const Impl& w = *impl_;
  if (w.replay.period_s <= 0) return nullptr;
  auto r = std::make_unique<TrialReplay::Impl>();
  r->m = mj_copyModel(nullptr, w.m);
  AG_CHECK(r->m != nullptr, "mj_copyModel failed");
  r->frames = w.replay;
  return std::make_unique<TrialReplay>(std::move(r));
}

const SceneConfig& SimWorld::scene() const { return impl_->scene; }

const std::vector<PlanarPose>& SimWorld::placements() const { return impl_->placements; }
const SceneDraw& SimWorld::scene_draw() const { return impl_->scene_draw; }

const InstanceTruth& SimWorld::ReadInstanceTruth() const { return impl_->instance; }

RenderStats SimWorld::render_stats() const { return impl_->stats; }

}  // namespace autograsp::sim
