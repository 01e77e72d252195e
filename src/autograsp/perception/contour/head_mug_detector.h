#pragma once
/// The mug seen from a robot's own head (paper 000 "Grab a Mug", Sec. III on
/// Nao): the stereo contour detector and tracker (cns_global_search.h,
/// cns_tracker.h) on the head's stereo pair, with the pair's intrinsics and
/// relative pose from its calibration file and the left camera's pose in the
/// robot's base frame B from the robot's own kinematics (the chain from the
/// base through the torso and the neck to the camera's optical frame, or to
/// the calibrated mount). "Up" for the detector is B's z axis seen in the left
/// camera (the robot stands upright at a level table), as the paper takes it
/// from forward kinematics. The result is the mug's pose in B: its frame O and
/// its handle angle about B's z. Nothing here reads a simulator.
///
/// Frames: B robot base (the package's base body), L left (stereo reference)
/// camera, optical (z forward, x right, y down), O the mesh's frame (bottom
/// centre, z along the axis, x toward the handle). Metres, radians,
/// milliseconds.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_tracker.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// X_BL of a robot's stereo reference camera from its joints: the kinematic
/// chain from the package's base body to the camera's optical frame site (the
/// robot description's nominal mount), or, if the calibration holds a mount
/// for that camera (CameraMount: body M and X_MC), to M times X_MC.
class HeadCameraKinematics {
 public:
  /// `camera`: empty for the package's "stereo_reference" camera. Errors:
  /// NotFound naming the package if it has no such camera or role;
  /// InvalidInput if the camera has no optical frame, or as
  /// robot::ArmKinematics::Create (no joint between base and camera, or a
  /// mount body not below the base).
  static Result<HeadCameraKinematics> Create(const robot::RobotPackage& package,
                                             const StereoCalibration* calibration = nullptr,
                                             const std::string& camera = "");
  const std::string& camera() const { return camera_; }
  /// The joints between base and camera, base first (for nao_like: TorsoLift,
  /// TorsoRoll, HeadYaw, HeadPitch).
  const std::vector<std::string>& joint_names() const { return chain_->joint_names(); }
  /// The joints of joint_names() from chain readings: chain name (robot.json
  /// chains) -> q of that chain's joints, rad or m. Errors: InvalidInput naming
  /// the joint no given chain holds, or a chain's q of the wrong size.
  Result<Eigen::VectorXd> JointsFromChains(
      const std::map<std::string, Eigen::VectorXd>& chain_q) const;
  /// X_BL at q (joint_names() order); a q of the wrong size throws UsageError.
  Pose CameraPose(const Eigen::VectorXd& q) const;
  /// True if the pose comes from a calibrated mount, false: the description's.
  bool calibrated_mount() const { return calibrated_mount_; }

 private:
  HeadCameraKinematics() = default;
  std::optional<robot::ArmKinematics> chain_;  // set by Create
  Pose X_tip_L_ = Pose::Identity();            // the optical frame in the chain's tip frame
  std::string camera_;
  bool calibrated_mount_ = false;
  // Chain name -> its joint names (the package's chains), for JointsFromChains.
  std::map<std::string, std::vector<std::string>> chains_;
};

/// Choices for HeadMugDetector.
struct HeadMugDetectorOptions {
  /// The detect/track state machine and its global search. The default
  /// search covers Nao's reach: object centres 0.14-0.45 m from the left
  /// camera (the mug clutter scenes' 0.25-0.65 m is a head farther away).
  CnsTrackerOptions tracker = DefaultTracker();
  CnsOptions cns;             ///< the CNS images (eq. 3)
  Vec3 up_B = Vec3::UnitZ();  ///< the table's normal in B (the robot upright), non-zero
  static CnsTrackerOptions DefaultTracker();
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// What one frame gave.
struct HeadMugObservation {
  /// A mug pose is reported (the tracker is in tracking mode: it detected the
  /// mug at or above detect_threshold, or is tracking it).
  bool found = false;
  TrackerMode mode = TrackerMode::kDetecting;  ///< after this frame
  bool switched = false;                       ///< the mode changed in this frame
  double score = 0;  ///< verification score of this frame (0 while a spread search runs)
  Pose X_BO = Pose::Identity();  ///< the mug's frame O in B, m (if found)
  /// The mug's centre in B (the model's centre_O: on the axis, half the body
  /// up), m (if found).
  Vec3 p_B_centre = Vec3::Zero();
  /// The handle's direction (O's x axis) about B's z, from B's x axis
  /// counter-clockwise, in (-pi, pi], rad (if found).
  double handle_yaw_rad = 0;
  Pose X_LO = Pose::Identity();  ///< the mug in the left camera (if found)
  Pose X_BL = Pose::Identity();  ///< the left camera in B used for this frame
  Vec3 up_L = Vec3::UnitZ();     ///< "up" given to the detector, unit, frame L
  double cns_ms = 0;             ///< both CNS images, wall time, ms
  double search_ms = 0;          ///< the tracker's Update (global or local search), ms
  double total_ms = 0;           ///< the whole Update, ms
};

/// The stereo contour detector and tracker on a robot head: the first frames
/// run the global search (detection), then each frame refines the last pose
/// (tracking) until the tracker gives up (CnsTracker). Between frames the
/// head may move: the tracked pose is carried over by the change of X_BL.
/// Keeps a pointer to `model` (must outlive it). Not thread-safe.
class HeadMugDetector {
 public:
  /// `rig`: the head's calibration (StereoRigFromCalibration). Errors:
  /// InvalidInput if options fail Check(), or as CnsTracker::Create.
  static Result<HeadMugDetector> Create(const CnsObjectModel* model, const StereoRig& rig,
                                        const HeadMugDetectorOptions& options = {});
  /// One stereo pair (left = the rig's left camera) taken with the left
  /// camera at X_BL (HeadCameraKinematics::CameraPose at the joints read with
  /// the images). Errors: InvalidInput if X_BL is not finite or the images'
  /// size is not the rig's; as ComputeCnsImageFromRgb and CnsTracker::Update.
  Result<HeadMugObservation> Update(const robot::CameraImage& left, const robot::CameraImage& right,
                                    const Pose& X_BL);
  /// Back to detection; the next frame starts a new global search.
  void Reset();
  TrackerMode mode() const { return tracker_->mode(); }

 private:
  HeadMugDetector() = default;
  const CnsObjectModel* model_ = nullptr;
  StereoRig rig_;
  HeadMugDetectorOptions options_;
  std::optional<CnsTracker> tracker_;
  std::optional<Pose> last_X_BL_;
};

/// The mug's handle angle of a pose X_BO: O's x axis projected on B's x-y
/// plane, atan2(y, x), rad in (-pi, pi]; 0 if O's x axis is vertical.
double HandleYaw(const Pose& X_BO);

}  // namespace autograsp::perception
