#include "autograsp/robot/robot_description.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "autograsp/common/check.h"
#include "autograsp/common/json_fields_internal.h"

namespace autograsp::robot {
namespace {

using internal::FieldError;
using internal::JsonFields;

/// The format tag every robot.json carries (bumped on incompatible changes).
constexpr const char* kFormat = "autograsp-robot-1";

ControlMode ReadControlMode(const JsonFields& f, const std::string& key,
                            const std::vector<ControlMode>& allowed) {
  const std::string s = f.String(key);
  std::string list;
  for (ControlMode m : allowed) {
    if (s == ControlModeName(m)) return m;
    list += (list.empty() ? "" : ", ") + std::string(ControlModeName(m));
  }
  throw FieldError{f.Name(key), "unknown control mode '" + s + "' (allowed here: " + list + ")"};
}

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ChainDescription ReadChain(const JsonFields& f) {
  f.CheckKnownKeys({"name", "base", "tip", "joints", "actuators", "control", "home_q",
                    "max_velocity_rad_s", "max_acceleration_rad_s2"});
  ChainDescription c;
  c.name = f.String("name");
  c.base = f.String("base");
  c.tip = f.String("tip");
  c.joints = f.Strings("joints");
  c.actuators = f.Strings("actuators", c.joints.size());
  c.control = ReadControlMode(f, "control",
                              {ControlMode::kTorque, ControlMode::kPosition, ControlMode::kVelocity});
  c.home_q = ToVector(f.Numbers("home_q", c.joints.size()));
  for (auto [key, out, what] :
       {std::tuple{"max_velocity_rad_s", &c.max_velocity_rad_s, "a speed limit"},
        std::tuple{"max_acceleration_rad_s2", &c.max_acceleration_rad_s2, "an acceleration limit"}}) {
    if (!f.Has(key)) continue;
    *out = ToVector(f.Numbers(key, c.joints.size()));
    for (Eigen::Index i = 0; i < out->size(); ++i) {
      if (!((*out)[i] > 0) || !std::isfinite((*out)[i])) {
        throw FieldError{f.Name(key) + "[" + std::to_string(i) + "]",
                         std::string(what) + " must be > 0 (and finite)"};
      }
    }
  }
  return c;
}

FingerDescription ReadFinger(const JsonFields& f) {
  f.CheckKnownKeys({"name", "joints", "coupling", "actuator", "strain_sensor"});
  FingerDescription d;
  d.name = f.String("name");
  d.joints = f.Strings("joints");
  d.coupling = f.Numbers("coupling", d.joints.size());
  for (size_t k = 0; k < d.coupling.size(); ++k) {
    if (!(d.coupling[k] > 0)) {
      throw FieldError{f.Name("coupling") + "[" + std::to_string(k) + "]",
                       "a coupling ratio must be > 0"};
    }
  }
  d.actuator = f.String("actuator");
  d.strain_sensor = f.String("strain_sensor", "");
  if (!d.strain_sensor.empty() &&
      std::find(d.joints.begin(), d.joints.end(), d.strain_sensor) == d.joints.end()) {
    throw FieldError{f.Name("strain_sensor"), "'" + d.strain_sensor +
                                                  "' is not one of the finger's joints (the "
                                                  "strain gauge measures one of them)"};
  }
  return d;
}

HandDescription ReadHand(const JsonFields& f) {
  HandDescription h;
  h.name = f.String("name");
  const std::string kind = f.String("kind");
  h.mount = f.String("mount");
  h.max_force_N = f.Positive("max_force_N");
  if (kind == HandKindName(HandKind::kParallelJaw)) {
    f.CheckKnownKeys({"name", "kind", "mount", "control", "max_force_N", "joints", "actuators",
                      "pads", "home_opening_m", "min_opening_m", "max_opening_m"});
    h.kind = HandKind::kParallelJaw;
    h.control = ReadControlMode(f, "control", {ControlMode::kForce});
    h.joints = f.Strings("joints", 2);
    h.actuators = f.Strings("actuators", 2);
    h.pads = f.Strings("pads", 2);
    h.home_opening_m = f.NonNegative("home_opening_m");
    h.min_opening_m = f.NonNegative("min_opening_m");
    h.max_opening_m = f.Positive("max_opening_m");
    if (h.max_opening_m <= h.min_opening_m) {
      throw FieldError{f.Name("max_opening_m"), "must be > min_opening_m"};
    }
  } else if (kind == HandKindName(HandKind::kMultiFinger)) {
    f.CheckKnownKeys({"name", "kind", "mount", "control", "max_force_N", "fingers",
                      "spread_joint", "spread_actuator", "breakaway"});
    h.kind = HandKind::kMultiFinger;
    h.control = ReadControlMode(f, "control",
                                {ControlMode::kPosition, ControlMode::kVelocity, ControlMode::kTorque});
    for (const JsonFields& finger : f.Objects("fingers")) h.fingers.push_back(ReadFinger(finger));
    if (h.fingers.empty()) throw FieldError{f.Name("fingers"), "a hand needs at least one finger"};
    h.spread_joint = f.String("spread_joint", "");
    h.spread_actuator = f.String("spread_actuator", "");
    if (h.spread_joint.empty() != h.spread_actuator.empty()) {
      throw FieldError{f.Name("spread_actuator"),
                       "spread_joint and spread_actuator come together"};
    }
    h.breakaway = f.Has("breakaway") && f.Boolean("breakaway");
  } else {
    throw FieldError{f.Name("kind"), "unknown hand kind '" + kind + "' (known: parallel_jaw, multi_finger)"};
  }
  return h;
}

CameraDescription ReadCamera(const JsonFields& f) {
  f.CheckKnownKeys({"name", "mount", "optical_frame", "width", "height", "depth"});
  CameraDescription c;
  c.name = f.String("name");
  c.mount = f.String("mount");
  c.optical_frame = f.String("optical_frame", "");
  c.width = f.PositiveInt("width");
  c.height = f.PositiveInt("height");
  if (f.Has("depth")) c.depth = f.Boolean("depth");
  return c;
}

template <typename T>
void CheckUnique(const std::vector<T>& v, const std::string& field) {
  std::set<std::string> seen;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!seen.insert(v[i].name).second) {
      throw FieldError{field + "[" + std::to_string(i) + "].name",
                       "the name '" + v[i].name + "' is used twice"};
    }
  }
}

