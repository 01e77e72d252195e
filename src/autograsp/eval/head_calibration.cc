#include "autograsp/eval/head_calibration.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "autograsp/common/files.h"
#include "autograsp/common/rng.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/scenarios/camera_model.h"
#include "autograsp/sim/scene_renderer.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::eval {
namespace {

// The chessboard of chessboard_free_body.xml: 9 x 6 inner corners of 0.04 m.
perception::ChessboardSpec SceneBoard() {
  perception::ChessboardSpec spec;
  spec.cols = 9;
  spec.rows = 6;
  spec.square_m = 0.04;
  return spec;
}

/// The checks both sessions' options share; `who` names the options struct.
Status CheckBoardSession(const char* who, int num_views,
                         const sim::scenarios::BoardViewRanges& views, double pixel_noise_sigma,
                         double optics_blur_sigma_px) {
  const std::string w = who;
  if (num_views < 8) return InvalidInput(w + ".num_views must be >= 8");
  if (!(views.min_distance_m > 0.1) || !(views.max_distance_m >= views.min_distance_m)) {
    return InvalidInput(w + ".views: need 0.1 < min_distance_m <= max_distance_m");
  }
  if (!(pixel_noise_sigma >= 0 && pixel_noise_sigma <= 50)) {
    return InvalidInput(w + ".pixel_noise_sigma must be in [0, 50]");
  }
  if (!(optics_blur_sigma_px >= 0 && optics_blur_sigma_px <= 5)) {
    return InvalidInput(w + ".optics_blur_sigma_px must be in [0, 5]");
  }
  return Status::Ok();
}

/// The board session both calibrations run: num_views board poses drawn
/// about the two cameras from `seed` (board_rng; pixel noise from a second
/// stream it seeds), each placed by `place_board` (X_W_board) and seen by
/// camera 0 (left) and 1 (right) through `capture`, with the evals' lens blur
/// and pixel noise; then CalibrateStereo (radial distortion held at zero: the
/// detector's pinhole model) scored against the two cameras.
Result<HeadCalibrationResult> CalibrateFromBoardViews(
    const sim::CameraTruth& cam_l, const sim::CameraTruth& cam_r,
    const perception::ChessboardSpec& spec, const sim::scenarios::BoardViewRanges& ranges,
    int num_views, double optics_blur_sigma_px, double pixel_noise_sigma, uint64_t seed,
    const std::function<Status(const Pose&)>& place_board,
    const std::function<Result<robot::CameraImage>(int camera)>& capture) {
  const Vec3 span((spec.cols - 1) * spec.square_m, (spec.rows - 1) * spec.square_m, 0);
  Rng rng(seed);
  Rng noise(rng.NextSeed());
  std::vector<robot::CameraImage> views[2];
  for (int i = 0; i < num_views; ++i) {
    AG_RETURN_IF_ERROR(place_board(sim::scenarios::SampleBoardView(cam_l, cam_r, span, ranges, &rng)));
    for (int camera = 0; camera < 2; ++camera) {
      Result<robot::CameraImage> captured = capture(camera);
      if (!captured.ok()) return captured.status();
      robot::CameraImage img = std::move(captured).value();
      sim::scenarios::BlurImage(&img, optics_blur_sigma_px);
      sim::scenarios::AddPixelNoise(&img, pixel_noise_sigma, &noise);
      views[camera].push_back(std::move(img));
    }
  }
  perception::StereoCalibrationOptions co;
  co.zero_radial_dist = true;
  Result<perception::StereoCalibration> cal =
      perception::CalibrateStereo(views[0], views[1], spec, co);
  if (!cal.ok()) return cal.status();
  return ScoreHeadCalibration(std::move(cal).value(), cam_l, cam_r);
}

}  // namespace

Result<perception::StereoRig> LoadHeadRig(const std::string& root_dir, const std::string& path) {
  const std::string file = ResolvePath(root_dir, path);
  Result<perception::StereoCalibration> cal = perception::LoadStereoCalibration(file);
  if (!cal.ok()) return cal.status();
  Result<perception::StereoRig> rig = perception::StereoRigFromCalibration(*cal);
  if (!rig.ok()) return InvalidInput(file + ": " + rig.status().message());
  return rig;
}

Status HeadCalibrationOptions::Check() const {
  AG_RETURN_IF_ERROR(CheckBoardSession("HeadCalibrationOptions", num_views, views,
                                       pixel_noise_sigma, optics_blur_sigma_px));
  if (left_camera.empty() || right_camera.empty() || head_body.empty()) {
    return InvalidInput("HeadCalibrationOptions: camera and head body names must not be empty");
  }
  return Status::Ok();
}

