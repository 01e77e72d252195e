#include "autograsp/eval/calibration_session.h"

#include <cmath>

#include "autograsp/common/rng.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_description.h"
#include "autograsp/sim/scenarios/board_views.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/task/task_context.h"

namespace autograsp::eval {

Status CalibrationSessionOptions::Check() const {
  if (num_views < 8) return InvalidInput("calibration: num_views must be >= 8");
  if (!(min_distance_m > 0.1) || !(max_distance_m >= min_distance_m)) {
    return InvalidInput("calibration: need 0.1 < min_distance_m <= max_distance_m");
  }
  if (!(max_tilt_rad >= 0 && max_tilt_rad < 1.2) || !(max_roll_rad >= 0 && max_roll_rad < 1.2)) {
    return InvalidInput("calibration: tilt and roll limits must be in [0, 1.2) rad");
  }
  if (calibrate_mounts) AG_RETURN_IF_ERROR(mounts.Check());
  return Status::Ok();
}

Result<CalibrationSessionResult> RunCalibrationSession(sim::SimWorld& world,
                                                       const CalibrationSessionOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  CalibrationSessionOptions o = options;
  if (o.camera1.empty() || o.camera2.empty()) {
    Result<robot::RobotDescription> d =
        robot::LoadRobotDescription(world.scene().robot_package + "/robot.json");
    if (!d.ok()) return d.status();
    for (auto [role, name] : {std::pair{"stereo_reference", &o.camera1},
                              std::pair{"stereo_second", &o.camera2}}) {
      if (!name->empty()) continue;
      Result<robot::CameraDescription> cam = d->CameraForRole(role);
      if (!cam.ok()) return InvalidInput("calibration: " + cam.status().message());
      *name = cam->name;
    }
  }
  const sim::CameraTruth cam1 = world.ReadCameraTruth(o.camera1);
  const sim::CameraTruth cam2 = world.ReadCameraTruth(o.camera2);
  const sim::ChessboardSpec& board = world.chessboard_spec();
  perception::ChessboardSpec spec;
  spec.cols = board.inner_cols;
  spec.rows = board.inner_rows;
  spec.square_m = board.square_m;
  const Vec3 board_centre_B(0.5 * (spec.cols - 1) * spec.square_m,
                            0.5 * (spec.rows - 1) * spec.square_m, 0);

  // The table is cleared first: items would hide corners and the board must
  // not pass through them.
  world.ClearTable();
  Rng rng(o.seed);
  std::vector<robot::CameraImage> views1, views2;
  const Vec3 span = 2 * board_centre_B;
  const sim::GroundTruth at_start = world.ReadGroundTruth();
  const double table_top_z =
      at_start.table_top.X_WO.translation().z() + at_start.table_top.half_size_m.z();
  sim::scenarios::BoardViewRanges ranges;
  ranges.min_distance_m = o.min_distance_m;
  ranges.max_distance_m = o.max_distance_m;
  ranges.max_tilt_rad = o.max_tilt_rad;
  ranges.max_roll_rad = o.max_roll_rad;
  ranges.min_height_m = table_top_z + 0.08;  // the plate's border extends past the corners
  for (int i = 0; i < o.num_views; ++i) {
    const Pose X_W_board = sim::scenarios::SampleBoardView(cam1, cam2, span, ranges, &rng);
    world.SetChessboardPose(X_W_board);
    Result<robot::CameraImage> a = world.camera(o.camera1).Capture(false);
    Result<robot::CameraImage> b = world.camera(o.camera2).Capture(false);
    if (!a.ok()) return a.status();
    if (!b.ok()) return b.status();
    views1.push_back(std::move(a).value());
    views2.push_back(std::move(b).value());
  }
  Result<perception::StereoCalibration> cal = perception::CalibrateStereo(views1, views2, spec);
  if (!cal.ok()) return cal.status();

  // The board flat on the cleared table, pattern up (board z down), near the
  // workspace centre, seen by camera 1.
  const sim::GroundTruth before = world.ReadGroundTruth();
  const double z_top = before.table_top.X_WO.translation().z() + before.table_top.half_size_m.z();
  const Mat3 R_W_table_board = (Mat3() << 0, -1, 0, -1, 0, 0, 0, 0, -1).finished();
  const Vec3 p_W_centre(0.70, -0.22, z_top);
  const Pose X_W_board = MakePose(R_W_table_board, p_W_centre - R_W_table_board * board_centre_B);
  world.SetChessboardPose(X_W_board);
  Result<robot::CameraImage> table_view = world.camera(o.camera1).Capture(false);
  if (!table_view.ok()) return table_view.status();
  AG_RETURN_IF_ERROR(perception::AddTableFrame(&cal.value(), *table_view, spec));

  CalibrationSessionResult r;
  if (o.calibrate_mounts) {
    // The robot's own start-up calibration of its camera mounts, with the
    // board still on the table: the stack sees images and encoders only.
    task::TaskSettings settings;
    settings.root_dir = o.root_dir;
    settings.robot_package = world.scene().robot_package;
    settings.orientation_estimator = "moments";  // not used here
    task::TaskContext ctx(world, settings);
    AG_RETURN_IF_ERROR(ctx.Initialize());
    ctx.calibration = std::make_unique<perception::StereoCalibration>(*cal);
    Result<task::CameraMountCalibrationResult> mounts =
        task::CalibrateCameraMounts(ctx, spec, o.mounts);
    if (!mounts.ok()) return mounts.status();
    cal->mounts = ctx.calibration->mounts;
    cal->encoder_offsets_rad = ctx.calibration->encoder_offsets_rad;
    r.events = mounts->events;
    // Scoring against the truth (eval only): the fixed camera in B, the hand
    // camera in G (the encoders' offsets are the arm's error, not the mount's).
    const sim::GroundTruth truth = world.ReadGroundTruth();
    const Eigen::VectorXd q = ctx.robot().ReadArmState().q;
    const auto error = [&](const std::string& camera, const Pose& X_est, const Pose& X_true) {
      MountError e;
      e.camera = camera;
      e.position_mm = (X_est.translation() - X_true.translation()).norm() * 1e3;
      e.rotation_deg = RotationAngle(X_est.linear(), X_true.linear()) * 180 / M_PI;
      r.mount_errors.push_back(e);
    };
    const std::string& fixed = mounts->fixed_camera.camera;
    const std::string& hand = mounts->hand_camera.camera;
    Result<Pose> X_BC1 = ctx.CameraPose(q, fixed);
    Result<Pose> X_BCh = ctx.CameraPose(q, hand);
    if (!X_BC1.ok()) return X_BC1.status();
    if (!X_BCh.ok()) return X_BCh.status();
    error(fixed, *X_BC1, truth.X_WB.inverse() * world.ReadCameraTruth(fixed).X_WC);
    error(hand, ctx.arm().ForwardKinematics(q).inverse() * *X_BCh,
          truth.X_WG.inverse() * world.ReadCameraTruth(hand).X_WC);
  }
  world.HideChessboard();

  r.calibration = std::move(cal).value();
  r.baseline_true_m = (cam1.X_WC.translation() - cam2.X_WC.translation()).norm();
  r.baseline_estimated_m = r.calibration.t_21_m.norm();
  r.baseline_error_mm = std::fabs(r.baseline_estimated_m - r.baseline_true_m) * 1e3;
  r.fx_error_px = std::fabs(r.calibration.cam1.K(0, 0) - cam1.fx);
  // The table frame's origin lies on the table plane at one of the board's
  // inner corners; compare its height above the true table plane (the corner
  // the canonical ordering picks is the estimator's choice).
  const Vec3 p_W_T = cam1.X_WC * r.calibration.X_C1T.translation();
  r.table_height_error_mm = std::fabs(p_W_T.z() - z_top) * 1e3;
  return r;
}

}  // namespace autograsp::eval
