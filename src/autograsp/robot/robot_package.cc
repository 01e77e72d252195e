#include "autograsp/robot/robot_package.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::robot {
namespace {

namespace fs = std::filesystem;

/// Collects the first problem found, as "robot description FILE: field 'F': problem".
class Checker {
 public:
  Checker(const RobotDescription& d, const RobotModel& m) : d_(d), m_(m) {}

  void Fail(const std::string& field, const std::string& problem) {
    if (status_.ok()) {
      status_ = InvalidInput("robot description " + d_.path + ": field '" + field + "': " +
                             problem);
    }
  }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

  int Body(const std::string& name, const std::string& field) {
    if (name == "world") return 0;
    const int b = m_.FindBody(name);
    if (b < 0) Fail(field, "no body '" + name + "' in " + m_.source_path());
    return b;
  }
  bool Frame(const std::string& name, const std::string& field) {
    if (m_.FindSite(name) >= 0 || m_.FindBody(name) >= 0) return true;
    Fail(field, "no site or body '" + name + "' in " + m_.source_path());
    return false;
  }
  int Site(const std::string& name, const std::string& field) {
    const int s = m_.FindSite(name);
    if (s < 0) Fail(field, "no site '" + name + "' in " + m_.source_path());
    return s;
  }
  int Joint(const std::string& name, const std::string& field) {
    const int j = m_.FindJoint(name);
    if (j < 0) Fail(field, "no joint '" + name + "' in " + m_.source_path());
    return j;
  }
  /// An actuator that drives joint `joint` (or, with joint < 0, any transmission)
  /// and whose MJCF type fits `mode`.
  void Actuator(const std::string& name, int joint, ControlMode mode, const std::string& field) {
    const int a = m_.FindActuator(name);
    if (a < 0) {
      Fail(field, "no actuator '" + name + "' in " + m_.source_path() +
                      (m_.format() == ModelFormat::kUrdf
                           ? " (a URDF's actuators are the <actuator>s of its <transmission>s)"
                           : ""));
      return;
    }
    const robot::Actuator& act = m_.actuator(a);
    if (joint >= 0 && act.joint != joint) {
      Fail(field, "actuator '" + name + "' does not drive joint '" + m_.joint(joint).name + "'");
      return;
    }
    const char* expected = nullptr;
    switch (mode) {
      case ControlMode::kTorque:
      case ControlMode::kForce: expected = "motor"; break;
      case ControlMode::kPosition: expected = "position"; break;
      case ControlMode::kVelocity: expected = "velocity"; break;
    }
    if (act.type != expected && act.type != "general") {
      Fail(field, "actuator '" + name + "' is a <" + act.type + ">, but " +
                      ControlModeName(mode) + " control needs a <" + expected + ">");
    }
  }

 private:
  const RobotDescription& d_;
  const RobotModel& m_;
  Status status_;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& e : v) s += (s.empty() ? "" : ", ") + e;
  return "[" + s + "]";
}

void CheckChain(Checker& c, const RobotModel& m, const ChainDescription& chain,
                const std::string& field, const std::string& tool_frame) {
  c.Body(chain.base, field + ".base");
  c.Frame(chain.tip, field + ".tip");
  std::vector<int> joints;
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    joints.push_back(c.Joint(chain.joints[i], field + ".joints[" + std::to_string(i) + "]"));
  }
  if (!c.ok()) return;
  Result<ArmKinematics> arm = ArmKinematics::Create(m, chain.base, chain.tip);
  if (!arm.ok()) {
    c.Fail(field, arm.status().message());
    return;
  }
  if (arm->joint_names() != chain.joints) {
    c.Fail(field + ".joints", "the model's chain " + chain.base + " -> " + chain.tip +
                                  " has the joints " + Join(arm->joint_names()) +
                                  ", the description lists " + Join(chain.joints));
    return;
  }
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    c.Actuator(chain.actuators[i], joints[i], chain.control,
               field + ".actuators[" + std::to_string(i) + "]");
    const robot::Joint& j = m.joint(joints[i]);
    const double q = chain.home_q[static_cast<Eigen::Index>(i)];
    if (j.limited && (q < j.lower || q > j.upper)) {
      c.Fail(field + ".home_q[" + std::to_string(i) + "]",
             std::to_string(q) + " rad is outside joint " + j.name + "'s limits [" +
                 std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    }
  }
  if (!tool_frame.empty() && c.ok() && !arm->HasFrame(tool_frame)) {
    c.Fail("manipulator.tool_frame", "'" + tool_frame + "' is not a frame fixed to a link of chain " +
                                         chain.name);
  }
}

