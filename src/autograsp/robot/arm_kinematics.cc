#include "autograsp/robot/arm_kinematics.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "autograsp/common/check.h"

namespace autograsp::robot {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Adds a rigid body (mass m, centre c, inertia I about c, all in one frame) to a composite.
void AddMass(double m, const Vec3& c, const Mat3& I, double* M, Vec3* C, Mat3* Ic) {
  if (m <= 0 && I.isZero()) return;
  const double M_new = *M + m;
  const Vec3 C_new = M_new > 0 ? Vec3((*M * *C + m * c) / M_new) : *C;
  auto shift = [](double mass, const Vec3& d) {
    return Mat3(mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  *Ic = *Ic + shift(*M, *C - C_new) + I + shift(m, c - C_new);
  *M = M_new;
  *C = C_new;
}

}  // namespace

Result<ArmKinematics> ArmKinematics::Create(const RobotModel& model, const std::string& root_body,
                                            const std::string& tip_frame) {
  const int root = model.FindBody(root_body);
  if (root < 0)
    return NotFound("ArmKinematics(" + model.source_path() + "): no body named '" + root_body +
                    "'");
  const int tip_site = model.FindSite(tip_frame);
  const int tip_body_as_body = model.FindBody(tip_frame);
  if (tip_site < 0 && tip_body_as_body < 0) {
    return NotFound("ArmKinematics(" + model.source_path() + "): no site or body named '" +
                    tip_frame + "'");
  }
  const int tip_body = tip_site >= 0 ? model.site(tip_site).body : tip_body_as_body;
  if (!model.IsAncestorOrSelf(root, tip_body) || (tip_site < 0 && tip_body == root)) {
    return InvalidInput("ArmKinematics(" + model.source_path() + "): tip '" + tip_frame +
                        "' is not below root body '" + root_body + "'");
  }

  ArmKinematics arm;
  arm.root_name_ = root_body;
  arm.tip_name_ = tip_frame;

  // Bodies from the root (exclusive) down to the tip body.
  std::vector<int> path;
  for (int b = tip_body; b != root; b = model.body(b).parent) path.insert(path.begin(), b);
  const std::unordered_set<int> on_path(path.begin(), path.end());

  std::unordered_map<int, Attachment> att;    // body -> attachment
  std::unordered_map<int, std::string> lock;  // body -> first non-chain joint above it ("" = rigid)
  att[root] = Attachment{};
  lock[root] = "";
  Attachment cur;
  std::vector<int> model_joints;
  for (int b : path) {
    cur.X_JF = cur.X_JF * model.body(b).X_PB;
    for (int j : model.body(b).joints) {
      const Joint& jt = model.joint(j);
      if (jt.type != JointType::kHinge && jt.type != JointType::kSlide) {
        return InvalidInput("ArmKinematics(" + model.source_path() + "): joint '" + jt.name +
                            "' (line " + std::to_string(jt.source_line) + ") on the chain is a " +
                            JointTypeName(jt.type) +
                            " joint; only hinge and slide joints are supported");
      }
      ChainJoint cj;
      cj.type = jt.type;
      cj.X_prev_J = cur.X_JF * Translation(jt.pos_B);
      cj.axis = jt.axis_B;
      cj.ref = jt.ref;
      arm.joints_.push_back(cj);
      model_joints.push_back(j);
      cur = Attachment{static_cast<int>(arm.joints_.size()) - 1, Translation(-jt.pos_B)};
    }
    att[b] = cur;
    lock[b] = "";
  }
  if (arm.joints_.empty()) {
    return InvalidInput("ArmKinematics(" + model.source_path() +
                        "): no hinge or slide joint between '" + root_body + "' and '" + tip_frame +
                        "'");
  }
  arm.tip_ = tip_site >= 0
                 ? Attachment{att[tip_body].joint, att[tip_body].X_JF * model.site(tip_site).X_BS}
                 : att[tip_body];

  // Every other body below the root follows its parent; its own joints (not in
  // the chain) are locked at ref.
  std::vector<int> stack = {root};
  std::vector<int> subtree;
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    subtree.push_back(b);
    for (int c : model.body(b).children) {
      if (!on_path.count(c)) {
        const Attachment& pa = att[b];
        att[c] = Attachment{pa.joint, pa.X_JF * model.body(c).X_PB};
        std::string l = lock[b];
        if (l.empty() && !model.body(c).joints.empty()) {
          const Joint& j0 = model.joint(model.body(c).joints[0]);
          l = j0.name.empty() ? "(unnamed joint, line " + std::to_string(j0.source_line) + ")"
                              : j0.name;
        }
        lock[c] = l;
      }
      stack.push_back(c);
    }
  }

  arm.body_placements_.assign(model.num_bodies(), BodyPlacement{});
  for (int b : subtree) {
    BodyPlacement& p = arm.body_placements_[b];
    p.below_root = true;
    p.joint = att[b].joint;
    p.X_JF = att[b].X_JF;
    p.locked_by = lock[b];
  }

  // Named frames: bodies, then sites (a site shadows a body of the same name).
  for (int b : subtree) {
    const Body& body = model.body(b);
    auto add = [&](const std::string& name, const Attachment& a) {
      if (name.empty()) return;
      if (lock[b].empty()) {
        arm.frames_[name] = a;
      } else {
        arm.non_rigid_frames_[name] = lock[b];
      }
    };
    add(body.name, att[b]);
    for (int s : body.sites)
      add(model.site(s).name, Attachment{att[b].joint, att[b].X_JF * model.site(s).X_BS});
  }

  // Composite inertia of each link (locked bodies included).
  const int n = arm.num_joints();
  arm.links_.assign(n, LinkInertia{});
  for (int b : subtree) {
    const Attachment& a = att[b];
    const Inertial& in = model.body(b).inertial;
    if (a.joint < 0 || !in.specified) continue;
    const Mat3 R = a.X_JF.linear();
    LinkInertia& L = arm.links_[a.joint];
    AddMass(in.mass_kg, a.X_JF * in.p_BCm, R * in.I_BCm_B * R.transpose(), &L.mass_kg, &L.p_JCm,
            &L.I_Cm_J);
  }

  arm.lower_.resize(n);
  arm.upper_.resize(n);
  arm.effort_.resize(n);
  arm.damping_.resize(n);
  arm.armature_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& jt = model.joint(model_joints[i]);
    arm.joint_names_.push_back(jt.name);
    arm.lower_[i] = jt.limited ? jt.lower : -kInf;
    arm.upper_[i] = jt.limited ? jt.upper : kInf;
    arm.damping_[i] = jt.damping;
    arm.armature_[i] = jt.armature;
    const std::vector<int> acts = model.ActuatorsOfJoint(model_joints[i]);
    double e = acts.empty() ? kInf : 0.0;
    for (int a : acts) e += model.actuator(a).SymmetricEffortLimit();
    arm.effort_[i] = e;
  }
  return arm;
}

