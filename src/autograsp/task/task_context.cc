#include "autograsp/task/task_context.h"

#include <algorithm>
#include <filesystem>

#include "autograsp/common/log.h"
#include "autograsp/control/gripper_controller.h"
#include "autograsp/control/joint_controller.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/perception/learned/orientation_cnn.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::task {
namespace {

/// Orientation estimators by name (docs/design.md convention 10). "cnn" falls back
/// to "moments" when its weights do not load; the reason goes to `events`.
Result<std::unique_ptr<perception::OrientationEstimator>> MakeOrientationEstimator(
    const TaskSettings& settings, std::vector<std::string>* events) {
  const std::string& name = settings.orientation_estimator;
  if (name == "cnn") {
    Result<std::unique_ptr<perception::CnnOrientationEstimator>> cnn =
        perception::CnnOrientationEstimator::Load(settings.Resolve(settings.orientation_weights));
    if (cnn.ok()) {
      events->push_back("orientation estimator: cnn (" + settings.orientation_weights + ", " +
                        perception::OrientationCnnOutputName((*cnn)->architecture().output) +
                        " head)");
      return std::unique_ptr<perception::OrientationEstimator>(std::move(cnn).value());
    }
    const std::string why = "orientation: CNN unavailable (" + cnn.status().ToString() +
                            "); falling back to the moments estimator";
    events->push_back(why);
    log::Warn(why);
    return std::unique_ptr<perception::OrientationEstimator>(
        new perception::MomentsOrientationEstimator());
  }
  if (name == "moments") {
    events->push_back("orientation estimator: moments");
    return std::unique_ptr<perception::OrientationEstimator>(
        new perception::MomentsOrientationEstimator());
  }
  return InvalidInput("unknown orientation estimator '" + name + "' (known: cnn, moments)");
}

/// Fills the empty part names of `s` from the package.
Status FillPartNames(const robot::RobotDescription& d, TaskSettings& s) {
  const auto camera_for = [&](const std::string& role, std::string& name) -> Status {
    if (!name.empty()) return Status::Ok();
    Result<robot::CameraDescription> cam = d.CameraForRole(role);
    if (!cam.ok()) return InvalidInput(cam.status().message());
    name = cam->name;
    return Status::Ok();
  };
  AG_RETURN_IF_ERROR(camera_for("stereo_reference", s.camera1));
  AG_RETURN_IF_ERROR(camera_for("stereo_second", s.camera2));
  AG_RETURN_IF_ERROR(camera_for("hand_eye", s.hand_camera));
  if (s.arm_root.empty()) s.arm_root = d.manipulator_chain().base;
  if (s.arm_tip.empty()) s.arm_tip = d.tool_frame;
  return Status::Ok();
}

}  // namespace

std::string TaskSettings::Resolve(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(root_dir) / path).string();
}

TaskContext::TaskContext(robot::Robot& robot, TaskSettings settings)
    : robot_(robot), settings_(std::move(settings)) {}

TaskContext::~TaskContext() = default;

const robot::RobotModel& TaskContext::model() const { return package_->model; }

Result<Pose> TaskContext::CameraPose(const Eigen::VectorXd& q, const std::string& camera) const {
  if (calibration) {
    if (const perception::CameraMount* m = calibration->FindMount(camera)) {
      if (!arm_->HasFrame(m->body)) {
        return InvalidInput("calibration: camera " + camera + " is mounted on body " + m->body +
                            ", which is not fixed to the base or a link of chain " +
                            package_->description.manipulator);
      }
      return arm_->FramePose(q, m->body) * m->X_MC;
    }
  }
  for (const robot::CameraDescription& c : package_->description.cameras) {
    if (c.name != camera) continue;
    if (c.optical_frame.empty() || !arm_->HasFrame(c.optical_frame)) {
      return NotFound("camera " + camera +
                      " has no calibrated mount and no nominal optical frame "
                      "fixed to the arm or base (robot description " +
                      package_->description.path + ")");
    }
    return arm_->FramePose(q, c.optical_frame);
  }
  return NotFound("camera " + camera + ": not a camera of robot " + package_->description.name);
}

