#pragma once
/// ArmKinematics: a serial chain of a RobotModel from a root body (e.g. "base",
/// frame B) to a tip frame (a site or body, e.g. "r_grip", frame G), with
/// forward kinematics, geometric Jacobians and rigid-body dynamics (gravity,
/// mass matrix, recursive Newton-Euler). All poses and vectors are in the root
/// frame; joint values in rad (hinge) or m (slide).
///
/// Everything rigidly attached after a chain joint moves with it. Bodies behind
/// joints that are not in the chain (the fingers' slide joints, a side branch)
/// are treated as locked at their ref position for the dynamics, and their
/// frames are not available to FramePose.
///
/// A value type: copyable, const after Create, no reference to the RobotModel.
#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::robot {

/// 6 x n geometric Jacobian: rows 0-2 linear velocity of the frame origin,
/// rows 3-5 angular velocity, both in the root frame, per unit joint velocity.
using Jacobian6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Serial-chain kinematics and dynamics of one arm (see the file comment).
class ArmKinematics {
 public:
  /// Builds the chain from `root_body` down to `tip_frame` (a site or a body
  /// below the root). The chain's joints are the hinge and slide joints on the
  /// path, in order from the root. kNotFound for unknown names; kInvalidInput
  /// if the tip is not below the root, the path has a ball/free joint or no joint.
  static Result<ArmKinematics> Create(const RobotModel& model, const std::string& root_body,
                                      const std::string& tip_frame);

  /// Number of chain joints n.
  int num_joints() const { return static_cast<int>(joints_.size()); }
  /// Root body name (frame of every output).
  const std::string& root_name() const { return root_name_; }
  /// Tip frame name.
  const std::string& tip_name() const { return tip_name_; }
  /// Chain joint names, root to tip.
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// Joint position limits, rad or m; -inf/+inf for an unlimited joint.
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  /// Symmetric effort limits from the model's actuators, N m (hinge) or N
  /// (slide); +inf for a joint no actuator limits.
  const Eigen::VectorXd& effort_limits() const { return effort_; }
  /// Joint viscous damping, N m s/rad (passive force -damping * qd in the model).
  const Eigen::VectorXd& damping() const { return damping_; }
  /// Joint armature (rotor inertia), kg m^2.
  const Eigen::VectorXd& armature() const { return armature_; }
  /// Centre of the joint limits (0 for unlimited joints), rad.
  Eigen::VectorXd MidRange() const;
  /// True if lower - tol <= q <= upper + tol for every joint.
  bool WithinLimits(const Eigen::VectorXd& q, double tol = 0) const;
  /// q clamped into the limits.
  Eigen::VectorXd Clamp(const Eigen::VectorXd& q) const;

  /// X_root_tip at q. A q of the wrong size throws UsageError.
  Pose ForwardKinematics(const Eigen::VectorXd& q) const;
  /// X_root_tip and the tip Jacobian in one pass (the IK inner loop).
  void ForwardKinematicsAndJacobian(const Eigen::VectorXd& q, Pose* X_root_tip,
                                    Jacobian6X* J) const;
  /// Geometric Jacobian of the tip frame origin, in the root frame.
  Jacobian6X Jacobian(const Eigen::VectorXd& q) const;

  /// True if `name` is a site or body that FramePose can evaluate: rigidly
  /// attached to the root or to a chain link.
  bool HasFrame(const std::string& name) const;
  /// X_root_F for a site or body F rigidly attached to the root or to a chain
  /// link (e.g. "r_flange", "right_hand_camera_optical", "head_camera_optical").
  /// An unknown or non-rigid frame throws UsageError.
  Pose FramePose(const Eigen::VectorXd& q, const std::string& frame) const;
  /// Geometric Jacobian of frame F's origin (as Jacobian(), for FramePose frames).
  Jacobian6X FrameJacobian(const Eigen::VectorXd& q, const std::string& frame) const;

