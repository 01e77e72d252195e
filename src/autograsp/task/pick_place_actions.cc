#include "autograsp/task/pick_place_actions.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "autograsp/common/format.h"
#include "autograsp/common/timer.h"
#include "autograsp/control/gripper_controller.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/perception/color/stereo_box_locator.h"
#include "autograsp/planning/cartesian_path.h"
#include "autograsp/planning/cartesian_segments.h"
#include "autograsp/planning/joint_trajectory.h"
#include "autograsp/planning/lift_over_spline.h"
#include "autograsp/planning/transit_path.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/task/camera_capture.h"
#include "autograsp/task/motion.h"
#include "autograsp/task/planned_motion.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {
namespace {

using ActionPtr = std::unique_ptr<Action>;

/// Reads a number port or returns its error from the enclosing factory.
// The name of an object of the task's object library that a role port gives.
#define AG_ROLE(var, ports, name, what)                          \
  std::string var;                                               \
  {                                                              \
    Result<std::string> r_ = (ports).RequiredString(name, what); \
    if (!r_.ok()) return r_.status();                            \
    var = *r_;                                                   \
  }

#define AG_PORT(var, ports, name, fallback, lo, hi)             \
  double var = 0;                                               \
  {                                                             \
    Result<double> r_ = (ports).Number(name, fallback, lo, hi); \
    if (!r_.ok()) return r_.status();                           \
    var = *r_;                                                  \
  }

Result<world::PerceivedItem> Item(TaskContext& ctx, const std::string& name) {
  auto it = ctx.world.items.find(name);
  if (it == ctx.world.items.end()) {
    return Failed("item '" + name + "' has not been perceived (Perceive must run first)");
  }
  return it->second;
}

// ---------------------------------------------------------------- LoadCalibration
class LoadCalibration : public Action {
 public:
  explicit LoadCalibration(std::string file) : file_(std::move(file)) {}
  Status Run(TaskContext& ctx) override {
    // No `file` port: the run's calibration (TaskSettings::calibration_file).
    const std::string path =
        ctx.settings().Resolve(file_.empty() ? ctx.settings().calibration_file : file_);
    Result<perception::StereoCalibration> cal = perception::LoadStereoCalibration(path);
    if (!cal.ok()) return cal.status();
    if (cal->camera1 != ctx.settings().camera1 || cal->camera2 != ctx.settings().camera2) {
      return InvalidInput(path + ": calibration is for cameras " + cal->camera1 + "/" +
                          cal->camera2 + ", the task uses " + ctx.settings().camera1 + "/" +
                          ctx.settings().camera2);
    }
    if (!cal->has_table) return InvalidInput(path + ": calibration has no table frame (X_C1T)");
    ctx.calibration = std::make_unique<perception::StereoCalibration>(std::move(cal).value());
    // The encoder offsets the robot measured with its mounts: from now on the
    // stack reads corrected joint angles (and holds where the arm is).
    const Eigen::VectorXd& offsets = ctx.calibration->encoder_offsets_rad;
    if (offsets.size() > 0) {
      if (offsets.size() != ctx.robot().num_arm_joints()) {
        return InvalidInput(path + ": field 'encoder_offsets_rad' has " +
                            std::to_string(offsets.size()) + " entries; the arm has " +
                            std::to_string(ctx.robot().num_arm_joints()) + " joints");
      }
      ctx.robot().set_encoder_offsets(offsets);
      ctx.q_target = ctx.robot().ReadArmState().q;
    }
    // Camera 1 is fixed to the robot: its pose in B comes from its calibrated
    // mount, or the robot's own description without one.
    Result<Pose> X_BC1 = ctx.CameraPose(ctx.robot().ReadArmState().q, ctx.settings().camera1);
    if (!X_BC1.ok()) return X_BC1.status();
    ctx.world.X_BT = *X_BC1 * ctx.calibration->X_C1T;
    return Status::Ok();
  }

