#include "autograsp/sim/scene_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace autograsp::sim {
namespace {

using nlohmann::json;

/// Thrown inside the parser only; LoadSceneConfig turns it into a Status.
struct FieldError {
  std::string field;
  std::string problem;
};

/// Reads typed fields of a JSON object, naming each by its dotted path.
class Reader {
 public:
  Reader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw FieldError{Name(""), "expected an object, got " + TypeOf(j_)};
  }

  Reader Child(const std::string& key) const { return Reader(Get(key), Name(key)); }

  std::string String(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_string()) throw FieldError{Name(key), "expected a string, got " + TypeOf(v)};
    const std::string s = v.get<std::string>();
    if (s.empty()) throw FieldError{Name(key), "expected a non-empty string"};
    return s;
  }

  double Number(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_number()) throw FieldError{Name(key), "expected a number, got " + TypeOf(v)};
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw FieldError{Name(key), "expected a finite number"};
    return x;
  }

  double NonNegative(const std::string& key) const {
    const double x = Number(key);
    if (x < 0) throw FieldError{Name(key), "expected >= 0, got " + std::to_string(x)};
    return x;
  }

  int PositiveInt(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_number_integer() || v.get<long long>() <= 0) {
      throw FieldError{Name(key), "expected a positive integer, got " + v.dump()};
    }
    return v.get<int>();
  }

  std::vector<double> Numbers(const std::string& key, size_t n) const {
    const json& v = Get(key);
    if (!v.is_array() || v.size() != n) {
      throw FieldError{Name(key),
                       "expected an array of " + std::to_string(n) + " numbers, got " + v.dump()};
    }
    std::vector<double> out;
    for (const json& e : v) {
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        throw FieldError{Name(key), "expected finite numbers, got " + v.dump()};
      }
      out.push_back(e.get<double>());
    }
    return out;
  }

  std::vector<std::string> Strings(const std::string& key, size_t n_or_zero) const {
    const json& v = Get(key);
    if (!v.is_array() || v.empty() || (n_or_zero != 0 && v.size() != n_or_zero)) {
      throw FieldError{Name(key),
                       "expected an array of " +
                           (n_or_zero ? std::to_string(n_or_zero) : std::string("1 or more")) +
                           " strings, got " + v.dump()};
    }
    std::vector<std::string> out;
    for (const json& e : v) {
      if (!e.is_string() || e.get<std::string>().empty()) {
        throw FieldError{Name(key), "expected non-empty strings, got " + v.dump()};
      }
      out.push_back(e.get<std::string>());
    }
    return out;
  }

  /// A [lo, hi] pair with lo <= hi.
  std::pair<double, double> Interval(const std::string& key) const {
    const std::vector<double> v = Numbers(key, 2);
    if (v[0] > v[1]) throw FieldError{Name(key), "expected [lo, hi] with lo <= hi"};
    return {v[0], v[1]};
  }

 private:
  const json& Get(const std::string& key) const {
    auto it = j_.find(key);
    if (it == j_.end()) throw FieldError{Name(key), "missing"};
    return *it;
  }
  std::string Name(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(top level)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  static std::string TypeOf(const json& v) { return v.type_name(); }

  const json& j_;
  std::string path_;
};

PlanarRegion ReadRegion(const Reader& r) {
  PlanarRegion g;
  std::tie(g.x_min_m, g.x_max_m) = r.Interval("x");
  std::tie(g.y_min_m, g.y_max_m) = r.Interval("y");
  std::tie(g.yaw_min_rad, g.yaw_max_rad) = r.Interval("yaw");
  return g;
}

ItemNames ReadItem(const Reader& r) { return ItemNames{r.String("body"), r.String("geom")}; }

SceneConfig Parse(const json& root, const std::string& json_path) {
  const Reader top(root, "");
  SceneConfig c;
  c.json_path = json_path;
  const std::filesystem::path dir = std::filesystem::path(json_path).parent_path();
  c.mjcf_path = (dir / top.String("mjcf")).lexically_normal().string();

  const Reader image = top.Child("image");
  c.image_width = image.PositiveInt("width");
  c.image_height = image.PositiveInt("height");
  c.settle_s = top.NonNegative("settle_s");

  const Reader table = top.Child("table");
  c.table_body = table.String("body");
  c.table_top_geom = table.String("top_geom");

  const Reader items = top.Child("items");
  c.object = ReadItem(items.Child("object"));
  c.object_region = ReadRegion(items.Child("object").Child("region"));
  c.pad = ReadItem(items.Child("pad"));
  c.pad_region = ReadRegion(items.Child("pad").Child("region"));
  c.obstacle = ReadItem(items.Child("obstacle"));
  c.obstacle_jitter_m = items.Child("obstacle").NonNegative("jitter_m");

  const Reader robot = top.Child("robot");
  RobotNames& n = c.robot;
  n.base_body = robot.String("base_body");
  n.arm_joints = robot.Strings("arm_joints", 7);
  n.arm_motors = robot.Strings("arm_motors", 7);
  c.home_q = robot.Numbers("home_q", 7);
  n.grip_site = robot.String("grip_site");
  const Reader gripper = robot.Child("gripper");
  n.finger_joints = gripper.Strings("joints", 2);
  n.finger_motors = gripper.Strings("motors", 2);
  n.finger_pads = gripper.Strings("pads", 2);
  c.gripper_home_opening_m = gripper.NonNegative("home_opening_m");
  n.left_arm_joints = robot.Strings("left_arm_joints", 7);
  n.left_arm_servos = robot.Strings("left_arm_servos", 7);
  c.left_hold_q = robot.Numbers("left_hold_q", 7);

  c.cameras = top.Strings("cameras", 0);

  const Reader board = top.Child("chessboard");
  c.chessboard.body = board.String("body");
  c.chessboard.inner_cols = board.PositiveInt("inner_cols");
  c.chessboard.inner_rows = board.PositiveInt("inner_rows");
  c.chessboard.square_m = board.Number("square_m");
  if (c.chessboard.square_m <= 0) throw FieldError{"chessboard.square_m", "expected > 0"};
  return c;
}

}  // namespace

Result<SceneConfig> LoadSceneConfig(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) return NotFound("scene file " + json_path + ": cannot be opened");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    return InvalidInput("scene file " + json_path + ": not valid JSON: " + e.what());
  }
  try {
    return Parse(root, json_path);
  } catch (const FieldError& e) {
    return InvalidInput("scene file " + json_path + ": field '" + e.field + "': " + e.problem);
  }
}

}  // namespace autograsp::sim
