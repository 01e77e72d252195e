// The stereo contour detector and tracker on a robot's head pair (paper 000 on Nao): the
// camera's pose in B from the robot's kinematics, "up" from it, the mug's pose in B.
#include "autograsp/perception/contour/head_mug_detector.h"

#include <cmath>
#include <utility>

#include "autograsp/common/check.h"
#include "autograsp/common/timer.h"

namespace autograsp::perception {

Result<HeadCameraKinematics> HeadCameraKinematics::Create(const robot::RobotPackage& package,
                                                          const StereoCalibration* calibration,
                                                          const std::string& camera) {
  const robot::RobotDescription& d = package.description;
  std::string name = camera;
  if (name.empty()) {
    Result<robot::CameraDescription> ref = d.CameraForRole("stereo_reference");
    if (!ref.ok()) return NotFound("robot " + d.name + ": " + ref.status().message());
    name = ref->name;
  }
  const robot::CameraDescription* cam = nullptr;
  for (const robot::CameraDescription& c : d.cameras) {
    if (c.name == name) cam = &c;
  }
  if (cam == nullptr) return NotFound("robot " + d.name + " has no camera " + name);
  HeadCameraKinematics k;
  k.camera_ = name;
  std::string tip;
  if (const CameraMount* m = calibration ? calibration->FindMount(name) : nullptr) {
    tip = m->body;
    k.X_tip_L_ = m->X_MC;
    k.calibrated_mount_ = true;
  } else {
    if (cam->optical_frame.empty()) {
      return InvalidInput("camera " + name + " of robot " + d.name +
                          " has no optical_frame and the calibration no mount for it");
    }
    tip = cam->optical_frame;
  }
  Result<robot::ArmKinematics> chain = robot::ArmKinematics::Create(package.model, d.base, tip);
  if (!chain.ok()) {
    return Status(chain.status().code(), "camera " + name + " of robot " + d.name +
                                             ": the chain from the base " + d.base + " to " + tip +
                                             ": " + chain.status().message());
  }
  k.chain_.emplace(std::move(chain).value());
  for (const robot::ChainDescription& c : d.chains) k.chains_[c.name] = c.joints;
  return k;
}

Result<Eigen::VectorXd> HeadCameraKinematics::JointsFromChains(
    const std::map<std::string, Eigen::VectorXd>& chain_q) const {
  const std::vector<std::string>& names = joint_names();
  Eigen::VectorXd q(static_cast<int>(names.size()));
  for (size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (const auto& [chain, values] : chain_q) {
      auto it = chains_.find(chain);
      if (it == chains_.end()) {
        return InvalidInput("HeadCameraKinematics::JointsFromChains: '" + chain +
                            "' is not a chain of the robot");
      }
      if (values.size() != static_cast<int>(it->second.size())) {
        return InvalidInput("HeadCameraKinematics::JointsFromChains: chain " + chain + " has " +
                            std::to_string(it->second.size()) + " joints, got " +
                            std::to_string(values.size()) + " values");
      }
      for (size_t j = 0; j < it->second.size(); ++j) {
        if (it->second[j] == names[i]) {
          q(static_cast<int>(i)) = values(static_cast<int>(j));
          found = true;
        }
      }
    }
    if (!found) {
      return InvalidInput("HeadCameraKinematics::JointsFromChains: joint " + names[i] +
                          " (between the base and camera " + camera_ +
                          ") is in none of the chains given");
    }
  }
  return q;
}

Pose HeadCameraKinematics::CameraPose(const Eigen::VectorXd& q) const {
  return chain_->ForwardKinematics(q) * X_tip_L_;
}

CnsTrackerOptions HeadMugDetectorOptions::DefaultTracker() {
  CnsTrackerOptions t;
  t.search.min_distance_m = 0.14;
  t.search.max_distance_m = 0.45;
  return t;
}

Status HeadMugDetectorOptions::Check() const {
  if (!up_B.allFinite() || up_B.norm() < 1e-9) {
    return InvalidInput("HeadMugDetectorOptions.up_B must be a finite non-zero vector");
  }
  AG_RETURN_IF_ERROR(cns.Check());
  return tracker.Check();
}

double HandleYaw(const Pose& X_BO) {
  const Vec3 x = X_BO.linear().col(0);
  if (std::hypot(x.x(), x.y()) < 1e-12) return 0;
  return std::atan2(x.y(), x.x());
}

Result<HeadMugDetector> HeadMugDetector::Create(const CnsObjectModel* model, const StereoRig& rig,
                                                const HeadMugDetectorOptions& options) {
  AG_CHECK(model != nullptr, "HeadMugDetector::Create: model must not be null");
  AG_RETURN_IF_ERROR(options.Check());
  Result<CnsTracker> tracker = CnsTracker::Create(model, rig, options.tracker);
  if (!tracker.ok()) return tracker.status();
  HeadMugDetector d;
  d.model_ = model;
  d.rig_ = rig;
  d.options_ = options;
  d.tracker_.emplace(std::move(tracker).value());
  return d;
}

void HeadMugDetector::Reset() {
  tracker_->Reset();
  last_X_BL_.reset();
}

Result<HeadMugObservation> HeadMugDetector::Update(const robot::CameraImage& left,
                                                   const robot::CameraImage& right,
                                                   const Pose& X_BL) {
  WallTimer total;
  if (!X_BL.matrix().allFinite()) {
    return InvalidInput("HeadMugDetector::Update: X_BL must be finite");
  }
  for (const robot::CameraImage* im : {&left, &right}) {
    if (im->width != rig_.left.width || im->height != rig_.left.height) {
      return InvalidInput("HeadMugDetector::Update: image of camera '" + im->camera + "' is " +
                          std::to_string(im->width) + "x" + std::to_string(im->height) +
                          ", the calibrated rig's " + std::to_string(rig_.left.width) + "x" +
                          std::to_string(rig_.left.height));
    }
  }
  HeadMugObservation o;
  o.X_BL = X_BL;
  o.up_L = (X_BL.linear().transpose() * options_.up_B).normalized();
  if (last_X_BL_) AG_RETURN_IF_ERROR(tracker_->MoveCamera(X_BL.inverse() * *last_X_BL_));
  last_X_BL_ = X_BL;
  WallTimer cns_timer;
  Result<CnsImage> cns_l = ComputeCnsImageFromRgb(left, options_.cns);
  if (!cns_l.ok()) return cns_l.status();
  Result<CnsImage> cns_r = ComputeCnsImageFromRgb(right, options_.cns);
  if (!cns_r.ok()) return cns_r.status();
  o.cns_ms = cns_timer.ElapsedMs();
  Result<TrackerUpdate> u = tracker_->Update(*cns_l, *cns_r, o.up_L);
  if (!u.ok()) return u.status();
  o.search_ms = u->elapsed_ms;
  o.mode = u->mode;
  o.switched = u->switched;
  o.score = u->score;
  o.found = u->has_pose;
  if (o.found) {
    o.X_LO = u->X_LO;
    o.X_BO = X_BL * u->X_LO;
    o.p_B_centre = o.X_BO * model_->centre_O;
    o.handle_yaw_rad = HandleYaw(o.X_BO);
  }
  o.total_ms = total.ElapsedMs();
  return o;
}

}  // namespace autograsp::perception