Eigen::VectorXd ArmKinematics::MidRange() const {
  Eigen::VectorXd m(num_joints());
  for (int i = 0; i < num_joints(); ++i) {
    m[i] = (std::isfinite(lower_[i]) && std::isfinite(upper_[i])) ? 0.5 * (lower_[i] + upper_[i])
                                                                  : 0.0;
  }
  return m;
}

bool ArmKinematics::WithinLimits(const Eigen::VectorXd& q, double tol) const {
  CheckSize(q, "q");
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= lower_[i] - tol && q[i] <= upper_[i] + tol)) return false;
  }
  return true;
}

Eigen::VectorXd ArmKinematics::Clamp(const Eigen::VectorXd& q) const {
  CheckSize(q, "q");
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

void ArmKinematics::CheckSize(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != num_joints()) {
    std::ostringstream os;
    os << "ArmKinematics(" << root_name_ << " -> " << tip_name_ << "): expected " << what
       << " of size " << num_joints() << ", got " << v.size()
       << " (one entry per chain joint, see joint_names())";
    throw UsageError(os.str());
  }
}

void ArmKinematics::ComputeFrames(const Eigen::VectorXd& q, Frames* f) const {
  CheckSize(q, "q");
  const int n = num_joints();
  f->X_root_J.resize(n);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = joints_[i];
    Pose motion = Pose::Identity();
    const double x = q[i] - j.ref;
    if (j.type == JointType::kHinge) {
      motion.linear() = Eigen::AngleAxisd(x, j.axis).toRotationMatrix();
    } else {
      motion.translation() = j.axis * x;
    }
    f->X_root_J[i] = (i == 0 ? j.X_prev_J : f->X_root_J[i - 1] * j.X_prev_J) * motion;
  }
}

