// Rigid-body dynamics of an ArmKinematics chain: gravity torques, potential
// energy, recursive Newton-Euler and the mass matrix. All vectors in the root frame.
#include <cmath>
#include <sstream>

#include "autograsp/common/check.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::robot {

namespace {

void CheckPayload(double payload_kg) {
  if (!(payload_kg >= 0) || !std::isfinite(payload_kg)) {
    std::ostringstream os;
    os << "ArmKinematics: payload_kg must be finite and >= 0, got " << payload_kg;
    throw UsageError(os.str());
  }
}

void CheckGravity(const Vec3& g) {
  if (!g.allFinite()) throw UsageError("ArmKinematics: gravity vector g_root must be finite");
}

}  // namespace

std::vector<ArmKinematics::LinkInertia> ArmKinematics::LinksWithPayload(double payload_kg) const {
  CheckPayload(payload_kg);
  std::vector<LinkInertia> links = links_;
  if (payload_kg > 0) {
    LinkInertia& L = links[tip_.joint];
    const Vec3 p = tip_.X_JF.translation();
    const double M = L.mass_kg + payload_kg;
    const Vec3 C = (L.mass_kg * L.p_JCm + payload_kg * p) / M;
    auto shift = [](double m, const Vec3& d) {
      return Mat3(m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
    };
    L.I_Cm_J = L.I_Cm_J + shift(L.mass_kg, L.p_JCm - C) + shift(payload_kg, p - C);
    L.mass_kg = M;
    L.p_JCm = C;
  }
  return links;
}

double ArmKinematics::MovingMass() const {
  double m = 0;
  for (const LinkInertia& L : links_) m += L.mass_kg;
  return m;
}

Eigen::VectorXd ArmKinematics::GravityTorques(const Eigen::VectorXd& q, const Vec3& g_root,
                                              double payload_kg) const {
  CheckGravity(g_root);
  const std::vector<LinkInertia> links = LinksWithPayload(payload_kg);
  Frames f;
  ComputeFrames(q, &f);
  const int n = num_joints();
  Eigen::VectorXd tau(n);
  // Mass and first moment of everything outboard of joint i.
  double m_out = 0;
  Vec3 s_out = Vec3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Pose& X = f.X_root_J[i];
    m_out += links[i].mass_kg;
    s_out += links[i].mass_kg * (X * links[i].p_JCm);
    const Vec3 z = X.linear() * joints_[i].axis;
    if (joints_[i].type == JointType::kHinge) {
      const Vec3 r = s_out - m_out * X.translation();
      tau[i] = -z.dot(r.cross(g_root));
    } else {
      tau[i] = -m_out * z.dot(g_root);
    }
  }
  return tau;
}

double ArmKinematics::PotentialEnergy(const Eigen::VectorXd& q, const Vec3& g_root,
                                      double payload_kg) const {
  CheckGravity(g_root);
  const std::vector<LinkInertia> links = LinksWithPayload(payload_kg);
  Frames f;
  ComputeFrames(q, &f);
  double V = 0;
  for (int i = 0; i < num_joints(); ++i)
    V -= links[i].mass_kg * g_root.dot(f.X_root_J[i] * links[i].p_JCm);
  return V;
}

Eigen::VectorXd ArmKinematics::Rnea(const Frames& f, const std::vector<LinkInertia>& links,
                                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    const Vec3& g_root) const {
  const int n = num_joints();
  std::vector<Vec3> z(n), o(n), w(n), wd(n), d(n), F(n), N(n);
  // Gravity enters as an upward acceleration of the root.
  Vec3 w_prev = Vec3::Zero(), wd_prev = Vec3::Zero(), a_prev = -g_root, o_prev = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Pose& X = f.X_root_J[i];
    z[i] = X.linear() * joints_[i].axis;
    o[i] = X.translation();
    const Vec3 r = o[i] - o_prev;
    Vec3 a = a_prev + wd_prev.cross(r) + w_prev.cross(w_prev.cross(r));
    if (joints_[i].type == JointType::kHinge) {
      w[i] = w_prev + z[i] * qd[i];
      wd[i] = wd_prev + z[i] * qdd[i] + w_prev.cross(z[i] * qd[i]);
    } else {
      w[i] = w_prev;
      wd[i] = wd_prev;
      a += z[i] * qdd[i] + 2.0 * w_prev.cross(z[i] * qd[i]);
    }
    const LinkInertia& L = links[i];
    d[i] = X.linear() * L.p_JCm + X.translation() - o[i];
    const Vec3 ac = a + wd[i].cross(d[i]) + w[i].cross(w[i].cross(d[i]));
    const Mat3 I = X.linear() * L.I_Cm_J * X.linear().transpose();
    F[i] = L.mass_kg * ac;
    N[i] = I * wd[i] + w[i].cross(I * w[i]);
    w_prev = w[i];
    wd_prev = wd[i];
    a_prev = a;
    o_prev = o[i];
  }
  Eigen::VectorXd tau(n);
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Vec3 r_next = i + 1 < n ? Vec3(o[i + 1] - o[i]) : Vec3::Zero();
    const Vec3 fi = F[i] + f_next;
    const Vec3 ni = N[i] + d[i].cross(F[i]) + n_next + r_next.cross(f_next);
    tau[i] = (joints_[i].type == JointType::kHinge ? z[i].dot(ni) : z[i].dot(fi)) +
             armature_[i] * qdd[i];
    f_next = fi;
    n_next = ni;
  }
  return tau;
}

Eigen::VectorXd ArmKinematics::InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd, const Vec3& g_root,
                                               double payload_kg) const {
  CheckSize(qd, "qd");
  CheckSize(qdd, "qdd");
  CheckGravity(g_root);
  const std::vector<LinkInertia> links = LinksWithPayload(payload_kg);
  Frames f;
  ComputeFrames(q, &f);
  return Rnea(f, links, qd, qdd, g_root);
}

Eigen::MatrixXd ArmKinematics::MassMatrix(const Eigen::VectorXd& q, double payload_kg) const {
  const std::vector<LinkInertia> links = LinksWithPayload(payload_kg);
  Frames f;
  ComputeFrames(q, &f);
  const int n = num_joints();
  Eigen::MatrixXd M(n, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    M.col(i) = Rnea(f, links, zero, Eigen::VectorXd::Unit(n, i), Vec3::Zero());
  return 0.5 * (M + M.transpose());  // symmetric up to round-off; make it exact
}

}  // namespace autograsp::robot