 private:
  std::string file_;
};

// ---------------------------------------------------------------- Perceive
/// HSV blobs of every library item in both stereo images, triangulated
/// (eq. 5) and expressed in B and T.
class Perceive : public Action {
 public:
  explicit Perceive(int attempts) : attempts_(attempts) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.calibration || !ctx.world.X_BT) {
      return Failed("no stereo calibration loaded (LoadCalibration must run first)");
    }
    Status last = SensorFailure("no attempt made");
    for (int attempt = 0; attempt < attempts_; ++attempt) {
      // The robot holds still while it looks, so the two frames need not
      // be grabbed at the same instant: each camera's is grabbed again alone.
      Result<robot::CameraImage> img1 =
          CaptureWithRetries(ctx, ctx.settings().camera1, &ctx.diagnostics.events);
      if (!img1.ok()) return img1.status();
      Result<robot::CameraImage> img2 =
          CaptureWithRetries(ctx, ctx.settings().camera2, &ctx.diagnostics.events);
      if (!img2.ok()) return img2.status();
      if (ctx.settings().keep_diagnostics) {
        ctx.diagnostics.image1 = *img1;
        ctx.diagnostics.image2 = *img2;
      }
      last = Locate(ctx, *img1, *img2);
      if (last.ok()) return last;
      ctx.diagnostics.events.push_back("Perceive: attempt " + std::to_string(attempt + 1) +
                                       " failed: " + last.ToString());
    }
    return last;
  }

 private:
  Status Locate(TaskContext& ctx, const robot::CameraImage& img1, const robot::CameraImage& img2) {
    ThreadCpuTimer timer;
    const auto& specs = ctx.library().items;
    std::vector<perception::StereoBoxItem> items;
    for (const auto& spec : specs) {
      Result<perception::HsvRange> range = perception::DefaultRangeForColor(spec.color);
      if (!range.ok()) return range.status();
      items.push_back({spec.name, *range, spec.size_m});
    }
    Result<std::vector<perception::StereoBoxLocation>> located =
        perception::LocateStereoBoxes(*ctx.calibration, img1, img2, items);
    if (!located.ok()) return located.status();
    Result<Pose> X_BC1_now = ctx.CameraPose(ctx.robot().ReadArmState().q, ctx.settings().camera1);
    if (!X_BC1_now.ok()) return X_BC1_now.status();
    const Pose X_BC1 = *X_BC1_now;
    const Pose X_TB = ctx.world.X_BT->inverse();
    std::vector<world::PerceivedItem> found;
    for (size_t i = 0; i < specs.size(); ++i) {
      world::PerceivedItem item;
      item.spec = specs[i];
      item.p_B = X_BC1 * (*located)[i].p_C1;
      item.p_T = X_TB * item.p_B;
      item.stamp_s = img1.stamp_s;
      found.push_back(item);
    }
    ctx.timings_ms["perceive"].push_back(timer.ElapsedMs());
    for (size_t i = 0; i < specs.size(); ++i) {
      ctx.world.items[specs[i].name] = found[i];
      const auto& hidden = (*located)[i].hidden;
      if (hidden[0] != hidden[1]) {
        ctx.diagnostics.events.push_back("Perceive: " + specs[i].name + " partly hidden in " +
                                         (hidden[0] ? img1.camera : img2.camera) +
                                         "; fitted from the other camera and the table plane");
      }
    }
    if (ctx.settings().keep_diagnostics) {
      ctx.diagnostics.perceived = found;
      ctx.diagnostics.detections1.clear();
      ctx.diagnostics.detections2.clear();
      for (size_t i = 0; i < specs.size(); ++i) {
        for (int cam = 0; cam < 2; ++cam) {
          const perception::ColorBlob& b = cam == 0 ? (*located)[i].blob1 : (*located)[i].blob2;
          ImageDetection d;
          d.item = specs[i].name;
          d.u = b.centroid_px.x();
          d.v = b.centroid_px.y();
          for (const auto& c : b.contour_px) d.contour.emplace_back(c.x(), c.y());
          (cam == 0 ? ctx.diagnostics.detections1 : ctx.diagnostics.detections2).push_back(d);
        }
      }
    }
    return Status::Ok();
  }
  int attempts_;
};

// ---------------------------------------------------------------- InspectObject
/// Moves the hand camera above the object, looking straight down, and
/// estimates the object's major-axis yaw in B from the hand image.
class InspectObject : public Action {
 public:
  InspectObject(std::string item, double height_m, double settle_s, MotionLimits limits)
      : item_(std::move(item)), height_m_(height_m), settle_s_(settle_s), limits_(limits) {}
  Status Run(TaskContext& ctx) override {
    Result<world::PerceivedItem> item = Item(ctx, item_);
    if (!item.ok()) return item.status();
    const Eigen::VectorXd q = ctx.robot().ReadArmState().q;
    const std::string& cam = ctx.settings().hand_camera;
    // X_CG is fixed: the calibrated mount, or the robot's own description.
    Result<Pose> X_BC_q = ctx.CameraPose(q, cam);
    if (!X_BC_q.ok()) return X_BC_q.status();
    const Pose X_CG = X_BC_q->inverse() * ctx.arm().ForwardKinematics(q);
    // Camera looking straight down (z_C = -z_B), image x along the horizontal
    // direction it has at the arm's home configuration (the package's home_q),
    // so that the wrist keeps the yaw the arm reaches with from home.
    const Eigen::VectorXd& q_home = ctx.robot_package().description.manipulator_chain().home_q;
    Result<Pose> X_BC_home = ctx.CameraPose(q_home, cam);
    if (!X_BC_home.ok()) return X_BC_home.status();
    const Vec3 x_home = X_BC_home->linear().col(0);
    if (x_home.head<2>().norm() < 1e-3) {
      return Failed("hand camera " + cam +
                    ": its x axis is vertical at home_q, no image yaw to keep");
    }
    const Vec3 x_C = Vec3(x_home.x(), x_home.y(), 0).normalized(), z_C(0, 0, -1);
    Mat3 R_BC;
    R_BC << x_C, z_C.cross(x_C), z_C;
    const Pose X_BC = MakePose(R_BC, item->p_B + Vec3(0, 0, height_m_ + item->spec.height_m() / 2));
    AG_RETURN_IF_ERROR(MoveTransit(ctx, "inspect", X_BC * X_CG, limits_));
    AG_RETURN_IF_ERROR(HoldFor(ctx, settle_s_, "inspect settle"));
    Result<robot::CameraImage> img =
        CaptureWithRetries(ctx, ctx.settings().hand_camera, &ctx.diagnostics.events);
    if (!img.ok()) return img.status();
    ThreadCpuTimer timer;
    Result<double> angle = ctx.orientation_estimator().EstimateAngle(*img);
    if (!angle.ok()) return Failed(item_ + " orientation: " + angle.status().message());
    // The image axis direction, as a direction in C, seen from B (the camera
    // looks straight down, so the table plane maps to the image by a similarity).
    Result<Pose> X_BC_now = ctx.CameraPose(ctx.robot().ReadArmState().q, cam);
    if (!X_BC_now.ok()) return X_BC_now.status();
    const Vec3 d_B = X_BC_now->linear() * Vec3(std::cos(*angle), std::sin(*angle), 0);
    double yaw = std::atan2(d_B.y(), d_B.x());
    yaw = std::fmod(yaw + 2 * M_PI, M_PI);
    ctx.timings_ms["orientation"].push_back(timer.ElapsedMs());
    ctx.world.items[item_].yaw_B = yaw;
    if (ctx.settings().keep_diagnostics) ctx.diagnostics.hand_image = *img;
    return Status::Ok();
  }