template <typename T>
std::string Names(const std::vector<T>& v) {
  std::string s;
  for (const T& e : v) s += (s.empty() ? "" : ", ") + e.name;
  return s.empty() ? "none" : s;
}

template <typename T>
const T* FindNamed(const std::vector<T>& v, const std::string& name) {
  for (const T& e : v) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

/// robot.json "poses": chain name -> pose name -> one value per joint of that
/// chain (the limits are checked against the model in CheckAgainstModel).
void ReadPoses(const JsonFields& poses, const nlohmann::json& j, RobotDescription& d) {
  for (const auto& [chain_name, chain_poses] : j.items()) {
    if (chain_name.rfind("_comment", 0) == 0) continue;
    const ChainDescription* chain = FindNamed(d.chains, chain_name);
    if (!chain) {
      throw FieldError{poses.Name(chain_name),
                       "no chain named '" + chain_name + "' (chains: " + Names(d.chains) + ")"};
    }
    const JsonFields named = poses.Child(chain_name);
    std::map<std::string, Eigen::VectorXd>& out = d.poses[chain_name];
    for (const auto& [pose_name, values] : chain_poses.items()) {
      if (pose_name.rfind("_comment", 0) == 0) continue;
      out[pose_name] = ToVector(named.Numbers(pose_name, chain->joints.size()));
    }
    if (out.empty()) {
      throw FieldError{poses.Name(chain_name), "expected at least one named pose of chain '" +
                                                   chain_name + "' (pose name -> joint values)"};
    }
  }
}

RobotDescription Parse(const nlohmann::json& root, const std::string& json_path) {
  const JsonFields top(root, "");
  top.CheckKnownKeys({"format", "name", "summary", "model", "base", "chains", "manipulator",
                      "hands", "cameras", "camera_roles", "ft_sensors", "tactile_arrays", "neck",
                      "scenes", "calibrations", "collision", "poses"});
  const std::string format = top.String("format");
  if (format != kFormat) {
    throw FieldError{"format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\""};
  }
  RobotDescription d;
  d.path = json_path;
  d.name = top.String("name");
  d.summary = top.String("summary", "");
  const std::filesystem::path dir = std::filesystem::path(json_path).parent_path();
  d.model_path = (dir / top.String("model")).lexically_normal().string();
  d.base = top.String("base");

  for (const JsonFields& c : top.Objects("chains")) d.chains.push_back(ReadChain(c));
  if (d.chains.empty()) throw FieldError{"chains", "a robot needs at least one chain"};
  CheckUnique(d.chains, "chains");

  const JsonFields manip = top.Child("manipulator");
  manip.CheckKnownKeys({"chain", "tool_frame", "hand"});
  d.manipulator = manip.String("chain");
  d.tool_frame = manip.String("tool_frame");
  d.hand = manip.String("hand");
  if (!FindNamed(d.chains, d.manipulator)) {
    throw FieldError{"manipulator.chain",
                     "no chain named '" + d.manipulator + "' (chains: " + Names(d.chains) + ")"};
  }

  for (const JsonFields& h : top.Objects("hands")) d.hands.push_back(ReadHand(h));
  CheckUnique(d.hands, "hands");
  if (!FindNamed(d.hands, d.hand)) {
    throw FieldError{"manipulator.hand",
                     "no hand named '" + d.hand + "' (hands: " + Names(d.hands) + ")"};
  }

  if (top.Has("cameras")) {
    for (const JsonFields& c : top.Objects("cameras")) d.cameras.push_back(ReadCamera(c));
  }
  CheckUnique(d.cameras, "cameras");
  if (top.Has("camera_roles")) {
    const JsonFields roles = top.Child("camera_roles");
    for (const auto& [role, value] : root.at("camera_roles").items()) {
      const std::string cam = roles.String(role);
      if (!FindNamed(d.cameras, cam)) {
        throw FieldError{roles.Name(role),
                         "no camera named '" + cam + "' (cameras: " + Names(d.cameras) + ")"};
      }
      d.camera_roles[role] = cam;
    }
  }

  if (top.Has("ft_sensors")) {
    for (const JsonFields& f : top.Objects("ft_sensors")) {
      f.CheckKnownKeys({"name", "frame", "max_force_N", "max_torque_Nm"});
      d.ft_sensors.push_back(
          {f.String("name"), f.String("frame"), f.Positive("max_force_N"), f.Positive("max_torque_Nm")});
    }
  }
  CheckUnique(d.ft_sensors, "ft_sensors");
  if (top.Has("tactile_arrays")) {
    for (const JsonFields& f : top.Objects("tactile_arrays")) {
      f.CheckKnownKeys({"name", "frame", "rows", "cols", "cell_m"});
      d.tactile_arrays.push_back({f.String("name"), f.String("frame"), f.PositiveInt("rows"),
                                  f.PositiveInt("cols"), f.Positive("cell_m")});
    }
  }
  CheckUnique(d.tactile_arrays, "tactile_arrays");
  d.neck = top.String("neck", "");
  if (!d.neck.empty() && !FindNamed(d.chains, d.neck)) {
    throw FieldError{"neck", "no chain named '" + d.neck + "' (chains: " + Names(d.chains) + ")"};
  }
  if (top.Has("collision")) {
    const JsonFields collision = top.Child("collision");
    collision.CheckKnownKeys({"allowed_pairs"});
    if (collision.Has("allowed_pairs")) {
      const auto& pairs = root.at("collision").at("allowed_pairs");
      const std::string field = "collision.allowed_pairs";
      if (!pairs.is_array()) throw FieldError{field, "expected an array of [body, body] pairs"};
      for (size_t i = 0; i < pairs.size(); ++i) {
        const auto& p = pairs[i];
        if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string() ||
            p[0].get<std::string>().empty() || p[1].get<std::string>().empty()) {
          throw FieldError{field + "[" + std::to_string(i) + "]",
                           "expected a pair of body names, e.g. [\"link1\", \"link3\"]"};
        }
        d.collision_allowed_pairs.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
      }
    }
  }
  if (top.Has("poses")) ReadPoses(top.Child("poses"), root.at("poses"), d);
  for (auto [key, paths] : {std::pair{"scenes", &d.scenes}, std::pair{"calibrations", &d.calibrations}}) {
    if (!top.Has(key)) continue;
    const JsonFields files = top.Child(key);
    for (const auto& [name, value] : root.at(key).items()) {
      if (name.rfind("_comment", 0) == 0) continue;
      (*paths)[name] = (dir / files.String(name)).lexically_normal().string();
    }
  }
  return d;
}

}  // namespace

