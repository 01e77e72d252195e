#include "autograsp/eval/pick_place_trial.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <tuple>

#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/pick_place_suite.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/robot_description.h"
#include "autograsp/sim/scene_config.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/task/pick_place_actions.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::eval {

Status PickPlaceTrialOptions::Check() const {
  if (!(pixel_noise_sigma >= 0 && pixel_noise_sigma < 100)) {
    return InvalidInput("pixel_noise_sigma must be in [0, 100)");
  }
  if (!(max_tilt_deg > 0 && max_tilt_deg < 90))
    return InvalidInput("max_tilt_deg must be in (0, 90)");
  if (!(replay_rate_hz >= 0 && replay_rate_hz <= 1000)) {
    return InvalidInput("replay_rate_hz must be in [0, 1000] Hz (0: no replay)");
  }
  return faults.Check();
}

std::map<std::string, std::string> PickPlaceMetricUnits() {
  return {{"position_error_mm", "mm"},
          {"orientation_error_deg", "deg"},
          {"place_error_mm", "mm"},
          {"calibration_rms_px", "px"},
          {"baseline_error_mm", "mm"},
          {"object_position_error_mm", "mm"},
          {"hand_eye_error_mm", "mm"},
          {"hand_eye_error_deg", "deg"},
          {"limit_violations", "count"},
          {"scene_rejected_draws", "count"},
          {"limit_peak_joint_position", "ratio"},
          {"limit_peak_joint_velocity", "ratio"},
          {"limit_peak_joint_torque", "ratio"},
          {"limit_peak_contact_force", "ratio"},
          {"limit_peak_table_speed", "ratio"}};
}

Result<PickPlaceRobotDefaults> PickPlaceDefaultsForRobot(const std::string& root,
                                                         const std::string& robot) {
  std::string json;
  if (robot.empty()) {
    Result<sim::SceneConfig> scene =
        sim::LoadSceneConfig(ResolvePath(root, kDefaultPickPlaceScene));
    if (!scene.ok()) return scene.status();
    json = scene->robot_package + "/robot.json";
  } else {
    json = ResolvePath(root, "models/robots/" + robot + "/robot.json");
  }
  Result<robot::RobotDescription> d = robot::LoadRobotDescription(json);
  if (!d.ok()) return d.status();
  PickPlaceRobotDefaults out;
  for (auto [field, files, key, value] :
       {std::tuple{"scenes.pick_place", &d->scenes, "pick_place", &out.scene},
        std::tuple{"calibrations.stereo", &d->calibrations, "stereo", &out.calibration_file}}) {
    auto it = files->find(key);
    if (it == files->end()) {
      return InvalidInput("robot description " + json + ": field '" + field +
                          "': missing (the pick-and-place default for robot " + d->name + ")");
    }
    *value = it->second;
  }
  for (const auto& [key, file] : d->scenes) {
    if (key == "pick_place") out.named_scenes["default"] = file;
    if (key.rfind("pick_place_", 0) == 0) out.named_scenes[key.substr(11)] = file;
  }
  return out;
}

namespace {

/// The first of `names` that `pred` holds for, or nullptr.
template <class Pred>
const std::string* FirstWhere(const std::vector<std::string>& names, Pred pred) {
  for (const std::string& n : names) {
    if (pred(n)) return &n;
  }
  return nullptr;
}

}  // namespace