 private:
  std::string item_;
  double height_m_, settle_s_;
  MotionLimits limits_;
};

// ---------------------------------------------------------------- ComputeGrasp
/// A top grasp across the object's narrow side: G's z down, G's x along the
/// object's major axis, at `grasp_height_m` above the table (the finger tips
/// must clear it) or higher, so that G is at most `max_depth_m` below the
/// item's top (the palm must clear it), with a pre-grasp `pregrasp_height_m`
/// above. Of the two equivalent yaws (psi, psi + pi) the one IK reaches
/// nearer the current joint angles and farther from the joint limits is
/// taken; with `place_on` (the target) the yaw must also reach the place
/// pose over it (the carry keeps the tool's orientation). Fails if IK reaches
/// neither.
class ComputeGrasp : public Action {
 public:
  ComputeGrasp(std::string item, std::string place_on, double grasp_height_m, double max_depth_m,
               double pregrasp_height_m)
      : item_(std::move(item)),
        place_on_(std::move(place_on)),
        grasp_height_m_(grasp_height_m),
        max_depth_m_(max_depth_m),
        pregrasp_m_(pregrasp_height_m) {}
  Status Run(TaskContext& ctx) override {
    Result<world::PerceivedItem> item = Item(ctx, item_);
    if (!item.ok()) return item.status();
    if (!item->yaw_B) return Failed(item_ + " has no orientation (InspectObject must run first)");
    std::optional<world::PerceivedItem> target;
    if (!place_on_.empty()) {
      Result<world::PerceivedItem> t = Item(ctx, place_on_);
      if (!t.ok()) return t.status();
      target = *t;
    }
    const Eigen::VectorXd q = ctx.robot().ReadArmState().q;
    const double z_table = ctx.world.table_height_B();
    // G at grasp_height_m above the table, but no deeper than max_depth_m
    // below the item's top (the palm above G must clear a tall item).
    const double grasp_z =
        z_table + std::max(grasp_height_m_, item->spec.height_m() - max_depth_m_);
    std::optional<GraspPlan> best;
    double best_cost = 1e300;
    std::string why;
    const robot::ArmKinematics& arm = ctx.arm();
    // Smallest distance of q to a joint limit, rad.
    auto margin_of = [&](const Eigen::VectorXd& x) {
      return std::min((x - arm.lower_limits()).minCoeff(), (arm.upper_limits() - x).minCoeff());
    };
    for (double yaw : {*item->yaw_B, *item->yaw_B + M_PI}) {
      const Vec3 x(std::cos(yaw), std::sin(yaw), 0), z(0, 0, -1);
      Mat3 R;
      R << x, z.cross(x), z;
      GraspPlan plan;
      plan.X_BG_grasp = MakePose(R, Vec3(item->p_B.x(), item->p_B.y(), grasp_z));
      plan.X_BG_pregrasp = MakePose(R, plan.X_BG_grasp.translation() + Vec3(0, 0, pregrasp_m_));
      plan.p_GO_G = R.transpose() * (item->p_B - plan.X_BG_grasp.translation());
      plan.object_width_m = std::min(item->spec.size_m.x(), item->spec.size_m.y());
      Result<robot::IkSolution> pre = robot::SolveIk(arm, plan.X_BG_pregrasp, q);
      if (!pre.ok()) {
        why = "pre-grasp: " + pre.status().message();
        continue;
      }
      Result<robot::IkSolution> at = robot::SolveIk(arm, plan.X_BG_grasp, pre->q);
      if (!at.ok()) {
        why = "grasp: " + at.status().message();
        continue;
      }
      double margin = std::min(margin_of(pre->q), margin_of(at->q));
      if (target) {
        // The carry keeps the tool's orientation: this yaw must also set the
        // item down on the target (and reach 0.1 m above that).
        const Vec3 p_place(target->p_B.x(), target->p_B.y(),
                           target->p_B.z() + target->spec.height_m() / 2 + grasp_z - z_table);
        Result<robot::IkSolution> above =
            robot::SolveIk(arm, MakePose(R, p_place + Vec3(0, 0, 0.1)), at->q);
        Result<robot::IkSolution> place =
            above.ok() ? robot::SolveIk(arm, MakePose(R, p_place), above->q) : above;
        if (!place.ok()) {
          why = "setting it down on " + place_on_ + " at this yaw: " + place.status().message();
          continue;
        }
        margin = std::min({margin, margin_of(above->q), margin_of(place->q)});
      }
      // Nearest to the current joints, and away from the joint limits (the
      // carry's posture drift needs room): 4 rad of cost per rad of margin
      // below 0.35 rad.
      const double cost = (pre->q - q).norm() + 4 * std::max(0.0, 0.35 - margin);
      if (cost < best_cost) {
        best_cost = cost;
        best = plan;
      }
    }
    if (!best) return NoSolution("no reachable top grasp of " + item_ + ": " + why);
    ctx.grasp = best;
    return Status::Ok();
  }

