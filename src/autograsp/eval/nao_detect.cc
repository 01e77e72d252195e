// eval nao-detect: the paper-000 stereo contour detector and tracker on the nao_like head pair.
#include "autograsp/eval/nao_detect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include "autograsp/common/files.h"
#include "autograsp/common/rng.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/mug_detect.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/scenarios/camera_model.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::eval {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Holds the manipulator against gravity about q_hold for one period and
/// advances the world (the arm is limp otherwise and would fall on the table).
Status HoldAndAdvance(sim::SimWorld& world, const robot::ArmKinematics& arm,
                      const Eigen::VectorXd& q_hold) {
  robot::ArmDriver& m = world.manipulator_arm();
  if (m.control_mode() == robot::ControlMode::kTorque) {
    const robot::ArmState s = m.Read();
    m.Command(robot::ControlMode::kTorque,
              arm.GravityTorques(s.q) + 8.0 * (q_hold - s.q) - 0.3 * s.qd);
  }
  return world.Advance();
}

/// True if the mug's body (16 points on each rim of a cylinder of radius r
/// and half height h about its centre, frame M of X_W_mug) and its handle's
/// outer point project inside `cam`'s image. Sets *min_margin_px to the
/// smallest distance of those points inside the image's border, px.
bool MugInImage(const sim::CameraTruth& cam, const Pose& X_W_mug, double r, double h,
                double* min_margin_px) {
  double margin = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 32; ++k) {
    const double a = 2 * M_PI * (k % 16) / 16;
    const Vec3 p_M =
        k < 32 ? Vec3(r * std::cos(a), r * std::sin(a), k < 16 ? -h : h) : Vec3(0.072, 0, 0);
    const Vec3 p_C = cam.X_WC.inverse() * (X_W_mug * p_M);
    if (p_C.z() <= 0.01) {
      margin = -1;
      break;
    }
    const double u = cam.fx * p_C.x() / p_C.z() + cam.cx;
    const double v = cam.fy * p_C.y() / p_C.z() + cam.cy;
    margin = std::min({margin, u, v, cam.width - 1 - u, cam.height - 1 - v});
  }
  *min_margin_px = margin;
  return margin >= 0;
}

}  // namespace

double AngleDistance(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 2 * M_PI);
  return d > M_PI ? 2 * M_PI - d : d;
}

Status NaoDetectOptions::Check() const {
  if (trials < 1 || trials > 100000) {
    return InvalidInput("NaoDetectOptions.trials must be in [1, 100000], got " +
                        std::to_string(trials));
  }
  if (robot.empty() || scene.empty() || mesh.empty()) {
    return InvalidInput("NaoDetectOptions: robot, scene and mesh must not be empty");
  }
  if (!(pixel_noise_sigma >= 0 && pixel_noise_sigma <= 50)) {
    return InvalidInput("NaoDetectOptions.pixel_noise_sigma must be in [0, 50]");
  }
  if (!(optics_blur_sigma_px >= 0 && optics_blur_sigma_px <= 5)) {
    return InvalidInput("NaoDetectOptions.optics_blur_sigma_px must be in [0, 5] px");
  }
  if (track_frames < 0 || track_frames > 1000) {
    return InvalidInput("NaoDetectOptions.track_frames must be in [0, 1000]");
  }
  if (!(std::fabs(track_yaw_step_rad) <= 0.1)) {
    return InvalidInput("NaoDetectOptions.track_yaw_step_rad must be in [-0.1, 0.1] rad");
  }
  if (!(frame_period_s >= 0.01 && frame_period_s <= 2)) {
    return InvalidInput("NaoDetectOptions.frame_period_s must be in [0.01, 2] s");
  }
  if (!(true_positive_distance_m > 0) || !std::isfinite(true_positive_distance_m)) {
    return InvalidInput("NaoDetectOptions.true_positive_distance_m must be positive and finite");
  }
  if (!(handle_hidden_within_deg >= 0 && handle_hidden_within_deg <= 180)) {
    return InvalidInput("NaoDetectOptions.handle_hidden_within_deg must be in [0, 180] deg");
  }
  AG_RETURN_IF_ERROR(shard.Check("NaoDetectOptions.shard"));
  AG_RETURN_IF_ERROR(detector.Check());
  return head_calibration.Check();
}