Result<PickPlaceRoles> ReadPickPlaceRoles(const task::TaskTree& tree) {
  PickPlaceRoles roles;
  struct Source {
    const char* tag;
    const char* port;
    std::string* role;
  };
  const Source sources[] = {
      {"ComputeGrasp", "item", &roles.item},    {"CarryOver", "item", &roles.item},
      {"Place", "item", &roles.item},           {"CarryOver", "obstacle", &roles.obstacle},
      {"CarryOver", "target", &roles.target},   {"ComputeGrasp", "place_on", &roles.target},
      {"Place", "target", &roles.target},       {"CarryPlanned", "item", &roles.item},
      {"CarryPlanned", "target", &roles.target}};
  Status bad;
  bool planned_carry = false;
  const std::function<void(const task::TaskNode&)> visit = [&](const task::TaskNode& n) {
    if (n.tag == "CarryPlanned") planned_carry = true;
    for (const Source& src : sources) {
      if (n.tag != src.tag) continue;
      auto it = n.attributes.find(src.port);
      if (it == n.attributes.end()) continue;
      if (!src.role->empty() && *src.role != it->second && bad.ok()) {
        bad = InvalidInput(tree.source + ":" + std::to_string(n.line) + ": <" + n.tag +
                           ">: port '" + src.port + "' names '" + it->second +
                           "' but another action names '" + *src.role + "' for that role");
      }
      if (src.role->empty()) *src.role = it->second;
    }
    for (const task::TaskNode& c : n.children) visit(c);
  };
  for (const auto& [id, root] : tree.trees) visit(root);
  if (!bad.ok()) return bad;
  for (const auto& [role, value] : {std::pair{"item (ComputeGrasp item)", &roles.item},
                                    std::pair{"obstacle (CarryOver obstacle)", &roles.obstacle},
                                    std::pair{"target (Place target)", &roles.target}}) {
    if (value->empty() && !(value == &roles.obstacle && planned_carry)) {
      return InvalidInput(tree.source + ": no " + std::string(role) +
                          ": a pick-and-place task names its item, obstacle and target "
                          "(or carries with CarryPlanned, which avoids every other object)");
    }
  }
  return roles;
}

