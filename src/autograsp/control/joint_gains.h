#pragma once
/// Default joint PD gains designed from the arm's own mass matrix: each joint
/// gets a target bandwidth at its mean effective inertia, with the derivative
/// gain capped for stability of explicit discrete control at the control period
/// (at the joint's smallest inertia) and the stiffness capped so the joint stays
/// well damped at its largest inertia.
#include <Eigen/Core>
#include <cstdint>

#include "autograsp/common/status.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::control {

/// Design parameters of DesignJointGains.
struct JointGainDesign {
  double control_period_s = 0.002;  ///< period of the discrete controller, s, > 0
  double bandwidth_radps = 25;      ///< target closed-loop natural frequency, rad/s, > 0
  double damping_ratio = 1.0;       ///< target damping ratio at the mean inertia, > 0
  double min_damping_ratio = 0.7;   ///< smallest damping ratio allowed at the largest inertia, > 0
  double max_kd_period_over_inertia =
      0.5;            ///< cap on kd * period / M_ii,min (explicit stability), (0, 2)
  int samples = 256;  ///< configurations sampled within the limits, > 0
  uint64_t seed = 1;  ///< seed of the configuration sampler
  /// InvalidInput naming the first bad field.
  Status Check() const;
};

/// Per-joint PD gains.
struct JointGains {
  Eigen::VectorXd kp;  ///< N m/rad (hinge) or N/m (slide)
  Eigen::VectorXd kd;  ///< N m s/rad (hinge) or N s/m (slide)
  Eigen::VectorXd inertia_min, inertia_mean,
      inertia_max;  ///< sampled M_ii (armature included), kg m^2
};

/// Gains for `arm` from its sampled joint-space inertia. Bad design → InvalidInput.
Result<JointGains> DesignJointGains(const robot::ArmKinematics& arm,
                                    const JointGainDesign& design = {});

}  // namespace autograsp::control