 private:
  std::string item_, place_on_;
  double grasp_height_m_, max_depth_m_, pregrasp_m_;
};

// ---------------------------------------------------------------- Approach
/// Opens the hand, moves G to the pre-grasp, then straight down to the grasp.
class Approach : public Action {
 public:
  Approach(MotionLimits fast, MotionLimits slow) : fast_(fast), slow_(slow) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.grasp) return Failed("no grasp planned (ComputeGrasp must run first)");
    ctx.gripper().Open();
    AG_RETURN_IF_ERROR(MoveTransit(ctx, "approach", ctx.grasp->X_BG_pregrasp, fast_));
    return MoveLine(ctx, "descend", ctx.grasp->X_BG_grasp, slow_);
  }

 private:
  MotionLimits fast_, slow_;
};

// ---------------------------------------------------------------- Grasp
/// Closes the hand with a force limit until it holds (fingers stopped on the
/// object at about its width) or closes on nothing.
class Grasp : public Action {
 public:
  Grasp(double force_N, double timeout_s) : force_N_(force_N), timeout_s_(timeout_s) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.grasp) return Failed("no grasp planned (ComputeGrasp must run first)");
    ctx.gripper().Close(force_N_);
    const double expected = ctx.grasp->object_width_m;
    Status s = HoldUntil(
        ctx,
        [&]() -> std::optional<Status> {
          const auto state = ctx.gripper().Detect(ctx.robot().ReadGripperState());
          if (state == control::GraspState::kHolding) return Status::Ok();
          if (state == control::GraspState::kEmpty) {
            return Failed("grasp missed: the fingers closed on nothing");
          }
          return std::nullopt;
        },
        timeout_s_, "grasp");
    if (!s.ok()) return s;
    const double width = ctx.robot().ReadGripperState().width_m;
    if (std::fabs(width - expected) > 0.015) {
      return Failed("grasp holds something " + std::to_string(width * 1000) +
                    " mm wide, the object is " + std::to_string(expected * 1000) + " mm");
    }
    return Status::Ok();
  }

 private:
  double force_N_, timeout_s_;
};

/// Fails when the hand no longer holds (the object slipped out).
Watchdog HoldingWatchdog(TaskContext& ctx, const std::string& what) {
  return [&ctx, what]() -> Status {
    if (ctx.gripper().Detect(ctx.robot().ReadGripperState()) == control::GraspState::kEmpty) {
      return Failed(what + ": the object slipped out of the hand");
    }
    return Status::Ok();
  };
}

// ---------------------------------------------------------------- Lift
class Lift : public Action {
 public:
  Lift(double height_m, MotionLimits limits) : height_m_(height_m), limits_(limits) {}
  Status Run(TaskContext& ctx) override {
    Pose goal = MeasuredGripPose(ctx);
    if (ctx.grasp) goal.linear() = ctx.grasp->X_BG_grasp.linear();
    goal.translation() = ctx.grasp ? ctx.grasp->X_BG_grasp.translation() : goal.translation();
    goal.translation().z() += height_m_;
    return MoveLine(ctx, "lift", goal, limits_, {}, HoldingWatchdog(ctx, "lift"));
  }

 private:
  double height_m_;
  MotionLimits limits_;
};

