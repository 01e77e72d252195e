#pragma once
/// The blackboard a task runs against: the robot (through robot::Robot
/// only), the robot's own description and kinematics, the object library, the
/// world model perception builds, the plan, and diagnostics for reports.
/// Nothing here comes from the simulator.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/math/pose.h"
#include "autograsp/robot/sensor_types.h"
#include "autograsp/task/metered_robot.h"
#include "autograsp/world/object_library.h"
#include "autograsp/world/world_model.h"

namespace autograsp::robot {
class RobotModel;
class ArmKinematics;
struct RobotPackage;
}  // namespace autograsp::robot
namespace autograsp::perception {
struct StereoCalibration;
class OrientationEstimator;
}  // namespace autograsp::perception
namespace autograsp::control {
class JointTrackingController;
class GripperController;
}  // namespace autograsp::control

namespace autograsp::task {

/// Fixed settings of a task run (paths are absolute or relative to root_dir).
/// The robot's part names are empty by default: TaskContext::Initialize fills
/// them from the robot package (its camera roles "stereo_reference",
/// "stereo_second" and "hand_eye", and the manipulator chain); a non-empty
/// value overrides the package.
struct TaskSettings {
  std::string root_dir = ".";  ///< resolves relative paths
  /// The robot package (folder holding robot.json); required.
  std::string robot_package;
  std::string object_library = "models/objects/pick_place_items.json";
  /// Object models of this run that replace the library's extents (full x,
  /// y, z, m) of the items named: a scene that draws its objects' sizes
  /// tells the robot each object's model, as a benchmark hands out the
  /// models of its objects (never their poses). Every name must be a
  /// library item; extents finite and > 0.
  std::map<std::string, Eigen::Vector3d> object_sizes_m;
  std::string calibration_file = "data/calibration/stereo.yml";  ///< LoadCalibration's default
  std::string camera1;      ///< stereo reference camera (fixed to the robot)
  std::string camera2;      ///< second stereo camera
  std::string hand_camera;  ///< camera on the hand
  std::string arm_root;     ///< frame B: the manipulator chain's base
  std::string arm_tip;      ///< frame G: the manipulator's tool frame
  /// "cnn" (paper 002's network, falling back to "moments" with a logged
  /// reason in diagnostics.events when orientation_weights cannot be loaded)
  /// or "moments".
  std::string orientation_estimator = "cnn";
  std::string orientation_weights = "data/orientation_cnn.pt";  ///< the CNN's weights file
  bool keep_diagnostics = false;  ///< keep images and paths for --record
  /// Resolves `path` against root_dir unless it is absolute.
  std::string Resolve(const std::string& path) const;
};

/// Detection of one item in one image, for drawing.
struct ImageDetection {
  std::string item;
  double u = 0, v = 0;                       ///< centroid, px
  std::vector<std::pair<int, int>> contour;  ///< outer contour, px
};

/// What the stack keeps for reports when settings.keep_diagnostics is set.
struct Diagnostics {
  robot::CameraImage image1, image2, hand_image;
  std::vector<ImageDetection> detections1, detections2, hand_detections;
  std::vector<Vec3> planned_path_B;   ///< planned grasp-frame positions, m
  std::vector<Vec3> executed_path_B;  ///< measured grasp-frame positions (FK of encoders), m
  std::vector<world::PerceivedItem> perceived;  ///< the items as Perceive found them
  std::vector<std::string> events;              ///< human-readable notes (fallbacks taken etc.)
};

/// The grasp the planner chose.
struct GraspPlan {
  Pose X_BG_grasp;            ///< grasp frame at the grasp, in B
  Pose X_BG_pregrasp;         ///< above it, in B
  Vec3 p_GO_G;                ///< object centre in the grasp frame while held, m
  double object_width_m = 0;  ///< jaw opening the object needs (its narrow side), m
};

class TaskContext {
 public:
  /// The robot must outlive the context.
  TaskContext(robot::Robot& robot, TaskSettings settings);
  ~TaskContext();
  TaskContext(const TaskContext&) = delete;
  TaskContext& operator=(const TaskContext&) = delete;

  /// Loads the robot package, fills the settings' part names from it, builds
  /// the arm kinematics, the controllers and the object library, and creates
  /// the orientation estimator named in the settings (see
  /// TaskSettings::orientation_estimator for the CNN's fallback).
  Status Initialize();

  /// Pose in B of `camera`'s optical frame at joint angles q: its calibrated
  /// mount (calibration->mounts, from hand-eye calibration) when the loaded
  /// calibration has one, else the nominal optical frame of the robot
  /// description. kNotFound for a camera with neither; kInvalidInput if the
  /// mount body is not rigidly attached to the arm or the base.
  Result<Pose> CameraPose(const Eigen::VectorXd& q, const std::string& camera) const;

  MeteredRobot& robot() { return robot_; }
  const TaskSettings& settings() const { return settings_; }
  const robot::RobotPackage& robot_package() const { return *package_; }
  const robot::RobotModel& model() const;
  const robot::ArmKinematics& arm() const { return *arm_; }
  const world::ObjectLibrary& library() const { return library_; }
  perception::OrientationEstimator& orientation_estimator() { return *orientation_; }
  control::JointTrackingController& controller() { return *controller_; }
  control::GripperController& gripper() { return *gripper_; }

  world::WorldModel world;
  std::unique_ptr<perception::StereoCalibration> calibration;
  std::optional<GraspPlan> grasp;
  /// Stage timings (compute only), ms, e.g. "perceive".
  std::map<std::string, std::vector<double>> timings_ms;
  Diagnostics diagnostics;
  /// Joint target the controller holds between motions, rad.
  Eigen::VectorXd q_target;
  /// Control cycles run so far (for sub-sampling diagnostics).
  long cycles = 0;

 private:
  MeteredRobot robot_;
  TaskSettings settings_;
  std::unique_ptr<robot::RobotPackage> package_;
  std::unique_ptr<robot::ArmKinematics> arm_;
  world::ObjectLibrary library_;
  std::unique_ptr<perception::OrientationEstimator> orientation_;
  std::unique_ptr<control::JointTrackingController> controller_;
  std::unique_ptr<control::GripperController> gripper_;
};

}  // namespace autograsp::task