Result<PickPlaceTrialResult> RunPickPlaceTrial(int trial, uint64_t seed,
                                               const PickPlaceTrialOptions& o,
                                               const ProgressFn& progress) {
  AG_RETURN_IF_ERROR(o.Check());
  WallTimer wall;
  std::string calibration_file = o.calibration_file;
  std::optional<CalibrationSessionResult> calibrated;
  if (!o.calibrate_to.empty()) {
    // Start-up calibration of this robot instance (its own world: the
    // session clears the table).
    Result<CalibrationSessionResult> cal =
        CalibrateAndSave(ResolvePath(o.root_dir, o.scene), seed, o.calibration, o.calibrate_to,
                         o.pixel_noise_sigma, o.instance_errors);
    if (!cal.ok()) {
      // A bad file or option is the caller's error; a robot that could not
      // calibrate itself (board not seen, views out of reach) fails its trial.
      if (cal.status().code() == StatusCode::kInvalidInput) return cal.status();
      PickPlaceTrialResult failed;
      failed.record.trial = trial;
      failed.record.seed = seed;
      failed.record.success = false;
      failed.record.failure_reason = "calibration: " + cal.status().ToString();
      failed.record.wall_time_s = wall.ElapsedMs() / 1e3;
      failed.outcome.status = cal.status();
      failed.outcome.failed_action = "calibration";
      return failed;
    }
    calibrated = std::move(cal).value();
    calibration_file = o.calibrate_to;
  }
  sim::SimOptions so;
  so.scene_path = ResolvePath(o.root_dir, o.scene);
  so.seed = seed;
  so.noise.pixel_sigma = o.pixel_noise_sigma;
  so.randomize_lighting = o.randomize_lighting;
  so.frame_drop_probability = o.frame_drop_probability;
  so.streams = o.streams;
  so.instance_errors = o.instance_errors;
  so.faults = o.faults;
  Result<std::unique_ptr<sim::SimWorld>> world = sim::SimWorld::Create(so);
  if (!world.ok()) return world.status();
  sim::SimWorld& sim = **world;

  task::TaskSettings settings;
  settings.root_dir = o.root_dir;
  // Which robot this is (its own description), not anything about the world.
  settings.robot_package = sim.scene().robot_package;
  settings.calibration_file = calibration_file;
  settings.keep_diagnostics = o.keep_diagnostics;
  if (!sim.scene().robot_object_library.empty()) {
    settings.object_library = sim.scene().robot_object_library;
  }
  settings.orientation_estimator = o.orientation_estimator;
  settings.orientation_weights = o.orientation_weights;
  // The models of objects whose size the scene drew (sizes, never poses).
  for (size_t i = 0; i < sim.scene().objects.size(); ++i) {
    const sim::DrawnObject& drawn = sim.scene_draw().objects[i];
    if (drawn.resized) {
      settings.object_sizes_m[sim.scene().objects[i].name] =
          Vec3(drawn.size_m[0], drawn.size_m[1], drawn.size_m[2]);
    }
  }
  task::TaskContext ctx(sim, settings);
  AG_RETURN_IF_ERROR(ctx.Initialize());

  Result<task::TaskTree> tree = task::ParseTaskFile(ResolvePath(o.root_dir, o.task));
  if (!tree.ok()) return tree.status();
  task::ActionRegistry registry;
  task::RegisterPickPlaceActions(registry);
  Result<task::ExecutableTree> exe = task::ExecutableTree::Build(*tree, registry);
  if (!exe.ok()) return exe.status();
  Result<PickPlaceRoles> roles = ReadPickPlaceRoles(*tree);
  if (!roles.ok()) return roles.status();

  PickPlaceTrialResult result;
  if (o.replay_rate_hz > 0) sim.StartReplay(o.replay_rate_hz);
  result.outcome = exe->Run(ctx, progress);
  result.replay = sim.TakeReplay();

  // ---- Scoring from ground truth (eval only). ----
  const sim::GroundTruth truth = sim.ReadGroundTruth();
  TrialRecord& rec = result.record;
  rec.trial = trial;
  rec.seed = seed;
  if (calibrated) {
    rec.metrics["calibration_rms_px"].push_back(calibrated->calibration.rms_px);
    rec.metrics["baseline_error_mm"].push_back(calibrated->baseline_error_mm);
    for (const MountError& e : calibrated->mount_errors) {
      rec.metrics["hand_eye_error_mm"].push_back(e.position_mm);
      rec.metrics["hand_eye_error_deg"].push_back(e.rotation_deg);
    }
  }
  const Pose& X_WB = truth.X_WB;
  // The roles the task file names; the scene must hold those objects.
  const sim::ObjectTruth* item = truth.FindObject(roles->item);
  const sim::ObjectTruth* target = truth.FindObject(roles->target);
  for (const auto& [role, name, found] :
       {std::tuple{"item", &roles->item, item}, std::tuple{"target", &roles->target, target}}) {
    if (!found) {
      return InvalidInput("task " + tree->source + ": the " + std::string(role) + " '" + *name +
                          "' is not an object of scene " + so.scene_path);
    }
  }
  // The obstacles: the one the task names, or (a CarryPlanned task) every
  // other object of the scene.
  std::vector<std::string> obstacles;
  if (!roles->obstacle.empty()) {
    if (!truth.FindObject(roles->obstacle)) {
      return InvalidInput("task " + tree->source + ": the obstacle '" + roles->obstacle +
                          "' is not an object of scene " + so.scene_path);
    }
    obstacles.push_back(roles->obstacle);
  } else {
    for (const sim::ObjectTruth& o : truth.objects) {
      if (o.name != roles->item && o.name != roles->target) obstacles.push_back(o.name);
    }
  }
  const auto is_obstacle = [&](const std::string& name) {
    return std::find(obstacles.begin(), obstacles.end(), name) != obstacles.end();
  };
  // Perception: each item's estimate against its true centre. The item is
  // scored against where it stood when perceived (it has moved since).
  const std::vector<sim::PlanarPose>& placed = sim.placements();
  const sim::PlanarPose& item0 = placed[sim.scene().ObjectIndex(roles->item)];
  const double z_item0 = truth.table_top.X_WO.translation().z() + truth.table_top.half_size_m.z() +
                         item->box.half_size_m.z();
  const Vec3 p_W_item0(item0.x_m, item0.y_m, z_item0);
  for (const auto& [name, perceived] : ctx.world.items) {
    const sim::ObjectTruth* o = truth.FindObject(name);
    if (!o) continue;
    const Vec3 p_true = name == roles->item ? p_W_item0 : o->box.X_WO.translation();
    const double err_mm = (X_WB * perceived.p_B - p_true).norm() * 1e3;
    rec.metrics["position_error_mm"].push_back(err_mm);
    if (name != roles->item) continue;
    rec.metrics["object_position_error_mm"].push_back(err_mm);
    if (perceived.yaw_B) {
      const double yaw_W = *perceived.yaw_B + std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0));
      rec.metrics["orientation_error_deg"].push_back(
          PeriodicAngleDistance(yaw_W, item0.yaw_rad, M_PI) * 180 / M_PI);
    }
  }
  const Vec3 d = item->box.X_WO.translation() - target->box.X_WO.translation();
  const double place_err_m = d.head<2>().norm();
  rec.metrics["place_error_mm"].push_back(place_err_m * 1e3);
  // Draws the scene generator rejected before this trial's scene (by reason
  // in the summary's scene_rejections).
  int rejected = 0;
  for (const auto& [why, n] : sim.scene_draw().rejected) rejected += n;
  rec.metrics["scene_rejected_draws"].push_back(rejected);

  // Success: the task ended ok, the item rests on the target (touching it,
  // its centre over the target, at resting height), upright, and nothing
  // touched the obstacle.
  const double rest_z =
      target->box.X_WO.translation().z() + target->box.half_size_m.z() + item->box.half_size_m.z();
  const bool over_target = std::fabs(d.x()) <= target->box.half_size_m.x() &&
                           std::fabs(d.y()) <= target->box.half_size_m.y();
  const bool resting = std::fabs(item->box.X_WO.translation().z() - rest_z) < 0.005;
  const bool on_target = std::find(item->touching.begin(), item->touching.end(), roles->target) !=
                         item->touching.end();
  const double tilt_deg =
      std::acos(std::clamp(item->box.X_WO.linear()(2, 2), -1.0, 1.0)) * 180 / M_PI;
  const bool upright = tilt_deg <= o.max_tilt_deg;
  // Safety: every limit the monitor saw exceeded, and contacts the task did
  // not intend (the robot may touch the item, and the target it puts it on).
  rec.metrics["limit_violations"].push_back(static_cast<double>(truth.limits.violations.size()));
  for (const auto& [kind, ratio] : truth.limits.peak_ratio) {
    rec.metrics["limit_peak_" + kind].push_back(ratio);
  }
  std::string unintended;
  for (const std::string& touched : truth.contacts.robot_touched) {
    if (touched != roles->item && touched != roles->target && !is_obstacle(touched)) {
      unintended = touched;
      break;
    }
  }
  std::string reason;
  if (!result.outcome.status.ok()) {
    reason = result.outcome.failed_action + ": " + result.outcome.status.ToString();
  } else if (!truth.limits.violations.empty()) {
    reason = "limits: " + truth.limits.violations.front().ToString();
    if (truth.limits.violations.size() > 1) {
      reason += " (and " + std::to_string(truth.limits.violations.size() - 1) + " more)";
    }
  } else if (truth.contacts.robot_touched_table) {
    reason = "scoring: the robot touched the table";
  } else if (!unintended.empty()) {
    reason = "scoring: the robot touched " + unintended + ", which the task does not handle";
  } else if (const std::string* hit = FirstWhere(obstacles, [&](const std::string& name) {
               return truth.contacts.ObjectsTouched(roles->item, name);
             })) {
    reason = "scoring: the item " + roles->item + " touched the obstacle " + *hit;
  } else if (const std::string* touched = FirstWhere(obstacles, [&](const std::string& name) {
               return truth.contacts.RobotTouched(name);
             })) {
    reason = "scoring: the robot touched the obstacle " + *touched;
    // Which link, when, and in which action (a detail after the class).
    const auto& c = truth.contacts;
    for (size_t k = 0; k < c.robot_touched.size(); ++k) {
      if (c.robot_touched[k] != *touched || k >= c.robot_touched_at_s.size()) continue;
      std::string action;
      for (const auto& r : result.outcome.records) {
        if (r.start_time_s <= c.robot_touched_at_s[k] && c.robot_touched_at_s[k] <= r.end_time_s) {
          action = r.name;
        }
      }
      reason += " (first with " + c.robot_touched_by[k] +
                " at t = " + FormatFixed(c.robot_touched_at_s[k], 2) + " s" +
                (action.empty() ? "" : ", in " + action) + ")";
    }
  } else if (!on_target || !over_target || !resting) {
    reason = "scoring: the item " + roles->item + " is not resting on the target " + roles->target +
             " (centre " + std::to_string(place_err_m * 1e3) + " mm from its centre)";
  } else if (!upright) {
    reason = "scoring: the item " + roles->item + " is tilted " + std::to_string(tilt_deg) + " deg";
  }
  rec.success = reason.empty();
  rec.failure_reason = reason;
  for (const auto& r : result.outcome.records) {
    std::string stage = r.tag;
    for (auto& c : stage) c = static_cast<char>(std::tolower(c));
    rec.timings_ms["action_" + stage].push_back(r.compute_ms);
  }
  for (const auto& [stage, v] : ctx.timings_ms) rec.timings_ms[stage] = v;
  rec.sim_time_s = sim.time_s();
  rec.wall_time_s = wall.ElapsedMs() / 1e3;
  result.diagnostics = std::move(ctx.diagnostics);
  return result;
}

}  // namespace autograsp::eval
