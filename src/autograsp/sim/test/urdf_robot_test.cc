// Tests of a robot package given only as URDF in the sim: the stack's RobotModel
// (robot/urdf_parser.cc) against MuJoCo's own compile of the same file (body
// poses at several configurations, masses, inertias, limits), the MJCF the sim
// makes of it (named pads, transmission motors), and a SimWorld built from a
// scene that includes it, held still by gravity torques from the stack's model.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/sim/urdf_model_internal.h"
#include "sim_test_util.h"

namespace autograsp::sim {
namespace {

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kPackage = kSourceDir + "/models/robots/test_urdf_arm";
const std::string kScene = kSourceDir + "/src/autograsp/sim/test/data/urdf_arm_scene.json";

const robot::RobotModel& Model() {
  static const robot::RobotModel model = [] {
    Result<robot::RobotModel> m = robot::RobotModel::LoadUrdf(kPackage + "/model.urdf");
    if (!m.ok()) throw std::runtime_error(m.status().ToString());
    return std::move(m).value();
  }();
  return model;
}

/// World pose of every body of the reader's model at joint positions `q`
/// (one per model joint), by walking the tree.
std::vector<Pose> TreePoses(const robot::RobotModel& m, const Eigen::VectorXd& q) {
  std::vector<Pose> X(m.num_bodies(), Pose::Identity());
  for (int b = 1; b < m.num_bodies(); ++b) {
    Pose X_PB = m.body(b).X_PB;
    for (int j : m.body(b).joints) {
      const robot::Joint& jt = m.joint(j);
      const double dq = q[j] - jt.ref;
      Pose motion = Pose::Identity();
      if (jt.type == robot::JointType::kHinge) {
        motion = Translation(jt.pos_B) *
                 MakePose(Eigen::AngleAxisd(dq, jt.axis_B).toRotationMatrix(), Vec3::Zero()) *
                 Translation(-jt.pos_B);
      } else {
        motion = Translation(dq * jt.axis_B);
      }
      X_PB = X_PB * motion;
    }
    X[b] = X[m.body(b).parent] * X_PB;
  }
  return X;
}

Pose MjBodyPose(const mjData* d, int b) {
  const Mat3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  return MakePose(R, Vec3(d->xpos + 3 * b));
}

TEST(UrdfRobot, ReaderMatchesMujocosCompileOfTheSameFile) {
  const robot::RobotModel& ours = Model();
  char error[1000] = "";
  mjModel* m = mj_loadXML(ours.source_path().c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  ASSERT_EQ(m->nbody, ours.num_bodies());
  ASSERT_EQ(m->njnt, ours.num_joints());
  Rng rng(77);
  double worst_p = 0, worst_R = 0;
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd q(ours.num_joints());
    for (int j = 0; j < ours.num_joints(); ++j) {
      const robot::Joint& jt = ours.joint(j);
      q[j] = jt.limited ? rng.Uniform(jt.lower, jt.upper) : rng.Uniform(-3, 3);
      const int mj = mj_name2id(m, mjOBJ_JOINT, jt.name.c_str());
      ASSERT_GE(mj, 0) << jt.name;
      d->qpos[m->jnt_qposadr[mj]] = q[j];
    }
    mj_kinematics(m, d);
    const std::vector<Pose> X = TreePoses(ours, q);
    for (int b = 1; b < ours.num_bodies(); ++b) {
      const int mb = mj_name2id(m, mjOBJ_BODY, ours.body(b).name.c_str());
      ASSERT_GE(mb, 0) << ours.body(b).name;
      const Pose X_mj = MjBodyPose(d, mb);
      worst_p = std::max(worst_p, (X_mj.translation() - X[b].translation()).norm());
      worst_R = std::max(worst_R, (X_mj.linear() - X[b].linear()).norm());
    }
  }
  EXPECT_LT(worst_p, 1e-9) << "m";
  EXPECT_LT(worst_R, 1e-9);

  for (int b = 1; b < ours.num_bodies(); ++b) {
    const robot::Body& body = ours.body(b);
    const int mb = mj_name2id(m, mjOBJ_BODY, body.name.c_str());
    EXPECT_NEAR(m->body_mass[mb], body.inertial.mass_kg, 1e-12) << body.name;
    if (!body.inertial.specified) continue;
    EXPECT_LT((Vec3(m->body_ipos + 3 * mb) - body.inertial.p_BCm).norm(), 1e-9) << body.name;
    // MuJoCo keeps principal moments and the principal frame's quaternion.
    const Mat3 R = QuatFromWxyz({m->body_iquat[4 * mb], m->body_iquat[4 * mb + 1],
                                 m->body_iquat[4 * mb + 2], m->body_iquat[4 * mb + 3]})
                       .toRotationMatrix();
    const Mat3 I_mj = R * Vec3(m->body_inertia + 3 * mb).asDiagonal() * R.transpose();
    EXPECT_LT((I_mj - body.inertial.I_BCm_B).norm(), 1e-9) << body.name;
  }
  for (int j = 0; j < ours.num_joints(); ++j) {
    const robot::Joint& jt = ours.joint(j);
    const int mj = mj_name2id(m, mjOBJ_JOINT, jt.name.c_str());
    EXPECT_EQ(m->jnt_limited[mj] != 0, jt.limited) << jt.name;
    if (jt.limited) {
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * mj], jt.lower);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * mj + 1], jt.upper);
    }
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[mj]], jt.damping) << jt.name;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(UrdfRobot, TheSimsMjcfHasTheNamedPadsAndTheTransmissionMotors) {
  Result<std::string> mjcf = internal::UrdfToMjcf(Model());
  ASSERT_TRUE(mjcf.ok()) << mjcf.status().ToString();
  // Compile it alone: a <mujoco> model with the robot's bodies, geoms and motors.
  std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  ASSERT_EQ(mj_makeEmptyFileVFS(vfs.get(), "robot.xml", static_cast<int>(mjcf->size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.xml")], mjcf->data(), mjcf->size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("robot.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  ASSERT_NE(m, nullptr) << error << "\n" << *mjcf;
  EXPECT_EQ(m->nbody, Model().num_bodies());
  EXPECT_EQ(m->ngeom, Model().num_geoms());
  for (int g = 0; g < Model().num_geoms(); ++g) {
    const robot::Geom& ours = Model().geom(g);
    const int id = mj_name2id(m, mjOBJ_GEOM, ours.name.c_str());
    ASSERT_GE(id, 0) << ours.name;
    EXPECT_EQ(m->geom_bodyid[id], mj_name2id(m, mjOBJ_BODY, Model().body(ours.body).name.c_str()));
    if (ours.type == robot::GeomType::kBox) {
      EXPECT_TRUE((Vec3(m->geom_size + 3 * id) * 2).isApprox(ours.box_size_m)) << ours.name;
    }
  }
  ASSERT_EQ(m->nu, Model().num_actuators());
  for (int a = 0; a < Model().num_actuators(); ++a) {
    const robot::Actuator& ours = Model().actuator(a);
    const int id = mj_name2id(m, mjOBJ_ACTUATOR, ours.name.c_str());
    ASSERT_GE(id, 0) << ours.name;
    EXPECT_EQ(m->actuator_trnid[2 * id],
              mj_name2id(m, mjOBJ_JOINT, Model().joint(ours.joint).name.c_str()));
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * id], ours.gear);
    EXPECT_TRUE(m->actuator_ctrllimited[id]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * id + 1], Model().joint(ours.joint).effort_limit);
    EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN * id], 1) << "a <motor>";
  }
  mj_deleteModel(m);
}

