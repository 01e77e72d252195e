#include "autograsp/eval/pick_place_trial.h"

#include <cmath>
#include <optional>
#include <tuple>

#include "autograsp/common/files.h"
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
  if (!(max_tilt_deg > 0 && max_tilt_deg < 90)) return InvalidInput("max_tilt_deg must be in (0, 90)");
  return Status::Ok();
}

std::map<std::string, std::string> PickPlaceMetricUnits() {
  return {{"position_error_mm", "mm"},     {"orientation_error_deg", "deg"},
          {"place_error_mm", "mm"},        {"calibration_rms_px", "px"},
          {"baseline_error_mm", "mm"},     {"object_position_error_mm", "mm"},
          {"hand_eye_error_mm", "mm"},     {"hand_eye_error_deg", "deg"}};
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
  return out;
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
  so.instance_errors = o.instance_errors;
  Result<std::unique_ptr<sim::SimWorld>> world = sim::SimWorld::Create(so);
  if (!world.ok()) return world.status();
  sim::SimWorld& sim = **world;

  task::TaskSettings settings;
  settings.root_dir = o.root_dir;
  // Which robot this is (its own description), not anything about the world.
  settings.robot_package = sim.scene().robot_package;
  settings.calibration_file = calibration_file;
  settings.keep_diagnostics = o.keep_diagnostics;
  settings.orientation_estimator = o.orientation_estimator;
  settings.orientation_weights = o.orientation_weights;
  task::TaskContext ctx(sim, settings);
  AG_RETURN_IF_ERROR(ctx.Initialize());

  Result<task::TaskTree> tree = task::ParseTaskFile(ResolvePath(o.root_dir, o.task));
  if (!tree.ok()) return tree.status();
  task::ActionRegistry registry;
  task::RegisterPickPlaceActions(registry);
  Result<task::ExecutableTree> exe = task::ExecutableTree::Build(*tree, registry);
  if (!exe.ok()) return exe.status();

  PickPlaceTrialResult result;
  result.outcome = exe->Run(ctx, progress);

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
  // Perception: each item's estimate against its true centre. The object is
  // scored against where it stood when perceived (it has moved since).
  const sim::ItemPlacements& placed = sim.placements();
  const double z_object0 = truth.table_top.X_WO.translation().z() +
                           truth.table_top.half_size_m.z() + truth.object.half_size_m.z();
  const Vec3 p_W_object0(placed.object.x_m, placed.object.y_m, z_object0);
  for (const auto& [name, item] : ctx.world.items) {
    Vec3 p_true;
    if (name == "object") {
      p_true = p_W_object0;
    } else if (name == "obstacle") {
      p_true = truth.obstacle.X_WO.translation();
    } else if (name == "pad") {
      p_true = truth.pad.X_WO.translation();
    } else {
      continue;
    }
    const double err_mm = (X_WB * item.p_B - p_true).norm() * 1e3;
    rec.metrics["position_error_mm"].push_back(err_mm);
    if (name == "object") rec.metrics["object_position_error_mm"].push_back(err_mm);
    if (name == "object" && item.yaw_B) {
      const double yaw_W = *item.yaw_B + std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0));
      rec.metrics["orientation_error_deg"].push_back(
          PeriodicAngleDistance(yaw_W, placed.object.yaw_rad, M_PI) * 180 / M_PI);
    }
  }
  const Vec3 d = truth.object.X_WO.translation() - truth.pad.X_WO.translation();
  const double place_err_m = d.head<2>().norm();
  rec.metrics["place_error_mm"].push_back(place_err_m * 1e3);

  // Success: the task ended ok, the object rests on the pad (touching it,
  // its centre over the pad, at resting height), upright, and nothing
  // touched the obstacle.
  const double rest_z = truth.pad.X_WO.translation().z() + truth.pad.half_size_m.z() +
                        truth.object.half_size_m.z();
  const bool over_pad = std::fabs(d.x()) <= truth.pad.half_size_m.x() &&
                        std::fabs(d.y()) <= truth.pad.half_size_m.y();
  const bool resting = std::fabs(truth.object.X_WO.translation().z() - rest_z) < 0.005;
  const bool upright = truth.object_tilt_rad * 180 / M_PI <= o.max_tilt_deg;
  std::string reason;
  if (!result.outcome.status.ok()) {
    reason = result.outcome.failed_action + ": " + result.outcome.status.ToString();
  } else if (truth.contacts.object_touched_obstacle) {
    reason = "scoring: the object touched the obstacle";
  } else if (truth.contacts.robot_touched_obstacle) {
    reason = "scoring: the robot touched the obstacle";
  } else if (!truth.object_on_pad || !over_pad || !resting) {
    reason = "scoring: the object is not resting on the pad (centre " +
             std::to_string(place_err_m * 1e3) + " mm from the pad centre)";
  } else if (!upright) {
    reason = "scoring: the object is tilted " +
             std::to_string(truth.object_tilt_rad * 180 / M_PI) + " deg";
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