// ---------------------------------------------------------------- CarryOver
/// The paper's lift-over-obstacle spline (eq. 8-15) from the held object's
/// current centre, over the obstacle, to K2 h_object above the pad.
class CarryOver : public Action {
 public:
  CarryOver(std::string item, std::string obstacle, std::string target, double k1, double k2,
            double duration_s, double min_clearance_m, double time_budget_s,
            double max_velocity_jump_mps, double max_duration_s, double hand_radius_m)
      : item_(std::move(item)),
        obstacle_(std::move(obstacle)),
        target_(std::move(target)),
        k1_(k1),
        k2_(k2),
        duration_s_(duration_s),
        min_clearance_m_(min_clearance_m),
        time_budget_s_(time_budget_s),
        max_velocity_jump_mps_(max_velocity_jump_mps),
        max_duration_s_(max_duration_s),
        hand_radius_m_(hand_radius_m) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.grasp) return Failed("no grasp planned");
    Result<world::PerceivedItem> object = Item(ctx, item_);
    Result<world::PerceivedItem> obstacle = Item(ctx, obstacle_);
    Result<world::PerceivedItem> pad = Item(ctx, target_);
    if (!object.ok()) return object.status();
    if (!obstacle.ok()) return obstacle.status();
    if (!pad.ok()) return pad.status();
    const Pose X_BG = MeasuredGripPose(ctx);
    const Pose X_GO = Translation(ctx.grasp->p_GO_G);
    const Pose X_BO = MakePose(X_BG.linear(), (X_BG * X_GO).translation());
    planning::ObstacleBox box;
    box.p_T_center = obstacle->p_B;
    box.half_extents_m = obstacle->spec.size_m.head<2>() / 2;
    box.height_m = obstacle->spec.height_m();
    // The swept width: the carried item's footprint or the hand around G,
    // whichever reaches farther, plus 1 cm.
    const double sweep_radius =
        std::max(object->spec.size_m.head<2>().norm() / 2, hand_radius_m_) + 0.01;
    // The spline's free parameters: the paper's first (the port values),
    // then K1 spaced around the clearance wanted (too high an arc leaves the
    // arm's reach, too low touches the obstacle), each with both horizontal
    // closures; then the same after rising straight up until the item clears
    // the obstacle's top (an arc from beside a tall obstacle sweeps the hand
    // into its side), ending as high over the pad (Place then lowers it),
    // until one clears the obstacle and plans within the limits.
    struct Candidate {
      double k1;
      planning::HorizontalClosure closure;
      bool rise = false;
    };
    std::vector<Candidate> candidates{{k1_, planning::HorizontalClosure::kPaperViaPoint}};
    const double h_sum = object->spec.height_m() + obstacle->spec.height_m();
    for (double extra_m : {0.03, 0.05, 0.01, 0.08, 0.12, 0.0, 0.18}) {
      // Midpoint clearance (K1 - 1/2) h_sum = min_clearance + extra.
      const double k1 = std::clamp(0.5 + (min_clearance_m_ + extra_m) / h_sum, 0.5, 5.0);
      candidates.push_back({k1, planning::HorizontalClosure::kPaperViaPoint});
    }
    const size_t n_via = candidates.size();
    for (size_t i = 0; i < n_via; ++i) {
      candidates.push_back({candidates[i].k1, planning::HorizontalClosure::kC1Midpoint});
    }
    for (size_t i = 0, n = candidates.size(); i < n; ++i) {
      Candidate c = candidates[i];
      c.rise = true;
      candidates.push_back(c);
    }
    // The rise: the item's bottom min_clearance + 2 cm over the obstacle's top.
    const double z_top = obstacle->p_B.z() + obstacle->spec.height_m() / 2;
    const double z_risen = z_top + min_clearance_m_ + 0.02 + object->spec.height_m() / 2;
    const double rise_m = std::max(0.0, z_risen - X_BO.translation().z());
    const WallTimer budget;
    std::string tried;
    int attempt = 0;
    for (const Candidate& c : candidates) {
      ++attempt;
      if (attempt > 1 && budget.ElapsedMs() > 1e3 * time_budget_s_) {
        tried += "; time budget " + std::to_string(time_budget_s_) + " s spent";
        break;
      }
      if (c.rise && rise_m <= 0) continue;  // already clear of the top: as without
      const Vec3 p_start = X_BO.translation() + Vec3(0, 0, c.rise ? rise_m : 0.0);
      planning::LiftOverSplineOptions opt;
      opt.k1 = c.k1;
      opt.k2 = k2_;
      if (c.rise) {
        // Not below the risen start over the obstacle, and ending as high.
        opt.k1 = std::max(c.k1, (p_start.z() - obstacle->p_B.z()) / h_sum);
        opt.k2 = std::max(
            k2_, (p_start.z() - pad->p_B.z() - pad->spec.height_m() / 2) / object->spec.height_m());
      }
      opt.duration_s = duration_s_;
      opt.horizontal = c.closure;
      const std::string name =
          "k1 " + FormatFixed(opt.k1, 3) +
          (c.closure == planning::HorizontalClosure::kC1Midpoint ? " (C1)" : "") +
          (c.rise ? ", k2 " + FormatFixed(opt.k2, 3) + " after rising " +
                        FormatFixed(rise_m * 1000, 0) + " mm"
                  : "");
      auto make_spline = [&] {
        return planning::LiftOverSpline::Create(p_start, object->spec.height_m(), obstacle->p_B,
                                                obstacle->spec.height_m(), pad->p_B,
                                                pad->spec.height_m(), opt);
      };
      Result<planning::LiftOverSpline> spline = make_spline();
      if (!spline.ok()) return spline.status();
      // The paper's via point makes the velocity jump over the obstacle when
      // it is not midway between object and pad (a kink the arm cannot follow
      // within its joint speeds). The jump falls as 1 / duration: past
      // max_velocity_jump_mps the spline is slowed until it is within it (up
      // to max_duration_s); the C1 closure candidates come later.
      const double jump = spline->midpoint_velocity_jump().norm();
      if (c.closure == planning::HorizontalClosure::kPaperViaPoint &&
          jump > max_velocity_jump_mps_) {
        const double stretched_s = duration_s_ * jump / max_velocity_jump_mps_;
        if (stretched_s > max_duration_s_) {
          tried += "; " + name + ": velocity jumps " + FormatFixed(jump, 3) +
                   " m/s over the obstacle (" + FormatFixed(stretched_s, 1) + " s to bring it to " +
                   FormatFixed(max_velocity_jump_mps_, 3) + ")";
          continue;
        }
        opt.duration_s = stretched_s;
        spline = make_spline();
        if (!spline.ok()) return spline.status();
      }
      const double clearance = spline->MinClearance(box, sweep_radius);
      if (clearance < min_clearance_m_) {
        tried += "; " + name + ": clears by " + FormatFixed(clearance * 1000, 1) + " mm";
        continue;
      }
      Result<planning::LiftOverSegment> seg =
          planning::LiftOverSegment::Create(*spline, X_BO.linear(), 0.0, X_GO.inverse());
      if (!seg.ok()) return seg.status();
      planning::CartesianPath path;
      if (c.rise) {
        Pose X_BG_risen = X_BG;
        X_BG_risen.translation().z() += rise_m;
        path = planning::CartesianPath(X_BG);
        AG_RETURN_IF_ERROR(path.AppendLine(
            "carry_rise", X_BG_risen, planning::MinJerkDuration(X_BG, X_BG_risen, 0.1, 1.0, 0.5)));
      }
      AG_RETURN_IF_ERROR(path.Append("carry_over", *seg));
      Result<planning::JointTrajectory> traj = PlanPath(ctx, path);
      if (!traj.ok()) {
        if (traj.status().code() == StatusCode::kInvalidInput) return traj.status();
        tried += "; " + name + ": " + traj.status().message();
        continue;
      }
      ctx.diagnostics.events.push_back(
          "carry_over: " + name + (c.rise ? "" : ", k2 " + FormatFixed(k2_, 3)) + ", " +
          FormatFixed(traj->end_time_s() - traj->start_time_s(), 2) + " s (spline " +
          FormatFixed(opt.duration_s, 2) + " s, the paper's " + FormatFixed(duration_s_, 2) +
          " s), clears the obstacle by " + FormatFixed(clearance * 1000, 1) + " mm; candidate " +
          std::to_string(attempt) + " of " + std::to_string(candidates.size()));
      return ExecuteTrajectory(ctx, *traj, "carry_over", {}, HoldingWatchdog(ctx, "carry_over"));
    }
    return NoSolution("no carry-over spline clears the obstacle by " +
                      FormatFixed(min_clearance_m_ * 1000, 1) +
                      " mm within the arm's reach and limits" + tried);
  }

 private:
  std::string item_, obstacle_, target_;
  double k1_, k2_, duration_s_, min_clearance_m_, time_budget_s_, max_velocity_jump_mps_,
      max_duration_s_, hand_radius_m_;
};