Result<SuiteReport> RunNaoDetect(const NaoDetectOptions& o, const NaoDetectProgress& progress) {
  AG_RETURN_IF_ERROR(o.Check());
  if (!o.out_dir.empty()) AG_RETURN_IF_ERROR(CreateDirectories(o.out_dir, "output directory"));
  // ---- The robot's side: its package, the detector's model, its calibration.
  Result<robot::RobotPackage> package =
      robot::LoadRobotPackage(ResolvePath(o.root_dir, "models/robots/" + o.robot));
  if (!package.ok()) return package.status();
  const robot::RobotDescription& d = package->description;
  if (d.neck.empty()) return InvalidInput("eval nao-detect: robot " + d.name + " has no neck");
  Result<robot::CameraDescription> cam_ref = d.CameraForRole("stereo_reference");
  Result<robot::CameraDescription> cam_sec = d.CameraForRole("stereo_second");
  if (!cam_ref.ok()) return InvalidInput("eval nao-detect: " + cam_ref.status().message());
  if (!cam_sec.ok()) return InvalidInput("eval nao-detect: " + cam_sec.status().message());
  Result<perception::CnsObjectModel> model =
      LoadDetectorModel(o.root_dir, o.mesh, o.asymmetric_label);
  if (!model.ok()) return model.status();
  Result<robot::ArmKinematics> arm = robot::ArmKinematics::Create(
      package->model, d.manipulator_chain().base, d.manipulator_chain().tip);
  if (!arm.ok()) return arm.status();
  Result<perception::HeadCameraKinematics> head =
      perception::HeadCameraKinematics::Create(*package);
  if (!head.ok()) return head.status();
  const bool calibrate_each = o.calibration.empty() && o.instance_errors.enabled;
  std::optional<perception::StereoRig> file_rig;
  std::string calibration_file = o.calibration;
  if (!calibrate_each) {
    if (calibration_file.empty()) {
      auto it = d.calibrations.find("stereo");
      if (it == d.calibrations.end()) {
        return InvalidInput("eval nao-detect: robot description " + d.path +
                            ": field 'calibrations.stereo': missing; give a calibration file");
      }
      calibration_file = it->second;
    }
    Result<perception::StereoRig> rig = LoadHeadRig(o.root_dir, calibration_file);
    if (!rig.ok()) return rig.status();
    file_rig = *rig;
  }
  const std::string scene = ResolvePath(o.root_dir, o.scene);

  SuiteReport report;
  report.suite = "nao-detect";
  report.seed = o.seed;
  report.metric_units = {{"score", "response"},
                         {"detected", "bool"},
                         {"in_view", "bool"},
                         {"mug_moved_mm", "mm"},
                         {"image_margin_px", "px"},
                         {"position_error_mm", "mm"},
                         {"frame_origin_error_mm", "mm"},
                         {"handle_error_deg", "deg"},
                         {"handle_error_hidden_deg", "deg"},
                         {"handle_visible", "bool"},
                         {"axis_error_deg", "deg"},
                         {"true_distance_m", "m"},
                         {"true_x_B_m", "m"},
                         {"true_y_B_m", "m"},
                         {"true_z_B_m", "m"},
                         {"true_yaw_deg", "deg"},
                         {"handle_from_away_deg", "deg"},
                         {"track_position_error_mm", "mm"},
                         {"track_handle_error_deg", "deg"},
                         {"tracked_frames", "count"},
                         {"calibration_rms_px", "px"},
                         {"calibration_t_LR_error_mm", "mm"},
                         {"calibration_R_LR_error_deg", "deg"},
                         {"camera_mount_error_mm", "mm"},
                         {"camera_mount_error_deg", "deg"}};
  report.parameters["true_positive_distance_m"] = {o.true_positive_distance_m};
  report.shard = o.shard;
  report.suite_trials = o.trials;
  Rng suite_rng(o.seed);
  for (int i = 0; i < o.trials; ++i) {
    const uint64_t seed = suite_rng.NextSeed();
    if (!o.shard.Contains(i)) continue;
    WallTimer wall;
    TrialRecord t;
    t.trial = i;
    t.seed = seed;
    sim::SimOptions so;
    so.scene_path = scene;
    so.seed = seed;
    so.instance_errors = o.instance_errors;
    perception::StereoRig rig;
    if (calibrate_each) {
      // The robot instance calibrates its own head pair first (its world's
      // table cleared), the same instance as the detection world (same seed).
      Result<std::unique_ptr<sim::SimWorld>> cal_world = sim::SimWorld::Create(so);
      if (!cal_world.ok() && cal_world.status().code() == StatusCode::kNoSolution) {
        // No mug place in view of this robot instance's cameras: the scene's
        // failure, recorded, not the suite's.
        t.failure_reason = "scene: " + cal_world.status().message();
        t.wall_time_s = wall.ElapsedMs() / 1000;
        report.trials.push_back(t);
        if (progress) progress(t);
        continue;
      }
      if (!cal_world.ok()) return cal_world.status();
      RobotHeadCalibrationOptions co = o.head_calibration;
      co.root_dir = o.root_dir;
      co.robot = o.robot;
      co.seed = seed;
      WallTimer cal_timer;
      Result<HeadCalibrationResult> cal = CalibrateRobotHead(**cal_world, co);
      if (!cal.ok()) {
        if (cal.status().code() == StatusCode::kInvalidInput) return cal.status();
        t.failure_reason = "head calibration: " + cal.status().message();
        t.wall_time_s = wall.ElapsedMs() / 1000;
        report.trials.push_back(t);
        if (progress) progress(t);
        continue;
      }
      t.timings_ms["head_calibration"] = {cal_timer.ElapsedMs()};
      Result<perception::StereoRig> r = perception::StereoRigFromCalibration(cal->calibration);
      if (!r.ok()) return r.status();
      rig = *r;
      t.metrics["calibration_rms_px"] = {cal->calibration.rms_px};
      t.metrics["calibration_t_LR_error_mm"] = {cal->translation_error_mm};
      t.metrics["calibration_R_LR_error_deg"] = {cal->rotation_error_deg};
    } else {
      rig = *file_rig;
    }
    Result<std::unique_ptr<sim::SimWorld>> created = sim::SimWorld::Create(so);
    if (!created.ok() && created.status().code() == StatusCode::kNoSolution) {
      t.failure_reason = "scene: " + created.status().message();
      t.wall_time_s = wall.ElapsedMs() / 1000;
      report.trials.push_back(t);
      if (progress) progress(t);
      continue;
    }
    if (!created.ok()) return created.status();
    sim::SimWorld& world = **created;
    Result<perception::HeadMugDetector> detector =
        perception::HeadMugDetector::Create(&*model, rig, o.detector);
    if (!detector.ok()) return detector.status();
    Rng noise(seed ^ 0x9e3779b97f4a7c15ULL);
    const Eigen::VectorXd arm_hold = world.manipulator_arm().Read().q;
    robot::ArmDriver& neck = world.arm(d.neck);
    Eigen::VectorXd neck_q = neck.Read().q;
    const int steps_per_frame =
        std::max(1, static_cast<int>(std::lround(o.frame_period_s / world.control_period_s())));

    double last_track_error_mm = -1, last_track_handle_deg = -1;
    int tracked = 0;
    for (int f = 0; f <= o.track_frames; ++f) {
      if (f > 0) {
        // The head turns a little between frames; the servo takes it there.
        neck_q(0) += o.track_yaw_step_rad;
        neck.Command(robot::ControlMode::kPosition, neck_q);
        for (int k = 0; k < steps_per_frame; ++k) {
          AG_RETURN_IF_ERROR(HoldAndAdvance(world, *arm, arm_hold));
        }
      }
      // ---- What the robot sees: its encoders and its two images.
      std::map<std::string, Eigen::VectorXd> chains;
      for (const robot::ChainDescription& c : d.chains) {
        if (c.name != d.manipulator) chains[c.name] = world.arm(c.name).Read().q;
      }
      Result<Eigen::VectorXd> q = head->JointsFromChains(chains);
      if (!q.ok()) return q.status();
      const Pose X_BL = head->CameraPose(*q);
      robot::CameraImage images[2];
      for (int c = 0; c < 2; ++c) {
        Result<robot::CameraImage> im =
            world.camera(c == 0 ? cam_ref->name : cam_sec->name).Capture(false);
        if (!im.ok()) return im.status();
        images[c] = std::move(im).value();
        sim::scenarios::BlurImage(&images[c], o.optics_blur_sigma_px);
        sim::scenarios::AddPixelNoise(&images[c], o.pixel_noise_sigma, &noise);
      }
      Result<perception::HeadMugObservation> obs = detector->Update(images[0], images[1], X_BL);
      if (!obs.ok()) return obs.status();

      // ---- Scoring (truth from here on).
      const sim::GroundTruth truth = world.ReadGroundTruth();
      const sim::ObjectTruth* mug = truth.FindObject("mug");
      if (mug == nullptr) return InvalidInput("eval nao-detect: scene " + scene + " has no mug");
      const Pose X_BM = truth.X_WB.inverse() * mug->box.X_WO;  // body frame: the mug's centre
      const Vec3 p_B_true = X_BM.translation();
      const double yaw_true = perception::HandleYaw(X_BM);
      const sim::CameraTruth cam_l = world.ReadCameraTruth(cam_ref->name);
      const Vec3 p_B_cam = truth.X_WB.inverse() * cam_l.X_WC.translation();
      // The handle is hidden when it points (nearly) straight away from the camera.
      const Eigen::Vector2d away = (p_B_true - p_B_cam).head<2>().normalized();
      const double handle_from_away =
          AngleDistance(yaw_true, std::atan2(away.y(), away.x())) / kDeg;
      const bool handle_visible = handle_from_away > o.handle_hidden_within_deg;
      const double error_mm = obs->found ? (obs->p_B_centre - p_B_true).norm() * 1e3
                                         : std::numeric_limits<double>::infinity();
      const double handle_deg =
          obs->found ? AngleDistance(obs->handle_yaw_rad, yaw_true) / kDeg : 0;
      if (f == 0) {
        // The scene itself (not the detector): the mug must stand where it
        // was drawn; one drawn into the robot's hand is pushed away while the
        // world settles.
        const sim::PlanarPose& drawn = world.placements().at(0);
        const double moved_mm = std::hypot(mug->box.X_WO.translation().x() - drawn.x_m,
                                           mug->box.X_WO.translation().y() - drawn.y_m) *
                                1e3;
        t.metrics["mug_moved_mm"] = {moved_mm};
        double margin_l = 0, margin_r = 0;
        const bool in_view = MugInImage(cam_l, mug->box.X_WO, 0.04, 0.0475, &margin_l) &
                             MugInImage(world.ReadCameraTruth(cam_sec->name), mug->box.X_WO, 0.04,
                                        0.0475, &margin_r);
        t.metrics["image_margin_px"] = {std::min(margin_l, margin_r)};
        const bool detected = obs->found && error_mm <= o.true_positive_distance_m * 1e3;
        t.metrics["in_view"] = {in_view ? 1.0 : 0.0};
        t.metrics["score"] = {obs->score};
        t.metrics["detected"] = {detected ? 1.0 : 0.0};
        t.metrics["handle_visible"] = {handle_visible ? 1.0 : 0.0};
        t.metrics["true_distance_m"] = {(p_B_true - p_B_cam).norm()};
        t.metrics["true_x_B_m"] = {p_B_true.x()};
        t.metrics["true_y_B_m"] = {p_B_true.y()};
        t.metrics["true_z_B_m"] = {p_B_true.z()};
        t.metrics["true_yaw_deg"] = {yaw_true / kDeg};
        t.metrics["handle_from_away_deg"] = {handle_from_away};
        t.timings_ms["detection"] = {obs->total_ms};
        t.timings_ms["cns_images"] = {obs->cns_ms};
        t.timings_ms["global_search"] = {obs->search_ms};
        // How far the robot's idea of its camera is from the truth (the
        // nominal mount and the instance's mount error).
        const Pose X_BL_true = truth.X_WB.inverse() * cam_l.X_WC;
        t.metrics["camera_mount_error_mm"] = {
            (X_BL.translation() - X_BL_true.translation()).norm() * 1e3};
        t.metrics["camera_mount_error_deg"] = {RotationAngle(X_BL.linear(), X_BL_true.linear()) /
                                               kDeg};
        if (detected) {
          t.success = true;
          t.metrics["position_error_mm"] = {error_mm};
          t.metrics["frame_origin_error_mm"] = {
              (obs->X_BO.translation() - (X_BM * Vec3(0, 0, -0.0475))).norm() * 1e3};
          t.metrics[handle_visible ? "handle_error_deg" : "handle_error_hidden_deg"] = {handle_deg};
          t.metrics["axis_error_deg"] = {
              std::acos(
                  std::clamp(obs->X_BO.linear().col(2).dot(X_BM.linear().col(2)), -1.0, 1.0)) /
              kDeg};
        } else if (moved_mm > 5) {
          t.failure_reason = "scene: the mug was pushed while the world settled";
        } else if (!obs->found) {
          t.failure_reason = !in_view ? "missed: mug not in both images" : "missed";
        } else {
          t.failure_reason = "false detection: " + std::to_string(error_mm) + " mm off";
        }
      } else {
        t.timings_ms[obs->mode == perception::TrackerMode::kTracking ? "track_update"
                                                                     : "detect_update"]
            .push_back(obs->total_ms);
        if (obs->found) {
          ++tracked;
          last_track_error_mm = error_mm;
          last_track_handle_deg = handle_deg;
        }
      }
    }
    if (o.track_frames > 0) {
      t.metrics["tracked_frames"] = {static_cast<double>(tracked)};
      if (last_track_error_mm >= 0) {
        t.metrics["track_position_error_mm"] = {last_track_error_mm};
        t.metrics["track_handle_error_deg"] = {last_track_handle_deg};
      }
    }
    t.sim_time_s = world.time_s();
    t.wall_time_s = wall.ElapsedMs() / 1000;
    report.trials.push_back(t);
    if (progress) progress(t);
  }
  if (!o.out_dir.empty()) AG_RETURN_IF_ERROR(WriteSuiteReport(o.out_dir, report));
  return report;
}

}  // namespace autograsp::eval