Result<HeadCalibrationResult> CalibrateStereoHead(const HeadCalibrationOptions& o) {
  AG_RETURN_IF_ERROR(o.Check());
  auto created = sim::SceneRenderer::Create(ResolvePath(o.root_dir, o.scene), 640, 480);
  if (!created.ok()) return created.status();
  sim::SceneRenderer& scene = **created;
  auto cam_l = scene.Camera(o.left_camera);
  if (!cam_l.ok()) return cam_l.status();
  auto cam_r = scene.Camera(o.right_camera);
  if (!cam_r.ok()) return cam_r.status();

  // Turn the head level about a horizontal axis through its origin, so that
  // the board can be held in front of it above the table.
  Result<Pose> X_WH = scene.BodyMount(o.head_body);
  if (!X_WH.ok()) return X_WH.status();
  const Vec3 z_mid = (cam_l->X_WC.linear().col(2) + cam_r->X_WC.linear().col(2)).normalized();
  const Vec3 axis = z_mid.cross(Vec3::UnitZ());
  if (axis.norm() < 0.1) {
    return InvalidInput("head calibration: the cameras look (nearly) straight up or down");
  }
  const double elevation = std::asin(std::clamp(z_mid.z(), -1.0, 1.0));
  const Mat3 R_level(Eigen::AngleAxisd(-elevation, axis.normalized()));
  AG_RETURN_IF_ERROR(scene.SetBodyMount(
      o.head_body, MakePose(R_level * X_WH->linear(), X_WH->translation())));
  cam_l = scene.Camera(o.left_camera);
  cam_r = scene.Camera(o.right_camera);
  if (!cam_l.ok()) return cam_l.status();
  if (!cam_r.ok()) return cam_r.status();

  return CalibrateFromBoardViews(
      *cam_l, *cam_r, SceneBoard(), o.views, o.num_views, o.optics_blur_sigma_px,
      o.pixel_noise_sigma, o.seed,
      [&](const Pose& X_W_board) { return scene.SetFreeBodyPose("chessboard", X_W_board); },
      [&](int camera) { return scene.Render(camera == 0 ? o.left_camera : o.right_camera); });
}

HeadCalibrationResult ScoreHeadCalibration(perception::StereoCalibration calibration,
                                           const sim::CameraTruth& left,
                                           const sim::CameraTruth& right) {
  const sim::CameraTruth* cam_l = &left;
  const sim::CameraTruth* cam_r = &right;
  HeadCalibrationResult r;
  r.calibration = std::move(calibration);
  const Pose X_LR_true = cam_l->X_WC.inverse() * cam_r->X_WC;
  const Pose X_LR = perception::Camera2InCamera1(r.calibration);
  r.baseline_error_mm =
      1e3 * std::abs(X_LR.translation().norm() - X_LR_true.translation().norm());
  r.translation_error_mm = 1e3 * (X_LR.translation() - X_LR_true.translation()).norm();
  r.rotation_error_deg =
      Eigen::AngleAxisd(X_LR.linear().transpose() * X_LR_true.linear()).angle() * 180 / M_PI;
  for (auto [K, t] : {std::pair{&r.calibration.cam1, &*cam_l},
                      std::pair{&r.calibration.cam2, &*cam_r}}) {
    r.focal_error_px = std::max({r.focal_error_px, std::abs(K->K(0, 0) - t->fx),
                                 std::abs(K->K(1, 1) - t->fy)});
    r.principal_point_error_px = std::max({r.principal_point_error_px,
                                           std::abs(K->K(0, 2) - t->cx),
                                           std::abs(K->K(1, 2) - t->cy)});
  }
  return r;
}

Status RobotHeadCalibrationOptions::Check() const {
  if (robot.empty()) return InvalidInput("RobotHeadCalibrationOptions.robot must not be empty");
  if (neck_pose.empty()) {
    return InvalidInput("RobotHeadCalibrationOptions.neck_pose must not be empty");
  }
  if (!(neck_move_s >= 0.1 && neck_move_s <= 10)) {
    return InvalidInput("RobotHeadCalibrationOptions.neck_move_s must be in [0.1, 10] s");
  }
  return CheckBoardSession("RobotHeadCalibrationOptions", num_views, views, pixel_noise_sigma,
                           optics_blur_sigma_px);
}