const char* ControlModeName(ControlMode mode) {
  switch (mode) {
    case ControlMode::kTorque: return "torque";
    case ControlMode::kPosition: return "position";
    case ControlMode::kVelocity: return "velocity";
    case ControlMode::kForce: return "force";
  }
  return "?";
}

const char* HandKindName(HandKind kind) {
  switch (kind) {
    case HandKind::kParallelJaw: return "parallel_jaw";
    case HandKind::kMultiFinger: return "multi_finger";
  }
  return "?";
}

const ChainDescription& RobotDescription::chain(const std::string& chain_name) const {
  if (const ChainDescription* c = FindNamed(chains, chain_name)) return *c;
  throw UsageError("RobotDescription " + path + ": no chain '" + chain_name + "' (chains: " +
                   Names(chains) + ")");
}

const HandDescription& RobotDescription::manipulator_hand() const {
  if (const HandDescription* h = FindNamed(hands, hand)) return *h;
  throw UsageError("RobotDescription " + path + ": no hand '" + hand + "'");
}

const CameraDescription& RobotDescription::camera(const std::string& camera_name) const {
  if (const CameraDescription* c = FindNamed(cameras, camera_name)) return *c;
  throw UsageError("RobotDescription " + path + ": no camera '" + camera_name + "' (cameras: " +
                   Names(cameras) + ")");
}