/// Every named pose of `chain` within its joints' limits.
void CheckPoses(Checker& c, const RobotModel& m, const ChainDescription& chain,
                const std::map<std::string, Eigen::VectorXd>& named) {
  for (const auto& [pose, q] : named) {
    for (size_t i = 0; i < chain.joints.size(); ++i) {
      const robot::Joint& j = m.joint(m.FindJoint(chain.joints[i]));
      const double v = q[static_cast<Eigen::Index>(i)];
      if (j.limited && (v < j.lower || v > j.upper)) {
        c.Fail("poses." + chain.name + "." + pose + "[" + std::to_string(i) + "]",
               std::to_string(v) + " is outside joint " + j.name + "'s limits [" +
                   std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
        return;
      }
    }
  }
}

void CheckHand(Checker& c, const RobotModel& m, const HandDescription& h, const std::string& field) {
  c.Body(h.mount, field + ".mount");
  if (h.kind == HandKind::kParallelJaw) {
    for (size_t i = 0; i < h.joints.size(); ++i) {
      const std::string jf = field + ".joints[" + std::to_string(i) + "]";
      const int j = c.Joint(h.joints[i], jf);
      if (j < 0) return;
      if (m.joint(j).type != JointType::kSlide) c.Fail(jf, "a parallel-jaw finger joint must slide");
      c.Actuator(h.actuators[i], j, h.control, field + ".actuators[" + std::to_string(i) + "]");
    }
    return;
  }
  for (size_t f = 0; f < h.fingers.size(); ++f) {
    const FingerDescription& finger = h.fingers[f];
    const std::string ff = field + ".fingers[" + std::to_string(f) + "]";
    std::vector<int> joints;
    for (size_t k = 0; k < finger.joints.size(); ++k) {
      joints.push_back(c.Joint(finger.joints[k], ff + ".joints[" + std::to_string(k) + "]"));
    }
    if (!c.ok()) return;
    // One motor per finger: it drives one of the finger's joints, or a tendon.
    // Fingers may share one motor (an underactuated hand, e.g. Nao's): then it
    // must pull a tendon over their joints (the sim checks the tendon's joints).
    const int a = m.FindActuator(finger.actuator);
    const int driven = a >= 0 ? m.actuator(a).joint : -1;
    for (size_t g = 0; g < h.fingers.size(); ++g) {
      if (g != f && h.fingers[g].actuator == finger.actuator && driven >= 0) {
        c.Fail(ff + ".actuator", "actuator '" + finger.actuator + "' is shared with finger " +
                                     h.fingers[g].name + " but drives the single joint '" +
                                     m.joint(driven).name +
                                     "'; a motor shared by fingers must act on a tendon "
                                     "over their joints");
        return;
      }
    }
    const bool on_finger = driven < 0 || std::find(joints.begin(), joints.end(), driven) != joints.end();
    if (!on_finger) {
      c.Fail(ff + ".actuator", "actuator '" + finger.actuator + "' drives no joint of finger " +
                                   finger.name);
    }
    c.Actuator(finger.actuator, -1, h.control, ff + ".actuator");
  }
  if (!h.spread_joint.empty()) {
    const int j = c.Joint(h.spread_joint, field + ".spread_joint");
    if (j >= 0) c.Actuator(h.spread_actuator, j, h.control, field + ".spread_actuator");
  }
}

}  // namespace