Result<std::string> RobotHeadScene(const RobotHeadCalibrationOptions& o) {
  if (!o.scene.empty()) return ResolvePath(o.root_dir, o.scene);
  const std::string json = ResolvePath(o.root_dir, "models/robots/" + o.robot + "/robot.json");
  Result<robot::RobotDescription> d = robot::LoadRobotDescription(json);
  if (!d.ok()) return d.status();
  auto it = d->scenes.find("mug");
  if (it == d->scenes.end()) {
    return InvalidInput("robot description " + json +
                        ": field 'scenes.mug': missing (the head calibration's default scene); "
                        "give a scene");
  }
  return it->second;
}

Result<HeadCalibrationResult> CalibrateRobotHead(sim::SimWorld& world,
                                                 const RobotHeadCalibrationOptions& o) {
  AG_RETURN_IF_ERROR(o.Check());
  Result<robot::RobotPackage> package = robot::LoadRobotPackage(world.scene().robot_package);
  if (!package.ok()) return package.status();
  const robot::RobotDescription& d = package->description;
  if (d.neck.empty()) {
    return InvalidInput("head calibration: robot " + d.name + " (" + d.path +
                        ") has no neck chain");
  }
  Result<Eigen::VectorXd> neck_target = d.NamedPose(d.neck, o.neck_pose);
  if (!neck_target.ok()) {
    return InvalidInput("head calibration: " + neck_target.status().message());
  }
  std::string names[2];
  const char* roles[2] = {"stereo_reference", "stereo_second"};
  for (int i = 0; i < 2; ++i) {
    Result<robot::CameraDescription> cam = d.CameraForRole(roles[i]);
    if (!cam.ok()) return InvalidInput("head calibration: " + cam.status().message());
    names[i] = cam->name;
  }

  // The robot turns its head to look level; the manipulator is held against
  // gravity meanwhile (the stack's gravity model and a light PD).
  world.ClearTable();
  Result<robot::ArmKinematics> arm = robot::ArmKinematics::Create(
      package->model, d.manipulator_chain().base, d.manipulator_chain().tip);
  if (!arm.ok()) return arm.status();
  const Eigen::VectorXd arm_hold = world.manipulator_arm().Read().q;
  robot::ArmDriver& neck = world.arm(d.neck);
  const Eigen::VectorXd neck_start = neck.Read().q;
  const int steps = static_cast<int>(std::lround(o.neck_move_s / world.control_period_s()));
  for (int k = 0; k < steps; ++k) {
    const double a = std::min(1.0, (k + 1.0) / (0.6 * steps));
    neck.Command(robot::ControlMode::kPosition, neck_start + a * (*neck_target - neck_start));
    if (world.manipulator_arm().control_mode() == robot::ControlMode::kTorque) {
      const robot::ArmState s = world.manipulator_arm().Read();
      world.manipulator_arm().Command(
          robot::ControlMode::kTorque,
          arm->GravityTorques(s.q) + 8.0 * (arm_hold - s.q) - 0.3 * s.qd);
    }
    AG_RETURN_IF_ERROR(world.Advance());
  }

  const sim::CameraTruth cam_l = world.ReadCameraTruth(names[0]);
  const sim::CameraTruth cam_r = world.ReadCameraTruth(names[1]);
  const sim::ChessboardSpec& board = world.chessboard_spec();
  perception::ChessboardSpec spec;
  spec.cols = board.inner_cols;
  spec.rows = board.inner_rows;
  spec.square_m = board.square_m;
  const sim::GroundTruth truth = world.ReadGroundTruth();
  sim::scenarios::BoardViewRanges ranges = o.views;
  ranges.min_height_m =
      truth.table_top.X_WO.translation().z() + truth.table_top.half_size_m.z() + 0.03;
  Result<HeadCalibrationResult> result = CalibrateFromBoardViews(
      cam_l, cam_r, spec, ranges, o.num_views, o.optics_blur_sigma_px, o.pixel_noise_sigma, o.seed,
      [&](const Pose& X_W_board) {
        world.SetChessboardPose(X_W_board);
        return Status::Ok();
      },
      [&](int camera) { return world.camera(names[camera]).Capture(false); });
  world.HideChessboard();
  return result;
}

Result<HeadCalibrationResult> CalibrateRobotHead(const RobotHeadCalibrationOptions& o) {
  AG_RETURN_IF_ERROR(o.Check());
  Result<std::string> scene = RobotHeadScene(o);
  if (!scene.ok()) return scene.status();
  sim::SimOptions so;
  so.scene_path = *scene;
  so.seed = o.seed;
  so.instance_errors = o.instance_errors;
  Result<std::unique_ptr<sim::SimWorld>> world = sim::SimWorld::Create(so);
  if (!world.ok()) return world.status();
  return CalibrateRobotHead(**world, o);
}

}  // namespace autograsp::eval