Result<CameraDescription> RobotDescription::CameraForRole(const std::string& role) const {
  auto it = camera_roles.find(role);
  if (it == camera_roles.end()) {
    std::string roles;
    for (const auto& [r, c] : camera_roles) roles += (roles.empty() ? "" : ", ") + r;
    return NotFound("robot " + name + " (" + path + "): no camera has the role '" + role +
                    "' (field camera_roles has: " + (roles.empty() ? "none" : roles) + ")");
  }
  return camera(it->second);
}

Result<Eigen::VectorXd> RobotDescription::NamedPose(const std::string& chain_name,
                                                    const std::string& pose) const {
  const auto chain_it = poses.find(chain_name);
  if (chain_it != poses.end()) {
    const auto it = chain_it->second.find(pose);
    if (it != chain_it->second.end()) return it->second;
  }
  std::string known;
  if (chain_it != poses.end()) {
    for (const auto& [pose_name, q] : chain_it->second)
      known += (known.empty() ? "" : ", ") + pose_name;
  }
  return NotFound("robot " + name + " (" + path + "): field 'poses." + chain_name +
                  "': no pose named '" + pose + "' (poses of chain " + chain_name + ": " +
                  (known.empty() ? "none" : known) + ")");
}

Result<RobotDescription> LoadRobotDescription(const std::string& json_path) {
  return internal::ParseJsonFile<RobotDescription>(
      "robot description", json_path,
      [&](const nlohmann::json& root) { return Parse(root, json_path); });
}

}  // namespace autograsp::robot
