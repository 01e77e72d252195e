#pragma once
/// The panda_like package's model and manipulator chain, loaded once, and
/// random configurations and scenes for the collision tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autograsp/collision/shapes.h"
#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::collision::testing {

inline const robot::RobotModel& PandaModel() {
  static const robot::RobotModel m = [] {
    auto r = robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                         "/models/robots/panda_like/model.xml");
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return *r;
  }();
  return m;
}

inline const robot::ArmKinematics& PandaArm() {
  static const robot::ArmKinematics a = [] {
    auto r = robot::ArmKinematics::Create(PandaModel(), "base", "tcp");
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return *r;
  }();
  return a;
}

/// A configuration drawn uniformly within the joint limits.
inline Eigen::VectorXd RandomQ(const robot::ArmKinematics& arm, Rng* rng) {
  Eigen::VectorXd q(arm.num_joints());
  for (int j = 0; j < q.size(); ++j)
    q[j] = rng->Uniform(arm.lower_limits()[j], arm.upper_limits()[j]);
  return q;
}

/// A random rotation (uniform quaternion).
inline Mat3 RandomRotation(Rng* rng) {
  Quat q(rng->Normal(), rng->Normal(), rng->Normal(), rng->Normal());
  return q.normalized().toRotationMatrix();
}

/// `count` primitives of every kind at random poses in the arm's reach
/// (|x|, |y| <= 0.8 m, 0 <= z <= 1.1 m in B), sizes 2-25 cm.
inline std::vector<Obstacle> RandomObstacles(int count, Rng* rng) {
  std::vector<Obstacle> out;
  for (int i = 0; i < count; ++i) {
    const Pose X =
        MakePose(RandomRotation(rng),
                 Vec3(rng->Uniform(-0.8, 0.8), rng->Uniform(-0.8, 0.8), rng->Uniform(0.0, 1.1)));
    const std::string name = "o" + std::to_string(i);
    switch (i % 4) {
      case 0:
        out.push_back(MakeBox(
            name, X,
            Vec3(rng->Uniform(0.02, 0.25), rng->Uniform(0.02, 0.25), rng->Uniform(0.02, 0.25))));
        break;
      case 1:
        out.push_back(MakeCylinder(name, X, rng->Uniform(0.02, 0.25), rng->Uniform(0.01, 0.12)));
        break;
      case 2:
        out.push_back(MakeSphere(name, X.translation(), rng->Uniform(0.01, 0.12)));
        break;
      default:
        out.push_back(MakeCapsule(name, X, rng->Uniform(0.0, 0.25), rng->Uniform(0.01, 0.1)));
        break;
    }
  }
  return out;
}

}  // namespace autograsp::collision::testing
