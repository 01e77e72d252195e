#include "autograsp/task/task_context.h"

#include <filesystem>

#include "autograsp/control/gripper_controller.h"
#include "autograsp/control/joint_controller.h"
#include "autograsp/common/log.h"
#include "autograsp/perception/calibration.h"
#include "autograsp/perception/orientation_cnn.h"
#include "autograsp/perception/orientation_estimator.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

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
                        perception::OrientationCnnOutputName((*cnn)->architecture().output) + " head)");
      return std::unique_ptr<perception::OrientationEstimator>(std::move(cnn).value());
    }
    const std::string why = "orientation: CNN unavailable (" + cnn.status().ToString() +
                            "); falling back to the moments estimator";
    events->push_back(why);
    log::Warn(why);
    return std::unique_ptr<perception::OrientationEstimator>(new perception::MomentsOrientationEstimator());
  }
  if (name == "moments") {
    events->push_back("orientation estimator: moments");
    return std::unique_ptr<perception::OrientationEstimator>(
        new perception::MomentsOrientationEstimator());
  }
  return InvalidInput("unknown orientation estimator '" + name + "' (known: cnn, moments)");
}

}  // namespace

std::string TaskSettings::Resolve(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(root_dir) / path).string();
}

TaskContext::TaskContext(robot::RobotInterface& robot, TaskSettings settings)
    : robot_(robot), settings_(std::move(settings)) {}

TaskContext::~TaskContext() = default;

Status TaskContext::Initialize() {
  Result<robot::RobotModel> model = robot::RobotModel::LoadMjcf(settings_.Resolve(settings_.robot_model));
  if (!model.ok()) return model.status();
  model_ = std::make_unique<robot::RobotModel>(std::move(model).value());
  Result<robot::ArmKinematics> arm =
      robot::ArmKinematics::Create(*model_, settings_.arm_root, settings_.arm_tip);
  if (!arm.ok()) return arm.status();
  arm_ = std::make_unique<robot::ArmKinematics>(std::move(arm).value());
  if (arm_->num_joints() != robot_.num_arm_joints()) {
    return InvalidInput(settings_.robot_model + ": the chain " + settings_.arm_root + " -> " +
                        settings_.arm_tip + " has " + std::to_string(arm_->num_joints()) +
                        " joints but the robot reports " + std::to_string(robot_.num_arm_joints()));
  }
  for (const std::string& f : {settings_.camera1_frame, settings_.hand_camera_frame}) {
    if (!arm_->HasFrame(f)) {
      return InvalidInput(settings_.robot_model + ": no frame '" + f + "' fixed to the arm or base");
    }
  }
  Result<world::ObjectLibrary> lib = world::LoadObjectLibrary(settings_.Resolve(settings_.object_library));
  if (!lib.ok()) return lib.status();
  library_ = std::move(lib).value();
  Result<std::unique_ptr<perception::OrientationEstimator>> est =
      MakeOrientationEstimator(settings_, &diagnostics.events);
  if (!est.ok()) return est.status();
  orientation_ = std::move(est).value();
  Result<control::JointControllerOptions> gains =
      control::JointControllerOptions::ForArm(*arm_, robot_.control_period_s());
  if (!gains.ok()) return gains.status();
  Result<control::JointTrackingController> ctrl = control::JointTrackingController::Create(*arm_, *gains);
  if (!ctrl.ok()) return ctrl.status();
  controller_ = std::make_unique<control::JointTrackingController>(std::move(ctrl).value());
  Result<control::GripperController> gripper = control::GripperController::Create();
  if (!gripper.ok()) return gripper.status();
  gripper_ = std::make_unique<control::GripperController>(std::move(gripper).value());
  q_target = robot_.ReadArmState().q;  // hold where the arm starts
  return Status::Ok();
}

}  // namespace autograsp::task