Status CheckAgainstModel(const RobotDescription& d, const RobotModel& m) {
  Checker c(d, m);
  c.Body(d.base, "base");
  for (size_t i = 0; i < d.chains.size(); ++i) {
    const ChainDescription& chain = d.chains[i];
    CheckChain(c, m, chain, "chains[" + std::to_string(i) + "]",
               chain.name == d.manipulator ? d.tool_frame : "");
    if (!c.ok()) return c.status();
  }
  for (const auto& [chain_name, named] : d.poses) {
    CheckPoses(c, m, d.chain(chain_name), named);
    if (!c.ok()) return c.status();
  }
  for (size_t i = 0; i < d.hands.size(); ++i) {
    CheckHand(c, m, d.hands[i], "hands[" + std::to_string(i) + "]");
  }
  for (size_t i = 0; i < d.cameras.size(); ++i) {
    const CameraDescription& cam = d.cameras[i];
    const std::string field = "cameras[" + std::to_string(i) + "]";
    const int mount = c.Body(cam.mount, field + ".mount");
    if (!cam.optical_frame.empty()) {
      const int s = c.Site(cam.optical_frame, field + ".optical_frame");
      if (s >= 0 && mount >= 0 && m.site(s).body != mount) {
        c.Fail(field + ".optical_frame", "site '" + cam.optical_frame + "' is not on the mount body '" +
                                             cam.mount + "'");
      }
    }
  }
  for (size_t i = 0; i < d.ft_sensors.size(); ++i) {
    c.Site(d.ft_sensors[i].frame, "ft_sensors[" + std::to_string(i) + "].frame");
  }
  for (size_t i = 0; i < d.tactile_arrays.size(); ++i) {
    c.Site(d.tactile_arrays[i].frame, "tactile_arrays[" + std::to_string(i) + "].frame");
  }
  for (size_t i = 0; i < d.collision_allowed_pairs.size(); ++i) {
    const std::string field = "collision.allowed_pairs[" + std::to_string(i) + "]";
    c.Body(d.collision_allowed_pairs[i].first, field);
    c.Body(d.collision_allowed_pairs[i].second, field);
  }
  return c.status();
}

Result<RobotPackage> LoadRobotPackage(const std::string& path) {
  std::error_code ec;
  const bool is_dir = fs::is_directory(path, ec);
  if (!is_dir && !fs::exists(path, ec)) return NotFound("robot package " + path + ": no such folder or file");
  const std::string json_path = is_dir ? (fs::path(path) / "robot.json").string() : path;
  Result<RobotDescription> description = LoadRobotDescription(json_path);
  if (!description.ok()) return description.status();
  const std::string& model_path = description->model_path;
  if (!fs::exists(model_path, ec)) {
    return NotFound("robot description " + json_path + ": field 'model': no file " + model_path);
  }
  Result<RobotModel> model = RobotModel::Load(model_path);
  if (!model.ok()) return model.status();
  AG_RETURN_IF_ERROR(CheckAgainstModel(*description, *model));
  RobotPackage package{fs::path(json_path).parent_path().string(), std::move(description).value(),
                       std::move(model).value()};
  return package;
}

Result<std::vector<std::string>> FindRobotPackages(const std::string& robots_dir) {
  std::error_code ec;
  if (!fs::is_directory(robots_dir, ec)) return NotFound("robot packages: no folder " + robots_dir);
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(robots_dir, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "robot.json")) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Result<ArmKinematics> ChainKinematics(const RobotPackage& package, const std::string& chain_name) {
  const RobotDescription& d = package.description;
  for (const ChainDescription& c : d.chains) {
    if (c.name == chain_name) return ArmKinematics::Create(package.model, c.base, c.tip);
  }
  std::string names;
  for (const ChainDescription& c : d.chains) names += (names.empty() ? "" : ", ") + c.name;
  return InvalidInput(package.dir + "/robot.json: no chain '" + chain_name + "' (chains: " + names +
                      ")");
}

}  // namespace autograsp::robot