  /// One chain joint. Its frame J_i: X_root_Ji(q) = X_root_J(i-1)(q) * X_prev_J * Motion(q_i -
  /// ref), Motion a rotation about `axis` (hinge) or a translation along it (slide).
  struct ChainJoint {
    JointType type = JointType::kHinge;
    Pose X_prev_J =
        Pose::Identity();       ///< fixed offset from the previous joint's moving frame (or root)
    Vec3 axis = Vec3::UnitZ();  ///< unit axis in J_i
    double ref = 0;
  };
  /// Chain joint i (root to tip); an index out of range throws UsageError.
  const ChainJoint& chain_joint(int i) const;
  /// Moving frame X_root_Ji of every chain joint at q (a collision model's
  /// links); a q of the wrong size throws UsageError.
  void JointFrames(const Eigen::VectorXd& q, std::vector<Pose>* X_root_J) const;

  /// Where a model body sits on the chain: fixed to chain joint `joint`'s
  /// moving frame (-1: the root frame) at X_JF. A body behind a joint outside
  /// the chain (a finger's slide) is placed with that joint at its ref, and
  /// `locked_by` names the joint (the first one on its path from the chain).
  struct BodyPlacement {
    bool below_root = false;  ///< false for bodies outside the root's subtree
    int joint = -1;
    Pose X_JF = Pose::Identity();
    std::string locked_by;
  };
  /// One entry per body of the model the chain was built from, by body index.
  const std::vector<BodyPlacement>& body_placements() const { return body_placements_; }

  /// Joint torques that hold the arm still against gravity (G(q) in
  /// M qdd + C qd + G = tau), N m. `g_root` is gravity in the root frame, m/s^2;
  /// `payload_kg` a point mass at the tip frame origin.
  Eigen::VectorXd GravityTorques(const Eigen::VectorXd& q, const Vec3& g_root = Vec3(0, 0, -9.81),
                                 double payload_kg = 0) const;
  /// Gravitational potential energy of the links (and payload), J, zero at the
  /// root origin: V = -sum m g . p_com. GravityTorques is its gradient.
  double PotentialEnergy(const Eigen::VectorXd& q, const Vec3& g_root = Vec3(0, 0, -9.81),
                         double payload_kg = 0) const;
  /// Joint-space mass matrix including armature, kg m^2 (symmetric positive definite).
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q, double payload_kg = 0) const;
  /// Recursive Newton-Euler: tau = M(q) qdd + C(q, qd) qd + G(q), N m, with
  /// armature in M. Passive joint damping is not included (see damping()).
  Eigen::VectorXd InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd,
                                  const Vec3& g_root = Vec3(0, 0, -9.81),
                                  double payload_kg = 0) const;
  /// Total mass moved by the chain (all links after the first joint), kg.
  double MovingMass() const;

 private:
  /// A frame fixed to joint `joint`'s moving frame (-1: the root).
  struct Attachment {
    int joint = -1;
    Pose X_JF = Pose::Identity();
  };
  /// Composite rigid body moving with one joint, in that joint's moving frame.
  struct LinkInertia {
    double mass_kg = 0;
    Vec3 p_JCm = Vec3::Zero();
    Mat3 I_Cm_J = Mat3::Zero();  ///< about the centre of mass, expressed in J
  };
  /// Kinematic state of all joint frames at one q.
  struct Frames {
    std::vector<Pose> X_root_J;  ///< moving frame of each joint
  };

  void CheckSize(const Eigen::VectorXd& v, const char* what) const;
  void ComputeFrames(const Eigen::VectorXd& q, Frames* f) const;
  Pose AttachedPose(const Frames& f, const Attachment& a) const;
  Jacobian6X JacobianAt(const Frames& f, const Vec3& p_root) const;
  const Attachment& FindFrame(const std::string& name) const;
  /// Link inertias with the payload added at the tip.
  std::vector<LinkInertia> LinksWithPayload(double payload_kg) const;
  /// Recursive Newton-Euler on precomputed frames (armature included).
  Eigen::VectorXd Rnea(const Frames& f, const std::vector<LinkInertia>& links,
                       const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                       const Vec3& g_root) const;

  std::string root_name_, tip_name_;
  std::vector<ChainJoint> joints_;
  std::vector<std::string> joint_names_;
  Eigen::VectorXd lower_, upper_, effort_, damping_, armature_;
  Attachment tip_;
  std::unordered_map<std::string, Attachment> frames_;
  /// Frames below a joint outside the chain: name -> that joint's name.
  std::unordered_map<std::string, std::string> non_rigid_frames_;
  std::vector<LinkInertia> links_;
  std::vector<BodyPlacement> body_placements_;
};

}  // namespace autograsp::robot
