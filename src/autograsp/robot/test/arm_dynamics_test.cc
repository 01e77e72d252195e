#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::Baxter;
using testing::RightArm;

const Vec3 kG(0, 0, -9.81);

Eigen::VectorXd RandomQ(const ArmKinematics& arm, Rng& rng) {
  Eigen::VectorXd q(arm.num_joints());
  for (int i = 0; i < q.size(); ++i)
    q[i] = rng.Uniform(arm.lower_limits()[i], arm.upper_limits()[i]);
  return q;
}

/// Nearest ancestor-or-self of `b` whose frame the arm can evaluate (the
/// fingers are locked to the flange).
int RigidAnchor(const ArmKinematics& arm, const RobotModel& m, int b) {
  while (!arm.HasFrame(m.body(b).name)) b = m.body(b).parent;
  return b;
}

/// Bodies below r_link1 (inclusive): everything the right arm's joints move.
std::vector<int> ArmBodies(const RobotModel& m) {
  std::vector<int> out;
  const int l1 = m.FindBody("r_link1");
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (m.IsAncestorOrSelf(l1, b)) out.push_back(b);
  }
  return out;
}

Mat3 Skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// Potential energy from the model's bodies, independent of the arm's composite links.
double IndependentPotential(const Eigen::VectorXd& q) {
  const RobotModel& m = Baxter();
  const ArmKinematics& arm = RightArm();
  double V = 0;
  for (int b : ArmBodies(m)) {
    const int a = RigidAnchor(arm, m, b);
    const Pose X_Ab = m.BodyPoseAtRef(a).inverse() * m.BodyPoseAtRef(b);
    const Vec3 p = arm.FramePose(q, m.body(a).name) * (X_Ab * m.body(b).inertial.p_BCm);
    V -= m.body(b).inertial.mass_kg * kG.dot(p);
  }
  return V;
}

TEST(ArmDynamicsTest, PotentialEnergyMatchesBodies) {
  Rng rng(3);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = RandomQ(RightArm(), rng);
    EXPECT_NEAR(RightArm().PotentialEnergy(q, kG), IndependentPotential(q), 1e-10);
  }
}

TEST(ArmDynamicsTest, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const ArmKinematics& arm = RightArm();
  Rng rng(5);
  for (double payload : {0.0, 0.8}) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = RandomQ(arm, rng);
      const Eigen::VectorXd G = arm.GravityTorques(q, kG, payload);
      const double h = 1e-6;
      for (int i = 0; i < 7; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const double dV =
            (arm.PotentialEnergy(qp, kG, payload) - arm.PotentialEnergy(qm, kG, payload)) / (2 * h);
        EXPECT_NEAR(G[i], dV, 1e-6) << "joint " << i << " payload " << payload;
      }
    }
  }
}

TEST(ArmDynamicsTest, PayloadActsThroughTheTipJacobian) {
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7);
  q << 0.2, -0.4, 0.3, 1.0, -0.2, 0.6, 0.1;
  const double m = 1.5;
  const Eigen::VectorXd dG = arm.GravityTorques(q, kG, m) - arm.GravityTorques(q, kG, 0);
  const Eigen::VectorXd expect = -arm.Jacobian(q).topRows<3>().transpose() * (m * kG);
  EXPECT_LT((dG - expect).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ArmDynamicsTest, InverseDynamicsAtRestIsGravity) {
  const ArmKinematics& arm = RightArm();
  Rng rng(8);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(7);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = RandomQ(arm, rng);
    EXPECT_LT((arm.InverseDynamics(q, z, z, kG, 0.3) - arm.GravityTorques(q, kG, 0.3))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
  }
}

TEST(ArmDynamicsTest, MassMatrixMatchesSumOverBodiesPlusArmature) {
  const RobotModel& m = Baxter();
  const ArmKinematics& arm = RightArm();
  Rng rng(9);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = RandomQ(arm, rng);
    Eigen::MatrixXd M_ref = arm.armature().asDiagonal();
    for (int b : ArmBodies(m)) {
      const Inertial& in = m.body(b).inertial;
      const int a = RigidAnchor(arm, m, b);
      const Pose X_Ba = arm.FramePose(q, m.body(a).name);
      const Pose X_Bb = X_Ba * m.BodyPoseAtRef(a).inverse() * m.BodyPoseAtRef(b);
      const Jacobian6X Ja = arm.FrameJacobian(q, m.body(a).name);
      const Vec3 p = X_Bb * in.p_BCm;
      const Eigen::MatrixXd Jv =
          Ja.topRows<3>() - Skew(p - X_Ba.translation()) * Ja.bottomRows<3>();
      const Eigen::MatrixXd Jw = Ja.bottomRows<3>();
      const Mat3 I = X_Bb.linear() * in.I_BCm_B * X_Bb.linear().transpose();
      M_ref += in.mass_kg * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
    }
    const Eigen::MatrixXd M = arm.MassMatrix(q);
    EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  }
}

/// Joint accelerations of the free (unactuated, undamped) arm.
Eigen::VectorXd FreeAcceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const ArmKinematics& arm = RightArm();
  const Eigen::VectorXd bias = arm.InverseDynamics(q, qd, Eigen::VectorXd::Zero(7), kG);
  return arm.MassMatrix(q).llt().solve(-bias);
}

TEST(ArmDynamicsTest, FreeMotionConservesEnergy) {
  // RK4 on M qdd + C qd + G = 0: total energy stays constant only if the
  // Coriolis/centrifugal terms of the RNEA are right.
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7), qd(7);
  q << 0.1, -0.3, 0.5, 1.2, -0.4, 0.7, 0.2;
  qd << 0.5, -0.8, 1.0, 0.6, -1.2, 0.9, 1.5;
  auto energy = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    return 0.5 * v.dot(arm.MassMatrix(x) * v) + arm.PotentialEnergy(x, kG);
  };
  const double E0 = energy(q, qd);
  const double dt = 5e-4;
  double max_drift = 0;
  for (int step = 0; step < 1000; ++step) {
    const Eigen::VectorXd k1q = qd, k1v = FreeAcceleration(q, qd);
    const Eigen::VectorXd k2q = qd + 0.5 * dt * k1v,
                          k2v = FreeAcceleration(q + 0.5 * dt * k1q, k2q);
    const Eigen::VectorXd k3q = qd + 0.5 * dt * k2v,
                          k3v = FreeAcceleration(q + 0.5 * dt * k2q, k3q);
    const Eigen::VectorXd k4q = qd + dt * k3v, k4v = FreeAcceleration(q + dt * k3q, k4q);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    max_drift = std::max(max_drift, std::fabs(energy(q, qd) - E0));
  }
  EXPECT_GT(qd.norm(), 0.1);  // it did move
  EXPECT_LT(max_drift, 1e-5 * std::max(1.0, std::fabs(E0))) << "E0 = " << E0;
}

TEST(ArmDynamicsTest, InverseDynamicsIsLinearInAcceleration) {
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7), qd(7), qdd(7);
  q << -0.3, 0.2, -0.5, 0.9, 0.4, -0.2, 1.0;
  qd << 0.3, 0.1, -0.4, 0.2, 0.5, -0.6, 0.7;
  qdd << 1.0, -2.0, 0.5, 0.3, -1.5, 2.0, -0.7;
  const Eigen::VectorXd tau = arm.InverseDynamics(q, qd, qdd, kG, 0.2);
  const Eigen::VectorXd bias = arm.InverseDynamics(q, qd, Eigen::VectorXd::Zero(7), kG, 0.2);
  EXPECT_LT((tau - bias - arm.MassMatrix(q, 0.2) * qdd).cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace autograsp::robot
