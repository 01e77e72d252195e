// TrialReplay: the kept states and the poses they give (the writers are in
// replay_gltf.cc and replay_video.cc).
#include "autograsp/sim/trial_replay.h"

#include <algorithm>
#include <cmath>

#include "autograsp/common/check.h"
#include "autograsp/sim/trial_replay_internal.h"

namespace autograsp::sim {

void ReplayFrames::Keep(const mjModel* m, const mjData* d) {
  time_s.push_back(d->time);
  qpos.insert(qpos.end(), d->qpos, d->qpos + m->nq);
  mocap_pos.insert(mocap_pos.end(), d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  mocap_quat.insert(mocap_quat.end(), d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
}

TrialReplay::Impl::~Impl() {
  if (m) mj_deleteModel(m);
}

void TrialReplay::Impl::SetFrame(mjData* d, int frame) const {
  const size_t f = static_cast<size_t>(frame);
  std::copy_n(frames.qpos.begin() + f * m->nq, m->nq, d->qpos);
  std::copy_n(frames.mocap_pos.begin() + f * 3 * m->nmocap, 3 * m->nmocap, d->mocap_pos);
  std::copy_n(frames.mocap_quat.begin() + f * 4 * m->nmocap, 4 * m->nmocap, d->mocap_quat);
  d->time = frames.time_s[f];
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);  // the cameras' and lights' poses, for rendering
}

TrialReplay::TrialReplay(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TrialReplay::~TrialReplay() = default;

int TrialReplay::frames() const { return impl_->frames.size(); }
double TrialReplay::rate_hz() const { return 1.0 / impl_->frames.period_s; }
double TrialReplay::start_s() const {
  return impl_->frames.time_s.empty() ? 0 : impl_->frames.time_s.front();
}
double TrialReplay::end_s() const {
  return impl_->frames.time_s.empty() ? 0 : impl_->frames.time_s.back();
}

Pose TrialReplay::BodyPose(const std::string& name, int frame) const {
  const mjModel* m = impl_->m;
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body < 0) throw UsageError("TrialReplay::BodyPose: no body " + name);
  if (frame < 0 || frame >= frames()) {
    throw UsageError("TrialReplay::BodyPose: frame " + std::to_string(frame) + " of " +
                     std::to_string(frames()));
  }
  mjData* d = mj_makeData(m);
  impl_->SetFrame(d, frame);
  const Quat q(d->xquat[4 * body], d->xquat[4 * body + 1], d->xquat[4 * body + 2],
               d->xquat[4 * body + 3]);
  const Pose X = MakePose(q.normalized().toRotationMatrix(),
                          Vec3(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]));
  mj_deleteData(d);
  return X;
}

Status ReplayVideoOptions::Check() const {
  const auto bad = [](const std::string& field, const std::string& problem) {
    return InvalidInput("ReplayVideoOptions." + field + ": " + problem);
  };
  if (width < 16 || height < 16 || width % 2 != 0 || height % 2 != 0) {
    return bad("width, height", "expected even and at least 16 pixels, got " +
                                    std::to_string(width) + " x " + std::to_string(height));
  }
  if (!std::isfinite(distance_m) || distance_m < 0) return bad("distance_m", "expected >= 0 m");
  if (look_at_W && !look_at_W->allFinite()) return bad("look_at_W", "expected finite");
  if (!std::isfinite(azimuth_deg) || !std::isfinite(elevation_deg)) {
    return bad("azimuth_deg, elevation_deg", "expected finite");
  }
  if (crf < 0 || crf > 51) return bad("crf", "expected in [0, 51], got " + std::to_string(crf));
  if (ffmpeg.empty()) return bad("ffmpeg", "expected a program name or path");
  return Status::Ok();
}

}  // namespace autograsp::sim