const ArmKinematics::ChainJoint& ArmKinematics::chain_joint(int i) const {
  if (i < 0 || i >= num_joints()) {
    throw UsageError("ArmKinematics::chain_joint(" + std::to_string(i) + "): the chain has " +
                     std::to_string(num_joints()) + " joints");
  }
  return joints_[i];
}

void ArmKinematics::JointFrames(const Eigen::VectorXd& q, std::vector<Pose>* X_root_J) const {
  Frames f;
  ComputeFrames(q, &f);
  *X_root_J = std::move(f.X_root_J);
}

Pose ArmKinematics::AttachedPose(const Frames& f, const Attachment& a) const {
  return a.joint < 0 ? a.X_JF : f.X_root_J[a.joint] * a.X_JF;
}

Jacobian6X ArmKinematics::JacobianAt(const Frames& f, const Vec3& p_root) const {
  // Only joints up to the attachment move the point; callers pass frames whose
  // attachment is the last joint or zero out the rest.
  const int n = num_joints();
  Jacobian6X J(6, n);
  for (int i = 0; i < n; ++i) {
    const Vec3 z = f.X_root_J[i].linear() * joints_[i].axis;
    if (joints_[i].type == JointType::kHinge) {
      J.col(i).head<3>() = z.cross(p_root - f.X_root_J[i].translation());
      J.col(i).tail<3>() = z;
    } else {
      J.col(i).head<3>() = z;
      J.col(i).tail<3>().setZero();
    }
  }
  return J;
}

Pose ArmKinematics::ForwardKinematics(const Eigen::VectorXd& q) const {
  Frames f;
  ComputeFrames(q, &f);
  return AttachedPose(f, tip_);
}

void ArmKinematics::ForwardKinematicsAndJacobian(const Eigen::VectorXd& q, Pose* X_root_tip,
                                                 Jacobian6X* J) const {
  Frames f;
  ComputeFrames(q, &f);
  const Pose X = AttachedPose(f, tip_);
  if (J) {
    *J = JacobianAt(f, X.translation());
    if (tip_.joint + 1 < num_joints()) J->rightCols(num_joints() - tip_.joint - 1).setZero();
  }
  if (X_root_tip) *X_root_tip = X;
}

Jacobian6X ArmKinematics::Jacobian(const Eigen::VectorXd& q) const {
  Jacobian6X J;
  ForwardKinematicsAndJacobian(q, nullptr, &J);
  return J;
}

bool ArmKinematics::HasFrame(const std::string& name) const { return frames_.count(name) > 0; }

const ArmKinematics::Attachment& ArmKinematics::FindFrame(const std::string& name) const {
  auto it = frames_.find(name);
  if (it != frames_.end()) return it->second;
  std::ostringstream os;
  os << "ArmKinematics(" << root_name_ << " -> " << tip_name_ << "): frame '" << name << "' ";
  auto nr = non_rigid_frames_.find(name);
  if (nr != non_rigid_frames_.end()) {
    os << "moves with joint '" << nr->second
       << "', which is not in the chain; use a frame rigidly attached to "
       << "the root or a chain link";
  } else {
    os << "is not a site or body below root '" << root_name_ << "'";
  }
  throw UsageError(os.str());
}

Pose ArmKinematics::FramePose(const Eigen::VectorXd& q, const std::string& frame) const {
  const Attachment& a = FindFrame(frame);
  Frames f;
  ComputeFrames(q, &f);
  return AttachedPose(f, a);
}

Jacobian6X ArmKinematics::FrameJacobian(const Eigen::VectorXd& q, const std::string& frame) const {
  const Attachment& a = FindFrame(frame);
  Frames f;
  ComputeFrames(q, &f);
  Jacobian6X J = JacobianAt(f, AttachedPose(f, a).translation());
  if (a.joint + 1 < num_joints()) J.rightCols(num_joints() - a.joint - 1).setZero();
  return J;
}

}  // namespace autograsp::robot