// ---------------------------------------------------------------- CarryPlanned
/// Carries the held item to `place_height_m` (its bottom above the target's
/// top) over the target's centre along a collision-free joint path
/// (planned_motion.h) that avoids every other perceived object and the table,
/// instead of the paper's spline over one obstacle. The tool keeps its
/// orientation at the goal (ComputeGrasp's place_on checked that IK reaches
/// it); Place then lowers the item straight down.
class CarryPlanned : public Action {
 public:
  CarryPlanned(std::string item, std::string target, double place_height_m,
               PlannedMotionOptions options)
      : item_(std::move(item)),
        target_(std::move(target)),
        place_height_m_(place_height_m),
        options_(options) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.grasp) return Failed("no grasp planned");
    Result<world::PerceivedItem> object = Item(ctx, item_);
    Result<world::PerceivedItem> pad = Item(ctx, target_);
    if (!object.ok()) return object.status();
    if (!pad.ok()) return pad.status();
    ThreadCpuTimer timer;
    // From the configuration the controller holds (where Lift planned to end).
    const Pose X_BG = ctx.arm().ForwardKinematics(HeldJointTarget(ctx));
    const Vec3 p_BO = X_BG * ctx.grasp->p_GO_G;
    const Vec3 p_BO_goal(
        pad->p_B.x(), pad->p_B.y(),
        pad->p_B.z() + pad->spec.height_m() / 2 + object->spec.height_m() / 2 + place_height_m_);
    Pose goal = X_BG;
    goal.translation() += p_BO_goal - p_BO;
    // The item in G: centred at p_GO_G, its major axis along G's x (ComputeGrasp).
    HeldBox held{item_, object->spec.size_m, Translation(ctx.grasp->p_GO_G)};
    Result<PlannedMotion> motion =
        PlanCollisionFreeMotion(ctx, "carry_planned", goal, {item_}, &held, options_);
    ctx.timings_ms["plan_motion"].push_back(timer.ElapsedMs());
    if (!motion.ok()) return motion.status();
    ctx.diagnostics.events.push_back(motion->summary);
    if (ctx.settings().keep_diagnostics) {
      for (double t = 0; t <= motion->trajectory.end_time_s(); t += 0.05) {
        ctx.diagnostics.planned_path_B.push_back(
            ctx.arm().ForwardKinematics(motion->trajectory.Sample(t).q).translation());
      }
    }
    return ExecuteTrajectory(ctx, motion->trajectory, "carry_planned", {},
                             HoldingWatchdog(ctx, "carry_planned"));
  }
  /// The timing needs the package's velocity and acceleration limits: a
  /// robot without them is refused before it picks the item up.
  Status CheckBeforeStart(const TaskContext& ctx) const override {
    if (Status s = options_.Check(); !s.ok()) return s;
    return PlannedMotionLimits(ctx, options_).status();
  }

 private:
  std::string item_, target_;
  double place_height_m_;
  PlannedMotionOptions options_;
};

