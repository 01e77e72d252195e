#include "autograsp/task/camera_mount_calibration.h"

#include <cmath>

#include "autograsp/common/rng.h"
#include "autograsp/control/gripper_controller.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/task/camera_capture.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {
namespace {

/// The rotation taking unit vector a to unit vector b by the shortest turn.
Mat3 RotationBetween(const Vec3& a, const Vec3& b) {
  const Vec3 axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-12) return c > 0 ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  return Mat3(Eigen::AngleAxisd(std::atan2(s, c), axis / s));
}

const robot::CameraDescription* CameraNamed(const robot::RobotDescription& d, const std::string& n) {
  for (const robot::CameraDescription& c : d.cameras) {
    if (c.name == n) return &c;
  }
  return nullptr;
}

}  // namespace

Status CameraMountCalibrationOptions::Check() const {
  const auto bad = [](const std::string& m) {
    return InvalidInput("CameraMountCalibrationOptions." + m);
  };
  if (num_views < 3 || num_views > 200) return bad("num_views: expected in [3, 200]");
  if (!(min_height_m > 0.05 && max_height_m >= min_height_m && max_height_m < 2)) {
    return bad("min_height_m/max_height_m: expected 0.05 < min <= max < 2 m");
  }
  if (!(max_offset_m >= 0 && max_offset_m < 1)) return bad("max_offset_m: expected in [0, 1) m");
  if (!(max_yaw_rad >= 0 && max_yaw_rad < 1.5)) return bad("max_yaw_rad: expected in [0, 1.5)");
  if (!(settle_s >= 0 && settle_s < 10)) return bad("settle_s: expected in [0, 10) s");
  if (!(open_s >= 0 && open_s < 10)) return bad("open_s: expected in [0, 10) s");
  return solver.Check();
}