TEST(UrdfRobot, SimWorldRunsTheUrdfPackage) {
  SimOptions options;
  options.scene_path = kScene;
  options.seed = 3;
  options.instance_errors.enabled = false;
  Result<std::unique_ptr<SimWorld>> created = SimWorld::Create(options);
  ASSERT_TRUE(created.ok()) << created.status().ToString();
  SimWorld& world = **created;

  Result<robot::RobotPackage> package = robot::LoadRobotPackage(kPackage);
  ASSERT_TRUE(package.ok());
  const robot::ChainDescription& chain = package->description.manipulator_chain();
  const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(package->model, chain.base, package->description.tool_frame)
          .value();
  ASSERT_EQ(world.manipulator_arm().num_joints(), 6);
  EXPECT_EQ(world.devices().cameras, std::vector<std::string>{"overview"});

  // At start: the chain at home_q, the hand open at 2 x home_opening_m, and the tool
  // frame where the stack's kinematics put it.
  const robot::ArmState s0 = world.manipulator_arm().Read();
  EXPECT_LT((s0.q - chain.home_q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(world.manipulator_hand().Read().jaw.width_m, 0.06, 1e-9);
  const GroundTruth t0 = world.ReadGroundTruth();
  EXPECT_TRUE(t0.X_WB.isApprox(Translation(Vec3(0.25, -0.22, 0.72)), 1e-12));
  const Pose X_WG = t0.X_WB * arm.ForwardKinematics(s0.q);
  EXPECT_LT((X_WG.translation() - t0.X_WG.translation()).norm(), 1e-6);
  EXPECT_LT((X_WG.linear() - t0.X_WG.linear()).norm(), 1e-6);

  // Gravity torques from the stack's own model (the URDF's inertials as the reader
  // saw them) hold the arm where it is: a wrong mass or centre would make it drift.
  // The fingers are pushed open against their limits, symmetric about the hand as
  // at their ref, so that they neither slide nor shift the hand's centre of mass.
  const int steps = static_cast<int>(std::lround(0.5 / world.control_period_s()));
  for (int k = 0; k < steps; ++k) {
    const robot::ArmState s = world.manipulator_arm().Read();
    world.manipulator_arm().Command(robot::ControlMode::kTorque, arm.GravityTorques(s.q));
    world.manipulator_hand().CommandActuators(robot::ControlMode::kForce, Eigen::Vector2d::Constant(-5));
    ASSERT_TRUE(world.Advance().ok());
  }
  const robot::ArmState s1 = world.manipulator_arm().Read();
  EXPECT_LT((s1.q - chain.home_q).cwiseAbs().maxCoeff(), 0.002) << s1.q.transpose();

  // Without them it falls.
  for (int k = 0; k < steps; ++k) {
    world.manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Zero(6));
    ASSERT_TRUE(world.Advance().ok());
  }
  EXPECT_GT((world.manipulator_arm().Read().q - chain.home_q).cwiseAbs().maxCoeff(), 0.1);
}

TEST(UrdfRobot, ASceneThatDoesNotIncludeTheUrdfSaysSo) {
  // pick_place.xml includes baxter_like's MJCF, not this package's URDF.
  const testing::TempDir scratch;
  const std::filesystem::path& dir = scratch.path();
  nlohmann::json j = nlohmann::json::parse(std::ifstream(kScene));
  j["mjcf"] = kSourceDir + "/models/scenes/pick_place.xml";
  j["robot"] = kPackage;
  j.erase("world_cameras");
  const std::string scene = (dir / "scene.json").string();
  std::ofstream(scene) << j.dump(2);
  SimOptions options;
  options.scene_path = scene;
  Result<std::unique_ptr<SimWorld>> w = SimWorld::Create(options);
  ASSERT_FALSE(w.ok());
  const std::string& msg = w.status().message();
  EXPECT_NE(msg.find("has no body named 'base_link'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("include the package's model"), std::string::npos) << msg;
}

}  // namespace
}  // namespace autograsp::sim