// ---------------------------------------------------------------- Place
/// Lowers the object straight down until its bottom is `gap_m` above the
/// pad's top.
class Place : public Action {
 public:
  Place(std::string item, std::string target, double gap_m, MotionLimits limits)
      : item_(std::move(item)), target_(std::move(target)), gap_m_(gap_m), limits_(limits) {}
  Status Run(TaskContext& ctx) override {
    if (!ctx.grasp) return Failed("no grasp planned");
    Result<world::PerceivedItem> object = Item(ctx, item_);
    Result<world::PerceivedItem> pad = Item(ctx, target_);
    if (!object.ok()) return object.status();
    if (!pad.ok()) return pad.status();
    // From where the carry-over was planned to end (the controller's target),
    // not the measured pose, so tracking error is not baked into the goal:
    // the object's centre goes over the pad's centre, its bottom gap_m above it.
    const Pose X_BG_planned = ctx.arm().ForwardKinematics(ctx.q_target);
    const Vec3 p_BO = X_BG_planned * ctx.grasp->p_GO_G;
    const Vec3 p_BO_goal(
        pad->p_B.x(), pad->p_B.y(),
        pad->p_B.z() + pad->spec.height_m() / 2 + object->spec.height_m() / 2 + gap_m_);
    Pose goal = X_BG_planned;
    goal.translation() += p_BO_goal - p_BO;
    TrackingEnd end;
    end.tolerance_rad = 0.003;  // set down where planned: about 2 mm at the tool
    return MoveLine(ctx, "place", goal, limits_, end, HoldingWatchdog(ctx, "place"));
  }

 private:
  std::string item_, target_;
  double gap_m_;
  MotionLimits limits_;
};

// ---------------------------------------------------------------- Release
class Release : public Action {
 public:
  explicit Release(double timeout_s) : timeout_s_(timeout_s) {}
  Status Run(TaskContext& ctx) override {
    const double needed = (ctx.grasp ? ctx.grasp->object_width_m : 0.0) + 0.02;
    ctx.gripper().Open();
    return HoldUntil(
        ctx,
        [&]() -> std::optional<Status> {
          if (ctx.robot().ReadGripperState().width_m >= needed) return Status::Ok();
          return std::nullopt;
        },
        timeout_s_, "release");
  }

 private:
  double timeout_s_;
};

// ---------------------------------------------------------------- Retreat
class Retreat : public Action {
 public:
  Retreat(double height_m, double settle_s, MotionLimits limits)
      : height_m_(height_m), settle_s_(settle_s), limits_(limits) {}
  Status Run(TaskContext& ctx) override {
    Pose goal = MeasuredGripPose(ctx);
    goal.translation().z() += height_m_;
    AG_RETURN_IF_ERROR(MoveLine(ctx, "retreat", goal, limits_));
    return HoldFor(ctx, settle_s_, "retreat settle");
  }

 private:
  double height_m_, settle_s_;
  MotionLimits limits_;
};

Result<MotionLimits> ReadLimits(PortReader& p, double speed, double min_duration) {
  MotionLimits l;
  AG_PORT(v, p, "speed_mps", speed, 0.01, 1.0);
  AG_PORT(w, p, "angular_speed_radps", 1.0, 0.05, 3.0);
  l.max_speed_mps = v;
  l.max_angular_speed_radps = w;
  l.min_duration_s = min_duration;
  return l;
}

}  // namespace