Result<CameraMountCalibrationResult> CalibrateCameraMounts(
    TaskContext& ctx, const perception::ChessboardSpec& spec,
    const CameraMountCalibrationOptions& o) {
  AG_RETURN_IF_ERROR(o.Check());
  AG_RETURN_IF_ERROR(spec.Check());
  if (!ctx.calibration) {
    return InvalidInput("CalibrateCameraMounts: no stereo calibration loaded (camera 1's intrinsics)");
  }
  const TaskSettings& s = ctx.settings();
  const robot::RobotDescription& d = ctx.robot_package().description;
  const robot::CameraDescription* hand_cam = CameraNamed(d, s.hand_camera);
  const robot::CameraDescription* fixed_cam = CameraNamed(d, s.camera1);
  if (!hand_cam || !fixed_cam) {
    return InvalidInput("CalibrateCameraMounts: cameras " + s.hand_camera + " / " + s.camera1 +
                        " are not in robot description " + d.path);
  }
  CameraMountCalibrationResult out;
  // The nominal mounts (the calibration holds no mounts yet: CameraPose gives
  // the description's optical frames).
  ctx.calibration->mounts.clear();
  ctx.calibration->encoder_offsets_rad.resize(0);
  const Eigen::VectorXd q0 = ctx.robot().ReadArmState().q;
  Result<Pose> X_BC1_nominal = ctx.CameraPose(q0, s.camera1);
  Result<Pose> X_BCh_nominal = ctx.CameraPose(q0, s.hand_camera);
  if (!X_BC1_nominal.ok()) return X_BC1_nominal.status();
  if (!X_BCh_nominal.ok()) return X_BCh_nominal.status();
  const Pose X_GC_nominal = ctx.arm().ForwardKinematics(q0).inverse() * *X_BCh_nominal;

  // 1. Camera 1 sees the board: roughly where it is (nominal mount), and X_C1P.
  Result<robot::CameraImage> view1 = CaptureWithRetries(ctx, s.camera1, &out.events);
  if (!view1.ok()) return view1.status();
  Result<Pose> X_C1P = perception::EstimateBoardPose(*view1, ctx.calibration->cam1, spec);
  if (!X_C1P.ok()) {
    return Status(X_C1P.status().code(),
                  "CalibrateCameraMounts: camera " + s.camera1 + " does not see the board: " +
                      X_C1P.status().message());
  }
  const Vec3 centre_P(0.5 * (spec.cols - 1) * spec.square_m, 0.5 * (spec.rows - 1) * spec.square_m, 0);
  const Vec3 centre_B = *X_BC1_nominal * (*X_C1P * centre_P);

  // The fingers open and held open: left unpowered they can drift shut while
  // the arm moves, into the hand camera's view.
  ctx.gripper().Open();
  AG_RETURN_IF_ERROR(HoldFor(ctx, o.open_s, "open the hand"));

  // 2. Hand camera views from sampled poses above the board: looking at its
  // centre, image x along B's -y (as the arm reaches), turned about the view axis.
  const Mat3 R_B_down = (Mat3() << 0, -1, 0, -1, 0, 0, 0, 0, -1).finished();
  Rng rng(o.seed);
  std::vector<perception::HandEyeView> views;
  for (int i = 0; i < o.num_views; ++i) {
    ++out.views_tried;
    const double h = rng.Uniform(o.min_height_m, o.max_height_m);
    const Vec3 p_C = centre_B + Vec3(rng.Uniform(-o.max_offset_m, o.max_offset_m),
                                     rng.Uniform(-o.max_offset_m, o.max_offset_m), h);
    const Vec3 z_C = (centre_B - p_C).normalized();
    const Mat3 R_BC = Mat3(Eigen::AngleAxisd(rng.Uniform(-o.max_yaw_rad, o.max_yaw_rad), z_C)) *
                      RotationBetween(R_B_down.col(2), z_C) * R_B_down;
    // Shifted against its image x so that the board lies right of the image
    // centre, clear of the hand's own parts at the left edge of the view.
    const Vec3 p_C_shifted = p_C - o.board_shift_m * R_BC.col(0);
    const Pose X_BG_goal = MakePose(R_BC, p_C_shifted) * X_GC_nominal.inverse();
    const std::string name = "hand-eye view " + std::to_string(i);
    Status moved = MoveLine(ctx, name, X_BG_goal, o.limits);
    if (moved.code() == StatusCode::kLimitExceeded) {
      MotionLimits slower = o.limits;
      slower.max_speed_mps *= 0.5;
      slower.max_angular_speed_radps *= 0.5;
      slower.min_duration_s *= 2;
      moved = MoveLine(ctx, name, X_BG_goal, slower);
    }
    if (!moved.ok()) {
      out.events.push_back(name + " skipped: " + moved.ToString());
      // A failed move may leave the arm short of its target: hold where it is.
      ctx.q_target = ctx.robot().ReadArmState().q;
      continue;
    }
    AG_RETURN_IF_ERROR(HoldFor(ctx, o.settle_s, name + " settle"));
    Result<robot::CameraImage> img = CaptureWithRetries(ctx, s.hand_camera, &out.events);
    if (!img.ok()) {
      out.events.push_back(name + " skipped: " + img.status().ToString());
      continue;
    }
    Result<std::vector<Eigen::Vector2d>> corners = perception::FindChessboardCorners(*img, spec);
    if (!corners.ok()) {
      out.events.push_back(name + " skipped: " + corners.status().ToString());
      continue;
    }
    perception::HandEyeView v;
    v.q = ctx.robot().ReadArmState().q;
    v.X_BG = ctx.arm().ForwardKinematics(v.q);
    v.corners = std::move(corners).value();
    views.push_back(std::move(v));
  }
  perception::HandEyeOptions solver = o.solver;
  if (o.estimate_encoder_offsets) {
    const robot::ArmKinematics& arm = ctx.arm();
    solver.fk = [&arm](const Eigen::VectorXd& q) { return arm.ForwardKinematics(q); };
  }
  Result<perception::HandEyeResult> he =
      perception::SolveHandEye(views, spec, hand_cam->width, hand_cam->height, X_GC_nominal, solver);
  if (!he.ok()) {
    std::string why;
    for (const std::string& e : out.events) why += "; " + e;
    return Status(he.status().code(), he.status().message() + " (" + std::to_string(views.size()) +
                                          " of " + std::to_string(out.views_tried) +
                                          " views usable" + why + ")");
  }
  out.hand_eye = *he;

  // 3. The mounts, each in the frame of its mount body.
  const Eigen::VectorXd q = ctx.robot().ReadArmState().q;
  const Pose X_BG = ctx.arm().ForwardKinematics(q);
  if (!ctx.arm().HasFrame(hand_cam->mount) || !ctx.arm().HasFrame(fixed_cam->mount)) {
    return InvalidInput("CalibrateCameraMounts: the mount bodies " + hand_cam->mount + " / " +
                        fixed_cam->mount + " must be fixed to the base or the arm");
  }
  out.hand_camera.camera = hand_cam->name;
  out.hand_camera.body = hand_cam->mount;
  out.hand_camera.X_MC = ctx.arm().FramePose(q, hand_cam->mount).inverse() * X_BG * he->X_GC;
  out.hand_camera.intrinsics = he->intrinsics;
  out.hand_camera.rms_px = he->rms_px;
  const Pose X_BC1 = perception::FixedCameraFromBoard(he->X_BP, *X_C1P, spec, *X_BC1_nominal);
  out.fixed_camera.camera = fixed_cam->name;
  out.fixed_camera.body = fixed_cam->mount;
  out.fixed_camera.X_MC = ctx.arm().FramePose(q, fixed_cam->mount).inverse() * X_BC1;
  out.fixed_camera.intrinsics = ctx.calibration->cam1;
  out.fixed_camera.rms_px = ctx.calibration->rms1_px;
  ctx.calibration->mounts = {out.hand_camera, out.fixed_camera};
  ctx.calibration->encoder_offsets_rad = he->encoder_offsets_rad;
  return out;
}

}  // namespace autograsp::task
