#pragma once
/// A test plant: the arm's own rigid-body dynamics (mass matrix with armature,
/// RNEA bias, joint damping) integrated with semi-implicit Euler, torques held
/// over each control period (zero-order hold), as a simulator applies them.
#include <Eigen/Cholesky>

#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::control::testing {

class ArmPlant {
 public:
  ArmPlant(const robot::ArmKinematics& arm, const Eigen::VectorXd& q0, double payload_kg = 0)
      : arm_(&arm), q_(q0), qd_(Eigen::VectorXd::Zero(q0.size())), payload_kg_(payload_kg) {}

  /// Applies `tau` (N m) for `period_s`, integrating with `substeps` Euler steps.
  void Advance(const Eigen::VectorXd& tau, double period_s, int substeps = 1) {
    const double h = period_s / substeps;
    for (int s = 0; s < substeps; ++s) {
      const Eigen::VectorXd bias = arm_->InverseDynamics(q_, qd_, Eigen::VectorXd::Zero(q_.size()),
                                                         Vec3(0, 0, -9.81), payload_kg_);
      const Eigen::VectorXd qdd = arm_->MassMatrix(q_, payload_kg_)
                                      .llt()
                                      .solve(tau - bias - arm_->damping().cwiseProduct(qd_));
      qd_ += h * qdd;
      q_ += h * qd_;
    }
    t_ += period_s;
  }

  robot::ArmState State() const {
    robot::ArmState s;
    s.stamp_s = t_;
    s.q = q_;
    s.qd = qd_;
    return s;
  }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }

 private:
  const robot::ArmKinematics* arm_;
  Eigen::VectorXd q_, qd_;
  double payload_kg_;
  double t_ = 0;
};

}  // namespace autograsp::control::testing