void RegisterPickPlaceActions(ActionRegistry& reg) {
  reg.Register("LoadCalibration", [](PortReader& p) -> Result<ActionPtr> {
    return ActionPtr(new LoadCalibration(p.String("file", "")));
  });
  reg.Register("Perceive", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(attempts, p, "attempts", 3, 1, 20);
    return ActionPtr(new Perceive(static_cast<int>(attempts)));
  });
  reg.Register("InspectObject", [](PortReader& p) -> Result<ActionPtr> {
    AG_ROLE(item, p, "item", "the object to look at");
    AG_PORT(h, p, "height_m", 0.30, 0.1, 0.8);
    AG_PORT(settle, p, "settle_s", 0.3, 0.0, 5.0);
    Result<MotionLimits> l = ReadLimits(p, 0.3, 0.5);
    if (!l.ok()) return l.status();
    return ActionPtr(new InspectObject(item, h, settle, *l));
  });
  reg.Register("ComputeGrasp", [](PortReader& p) -> Result<ActionPtr> {
    AG_ROLE(item, p, "item", "the object to grasp");
    const std::string place_on = p.String("place_on", "");
    AG_PORT(gh, p, "grasp_height_m", 0.038, 0.0, 0.3);
    AG_PORT(depth, p, "max_depth_m", 0.015, 0.0, 0.3);
    AG_PORT(ph, p, "pregrasp_height_m", 0.12, 0.02, 0.5);
    return ActionPtr(new ComputeGrasp(item, place_on, gh, depth, ph));
  });
  reg.Register("Approach", [](PortReader& p) -> Result<ActionPtr> {
    Result<MotionLimits> fast = ReadLimits(p, 0.25, 0.5);
    if (!fast.ok()) return fast.status();
    AG_PORT(slow, p, "descend_speed_mps", 0.06, 0.01, 0.5);
    MotionLimits s = *fast;
    s.max_speed_mps = slow;
    return ActionPtr(new Approach(*fast, s));
  });
  reg.Register("Grasp", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(force, p, "force_N", 15, 0.5, 40);
    AG_PORT(timeout, p, "timeout_s", 2.0, 0.1, 30);
    return ActionPtr(new Grasp(force, timeout));
  });
  reg.Register("Lift", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(h, p, "height_m", 0.06, 0.005, 0.5);
    Result<MotionLimits> l = ReadLimits(p, 0.08, 0.5);
    if (!l.ok()) return l.status();
    return ActionPtr(new Lift(h, *l));
  });
  reg.Register("CarryOver", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(k1, p, "k1", 1.0, 0.5, 5.0);
    AG_PORT(k2, p, "k2", 0.6, 0.5, 5.0);
    AG_PORT(d, p, "duration_s", 4.0, 0.5, 30);
    AG_PORT(c, p, "min_clearance_m", 0.02, 0.0, 0.5);
    AG_PORT(budget, p, "time_budget_s", 1.0, 0.0, 30);
    AG_PORT(jump, p, "max_velocity_jump_mps", 0.08, 0.001, 10);
    AG_PORT(max_d, p, "max_duration_s", 12.0, 0.5, 60);
    AG_PORT(hand_r, p, "hand_radius_m", planning::TransitOptions().hand_radius_m, 0.0, 0.5);
    AG_ROLE(item, p, "item", "the object held");
    AG_ROLE(obstacle, p, "obstacle", "the object to carry it over");
    AG_ROLE(target, p, "target", "the object to set it down on");
    return ActionPtr(
        new CarryOver(item, obstacle, target, k1, k2, d, c, budget, jump, max_d, hand_r));
  });
  reg.Register("CarryPlanned", [](PortReader& p) -> Result<ActionPtr> {
    PlannedMotionOptions o;
    AG_PORT(h, p, "place_height_m", 0.05, 0.0, 0.5);
    AG_PORT(pad, p, "robot_padding_m", o.robot_padding_m, 0.0, 0.1);
    AG_PORT(margin, p, "obstacle_margin_m", o.obstacle_margin_m, 0.0, 0.1);
    AG_PORT(held, p, "held_item_margin_m", o.held_item_margin_m, 0.0, 0.1);
    AG_PORT(v, p, "velocity_scale", o.velocity_scale, 0.01, 1.0);
    AG_PORT(a, p, "acceleration_scale", o.acceleration_scale, 0.01, 1.0);
    AG_PORT(budget, p, "time_budget_s", o.time_budget_s, 0.01, 30);
    AG_PORT(seed, p, "seed", 1, 0, 1e9);
    AG_ROLE(item, p, "item", "the object held");
    AG_ROLE(target, p, "target", "the object to set it down on");
    o.robot_padding_m = pad;
    o.obstacle_margin_m = margin;
    o.held_item_margin_m = held;
    o.velocity_scale = v;
    o.acceleration_scale = a;
    o.time_budget_s = budget;
    o.seed = static_cast<uint64_t>(seed);
    return ActionPtr(new CarryPlanned(item, target, h, o));
  });
  reg.Register("Place", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(gap, p, "gap_m", 0.002, -0.01, 0.05);
    Result<MotionLimits> l = ReadLimits(p, 0.04, 0.3);
    if (!l.ok()) return l.status();
    AG_ROLE(item, p, "item", "the object held");
    AG_ROLE(target, p, "target", "the object to set it down on");
    return ActionPtr(new Place(item, target, gap, *l));
  });
  reg.Register("Release", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(timeout, p, "timeout_s", 2.0, 0.1, 30);
    return ActionPtr(new Release(timeout));
  });
  reg.Register("Retreat", [](PortReader& p) -> Result<ActionPtr> {
    AG_PORT(h, p, "height_m", 0.12, 0.01, 0.5);
    AG_PORT(settle, p, "settle_s", 0.5, 0.0, 5.0);
    Result<MotionLimits> l = ReadLimits(p, 0.15, 0.5);
    if (!l.ok()) return l.status();
    return ActionPtr(new Retreat(h, settle, *l));
  });
}

}  // namespace autograsp::task