Status TaskContext::Initialize() {
  if (settings_.robot_package.empty()) {
    return InvalidInput("TaskSettings.robot_package: empty (the folder of the robot's robot.json)");
  }
  Result<robot::RobotPackage> package =
      robot::LoadRobotPackage(settings_.Resolve(settings_.robot_package));
  if (!package.ok()) return package.status();
  package_ = std::make_unique<robot::RobotPackage>(std::move(package).value());
  const robot::RobotDescription& d = package_->description;
  AG_RETURN_IF_ERROR(FillPartNames(d, settings_));
  Result<robot::ArmKinematics> arm =
      robot::ArmKinematics::Create(package_->model, settings_.arm_root, settings_.arm_tip);
  if (!arm.ok()) return arm.status();
  arm_ = std::make_unique<robot::ArmKinematics>(std::move(arm).value());
  if (Status bound = robot_.Bind(d.manipulator, d.hand); !bound.ok()) {
    return Status(bound.code(), "robot description " + d.path + ": " + bound.message());
  }
  if (arm_->num_joints() != robot_.num_arm_joints()) {
    return InvalidInput(d.model_path + ": the chain " + settings_.arm_root + " -> " +
                        settings_.arm_tip + " has " + std::to_string(arm_->num_joints()) +
                        " joints but the robot reports " + std::to_string(robot_.num_arm_joints()));
  }
  // The cameras the task locates by kinematics need a nominal optical frame
  // (until a calibration gives their mounts).
  for (const std::string& camera : {settings_.camera1, settings_.hand_camera}) {
    Result<Pose> X_BC = CameraPose(robot_.ReadArmState().q, camera);
    if (!X_BC.ok()) return InvalidInput(X_BC.status().message());
  }
  Result<world::ObjectLibrary> lib =
      world::LoadObjectLibrary(settings_.Resolve(settings_.object_library));
  if (!lib.ok()) return lib.status();
  library_ = std::move(lib).value();
  for (const auto& [name, size] : settings_.object_sizes_m) {
    auto it = std::find_if(library_.items.begin(), library_.items.end(),
                           [&](const world::ItemSpec& i) { return i.name == name; });
    if (it == library_.items.end()) {
      return InvalidInput("TaskSettings.object_sizes_m: '" + name + "' is not an item of " +
                          settings_.Resolve(settings_.object_library));
    }
    if (!size.allFinite() || !(size.array() > 0).all()) {
      return InvalidInput("TaskSettings.object_sizes_m['" + name +
                          "']: extents must be finite and > 0 m");
    }
    it->size_m = size;
  }
  Result<std::unique_ptr<perception::OrientationEstimator>> est =
      MakeOrientationEstimator(settings_, &diagnostics.events);
  if (!est.ok()) return est.status();
  orientation_ = std::move(est).value();
  Result<control::JointControllerOptions> gains =
      control::JointControllerOptions::ForArm(*arm_, robot_.control_period_s());
  if (!gains.ok()) return gains.status();
  Result<control::JointTrackingController> ctrl =
      control::JointTrackingController::Create(*arm_, *gains);
  if (!ctrl.ok()) return ctrl.status();
  controller_ = std::make_unique<control::JointTrackingController>(std::move(ctrl).value());
  const robot::HandDescription& hand = d.manipulator_hand();
  if (hand.kind != robot::HandKind::kParallelJaw) {
    return InvalidInput("robot description " + d.path +
                        ": the task's gripper control needs a "
                        "parallel-jaw hand; hand " +
                        hand.name + " is " + robot::HandKindName(hand.kind));
  }
  control::GripperControllerOptions gripper_options;
  gripper_options.open_width_m = hand.max_opening_m;
  gripper_options.closed_width_m = hand.min_opening_m;
  gripper_options.max_force_N = hand.max_force_N;
  Result<control::GripperController> gripper = control::GripperController::Create(gripper_options);
  if (!gripper.ok()) return gripper.status();
  gripper_ = std::make_unique<control::GripperController>(std::move(gripper).value());
  q_target = robot_.ReadArmState().q;  // hold where the arm starts
  return Status::Ok();
}

}  // namespace autograsp::task
