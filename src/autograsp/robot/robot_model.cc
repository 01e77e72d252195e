#include "autograsp/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "autograsp/common/check.h"

namespace autograsp::robot {

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kHinge:
      return "hinge";
    case JointType::kSlide:
      return "slide";
    case JointType::kBall:
      return "ball";
    case JointType::kFree:
      return "free";
  }
  return "unknown";
}

const char* GeomTypeName(GeomType type) {
  switch (type) {
    case GeomType::kBox:
      return "box";
    case GeomType::kCylinder:
      return "cylinder";
    case GeomType::kSphere:
      return "sphere";
    case GeomType::kCapsule:
      return "capsule";
  }
  return "unknown";
}

double Actuator::SymmetricEffortLimit() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  // Motors and general actuators (gain 1, no bias) produce force = ctrl.
  if ((type == "motor" || type == "general") && ctrl_limited) {
    lo = std::max(lo, ctrl_lower);
    hi = std::min(hi, ctrl_upper);
  }
  if (force_limited) {
    lo = std::max(lo, force_lower);
    hi = std::min(hi, force_upper);
  }
  const double force_limit = std::max(0.0, std::min(-lo, hi));
  return force_limit * std::fabs(gear);
}

namespace {

template <typename T>
const T& At(const std::vector<T>& v, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(v.size())) {
    std::ostringstream os;
    os << "RobotModel: " << what << " index " << i << " out of range [0, " << v.size() << ")";
    throw UsageError(os.str());
  }
  return v[i];
}

int Find(const std::unordered_map<std::string, int>& index, const std::string& name) {
  auto it = index.find(name);
  return it == index.end() ? -1 : it->second;
}

template <typename T>
[[noreturn]] void ThrowUnknown(const std::vector<T>& v, const std::string& name, const char* what,
                               const std::string& source) {
  std::ostringstream os;
  os << "RobotModel(" << source << "): no " << what << " named '" << name << "'; known:";
  int shown = 0;
  for (const T& e : v) {
    if (e.name.empty()) continue;
    if (++shown > 40) {
      os << " ...";
      break;
    }
    os << " " << e.name;
  }
  throw UsageError(os.str());
}

}  // namespace

const Body& RobotModel::body(int i) const { return At(bodies_, i, "body"); }
const Joint& RobotModel::joint(int i) const { return At(joints_, i, "joint"); }
const Site& RobotModel::site(int i) const { return At(sites_, i, "site"); }
const Actuator& RobotModel::actuator(int i) const { return At(actuators_, i, "actuator"); }
const Geom& RobotModel::geom(int i) const { return At(geoms_, i, "geom"); }

Result<RobotModel> RobotModel::Load(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".urdf" ? LoadUrdf(path) : LoadMjcf(path);
}

int RobotModel::FindBody(const std::string& name) const { return Find(body_index_, name); }
int RobotModel::FindJoint(const std::string& name) const { return Find(joint_index_, name); }
int RobotModel::FindSite(const std::string& name) const { return Find(site_index_, name); }
int RobotModel::FindActuator(const std::string& name) const { return Find(actuator_index_, name); }

const Body& RobotModel::body(const std::string& name) const {
  const int i = FindBody(name);
  if (i < 0) ThrowUnknown(bodies_, name, "body", source_path_);
  return bodies_[i];
}
const Joint& RobotModel::joint(const std::string& name) const {
  const int i = FindJoint(name);
  if (i < 0) ThrowUnknown(joints_, name, "joint", source_path_);
  return joints_[i];
}
const Site& RobotModel::site(const std::string& name) const {
  const int i = FindSite(name);
  if (i < 0) ThrowUnknown(sites_, name, "site", source_path_);
  return sites_[i];
}

std::vector<int> RobotModel::ActuatorsOfJoint(int j) const {
  std::vector<int> out;
  for (int a = 0; a < num_actuators(); ++a) {
    if (actuators_[a].joint == j) out.push_back(a);
  }
  return out;
}

bool RobotModel::IsAncestorOrSelf(int ancestor, int b) const {
  for (int cur = b; cur >= 0; cur = bodies_[cur].parent) {
    if (cur == ancestor) return true;
  }
  return false;
}

Pose RobotModel::BodyPoseAtRef(int b) const {
  Pose X = Pose::Identity();
  for (int cur = b; cur >= 0; cur = At(bodies_, cur, "body").parent) X = bodies_[cur].X_PB * X;
  return X;
}

}  // namespace autograsp::robot
