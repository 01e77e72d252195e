// Example 1: a robot package's kinematics. Loads models/robots/panda_like (or
// the package folder given as the first argument), draws a random
// configuration, takes its tool pose by forward kinematics and solves inverse
// kinematics for that pose from the package's home configuration. Prints the
// pose error of the solution; exits 1 if IK fails or misses the pose.
//   01_robot_ik [PACKAGE_DIR] [SEED]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/rng.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace ag = autograsp;

int main(int argc, char** argv) {
  const std::string dir =
      argc > 1 && argv[1][0] != '\0' ? argv[1] : ag::DataRoot() + "/models/robots/panda_like";
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;

  ag::Result<ag::robot::RobotPackage> package = ag::robot::LoadRobotPackage(dir);
  if (!package.ok()) {
    std::fprintf(stderr, "01_robot_ik: %s\n", package.status().ToString().c_str());
    return 1;
  }
  const ag::robot::RobotDescription& d = package->description;
  const ag::robot::ChainDescription& chain = d.manipulator_chain();
  ag::Result<ag::robot::ArmKinematics> arm =
      ag::robot::ArmKinematics::Create(package->model, chain.base, d.tool_frame);
  if (!arm.ok()) {
    std::fprintf(stderr, "01_robot_ik: %s\n", arm.status().ToString().c_str());
    return 1;
  }

  ag::Rng rng(seed);
  const Eigen::VectorXd q_drawn = ag::robot::RandomConfiguration(*arm, &rng);
  const ag::Pose X_target = arm->ForwardKinematics(q_drawn);
  ag::robot::IkOptions options;
  options.seed = seed;
  ag::Result<ag::robot::IkSolution> ik = ag::robot::SolveIk(*arm, X_target, chain.home_q, options);
  if (!ik.ok()) {
    std::fprintf(stderr, "01_robot_ik: %s\n", ik.status().ToString().c_str());
    return 1;
  }
  // The solution's pose, checked here rather than taken from the solver.
  const ag::Pose X_solved = arm->ForwardKinematics(ik->q);
  const double position_error_m = (X_solved.translation() - X_target.translation()).norm();
  const double rotation_error_rad = ag::RotationAngle(X_solved.linear(), X_target.linear());

  std::printf("robot %s: chain %s (%d joints) from %s to %s\n", d.name.c_str(), chain.name.c_str(),
              arm->num_joints(), chain.base.c_str(), d.tool_frame.c_str());
  std::printf("target (FK of a random configuration, seed %llu): p = (%.3f, %.3f, %.3f) m\n",
              static_cast<unsigned long long>(seed), X_target.translation().x(),
              X_target.translation().y(), X_target.translation().z());
  std::printf(
      "IK (%s, %d iterations, %d restarts): position error %.2e m, rotation error %.2e rad\n",
      ag::robot::IkSolverName(ik->solver), ik->iterations, ik->restarts_used, position_error_m,
      rotation_error_rad);
  const bool ok = position_error_m <= 10 * options.position_tolerance_m &&
                  rotation_error_rad <= 10 * options.rotation_tolerance_rad &&
                  arm->WithinLimits(ik->q, 1e-9);
  std::printf("%s\n", ok ? "ok" : "FAILED: the solution misses the target or leaves the limits");
  return ok ? 0 : 1;
}
