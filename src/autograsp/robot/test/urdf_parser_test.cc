// Tests of the URDF reader: the shipped URDF package test_urdf_arm against an
// independent product of its joint origins, its inertials and actuators, the
// package loading through LoadRobotPackage, and malformed URDFs each rejected
// with a message naming file, line, element and problem.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"
#include "autograsp/robot/robot_package.h"
#include "robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::ScopedTempDir;
using testing::WriteFile;

const std::string kPackage = std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/test_urdf_arm";
const std::string kUrdf = kPackage + "/model.urdf";

const RobotModel& Arm() {
  static const RobotModel model = [] {
    Result<RobotModel> m = RobotModel::LoadUrdf(kUrdf);
    if (!m.ok()) throw std::runtime_error(m.status().ToString());
    return std::move(m).value();
  }();
  return model;
}

/// URDF <origin xyz rpy>, written out independently of the reader: translation,
/// then yaw about z, pitch about y, roll about x (fixed axes x, y, z in turn).
Pose UrdfOrigin(double x, double y, double z, double roll, double pitch, double yaw) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Pose Turn(const Eigen::Vector3d& axis, double q) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
  return X;
}

/// X_base_link_tcp of test_urdf_arm at q, from the numbers in model.urdf.
Pose HandFk(const Eigen::VectorXd& q) {
  const double h = M_PI / 2;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), x = Eigen::Vector3d::UnitX();
  return UrdfOrigin(0, 0, 0.1, 0, 0, 0) * Turn(z, q[0])            // shoulder_pan
         * UrdfOrigin(0, 0, 0.1, h, 0, 0) * Turn(z, q[1])          // shoulder_lift
         * UrdfOrigin(0, 0.3, 0, 0, 0, 0) * Turn(z, q[2])          // elbow
         * UrdfOrigin(0, 0.25, 0, -h, 0, 0) * Turn(z, q[3])        // wrist_1
         * UrdfOrigin(0, 0, 0.08, 0, 0, 0) * Turn(x, q[4])         // wrist_2
         * UrdfOrigin(0, 0, 0.08, 0, 0, 0) * Turn(z, q[5])         // wrist_3
         * UrdfOrigin(0.002, -0.001, 0.04, 0.02, -0.03, M_PI / 4)  // flange_to_hand
         * UrdfOrigin(0, 0, 0.05, 0, 0, 0);                        // hand_to_tcp
}

TEST(UrdfReader, ReadsTheTestArm) {
  const RobotModel& m = Arm();
  EXPECT_EQ(m.format(), ModelFormat::kUrdf);
  EXPECT_EQ(m.model_name(), "test_urdf_arm");
  // world (the URDF's world link) + 11 links; 8 moving joints; 11 collisions; 8 transmissions.
  EXPECT_EQ(m.num_bodies(), 12);
  EXPECT_EQ(m.num_joints(), 8);
  EXPECT_EQ(m.num_geoms(), 11);
  EXPECT_EQ(m.num_actuators(), 8);
  EXPECT_EQ(m.body(0).name, "world");
  EXPECT_EQ(m.body(1).name, "base_link");
  EXPECT_EQ(m.body(m.body("base_link").parent).name, "world");
  EXPECT_TRUE(
      m.BodyPoseAtRef(m.FindBody("base_link")).isApprox(Translation(Vec3(0.25, -0.22, 0.72))));
  EXPECT_TRUE(m.body("tcp").joints.empty());

  const Joint& lift = m.joint("shoulder_lift");
  EXPECT_EQ(lift.type, JointType::kHinge);
  EXPECT_TRUE(lift.limited);
  EXPECT_DOUBLE_EQ(lift.lower, -2.0);
  EXPECT_DOUBLE_EQ(lift.upper, 2.0);
  EXPECT_DOUBLE_EQ(lift.effort_limit, 40);
  EXPECT_DOUBLE_EQ(lift.velocity_limit, 2.0);
  EXPECT_DOUBLE_EQ(lift.damping, 0.5);
  const Joint& w3 = m.joint("wrist_3");
  EXPECT_FALSE(w3.limited) << "continuous";
  EXPECT_DOUBLE_EQ(w3.effort_limit, 10);
  const Joint& w2 = m.joint("wrist_2");
  EXPECT_TRUE(w2.axis_B.isApprox(Vec3::UnitX()));
  EXPECT_EQ(m.joint("finger_right_joint").type, JointType::kSlide);
  EXPECT_TRUE(m.joint("finger_right_joint").axis_B.isApprox(-Vec3::UnitY()));

  // link2's inertial: origin rpy (pi/2, 0, 0.1), one product of inertia.
  const Inertial& in = m.body("link2").inertial;
  ASSERT_TRUE(in.specified);
  EXPECT_DOUBLE_EQ(in.mass_kg, 1.5);
  EXPECT_TRUE(in.p_BCm.isApprox(Vec3(0.005, 0.15, 0)));
  Eigen::Matrix3d I;
  I << 0.012, 0.0002, 0, 0.0002, 0.012, 0, 0, 0, 0.0012;
  const Eigen::Matrix3d R = UrdfOrigin(0, 0, 0, M_PI / 2, 0, 0.1).linear();
  EXPECT_LT((in.I_BCm_B - R * I * R.transpose()).norm(), 1e-15);
  EXPECT_FALSE(m.body("tcp").inertial.specified);

  // Transmissions: torque motors, ctrlrange = the joint's effort limit.
  const Actuator& motor = m.actuator(m.FindActuator("elbow_motor"));
  EXPECT_EQ(motor.type, "motor");
  EXPECT_EQ(motor.joint, m.FindJoint("elbow"));
  EXPECT_DOUBLE_EQ(motor.gear, 1);
  EXPECT_DOUBLE_EQ(motor.SymmetricEffortLimit(), 30);

  // Collision primitives with names, sizes and poses as written.
  int pad = -1;
  for (int g = 0; g < m.num_geoms(); ++g) {
    if (m.geom(g).name == "finger_left_pad") pad = g;
  }
  ASSERT_GE(pad, 0);
  EXPECT_EQ(m.geom(pad).body, m.FindBody("finger_left"));
  EXPECT_EQ(m.geom(pad).type, GeomType::kBox);
  EXPECT_TRUE(m.geom(pad).box_size_m.isApprox(Vec3(0.02, 0.01, 0.05)));
  EXPECT_TRUE(m.geom(pad).X_BG.isApprox(Translation(Vec3(0, 0.005, 0))));
  const Geom& upper_arm = m.geom(2);  // base_link's, link1's, then link2's two
  EXPECT_EQ(upper_arm.name, "link2_geom");
  EXPECT_EQ(upper_arm.type, GeomType::kCylinder);
  EXPECT_DOUBLE_EQ(upper_arm.radius_m, 0.04);
  EXPECT_DOUBLE_EQ(upper_arm.length_m, 0.2);
  EXPECT_EQ(m.geom(3).name, "elbow_geom");
  EXPECT_EQ(m.geom(3).type, GeomType::kSphere);
  EXPECT_TRUE(m.geom(3).X_BG.isApprox(Translation(Vec3(0, 0.3, 0))));
}

TEST(UrdfReader, ChainEqualsTheProductOfJointOrigins) {
  Result<ArmKinematics> arm = ArmKinematics::Create(Arm(), "base_link", "tcp");
  ASSERT_TRUE(arm.ok()) << arm.status().ToString();
  ASSERT_EQ(arm->num_joints(), 6);
  Rng rng(2024);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = rng.Uniform(-2.5, 2.5);
    const Pose ours = arm->ForwardKinematics(q);
    const Pose hand = HandFk(q);
    worst = std::max(worst, (ours.matrix() - hand.matrix()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(UrdfReader, PackageLoadsThroughTheSamePath) {
  Result<RobotPackage> p = LoadRobotPackage(kPackage);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  EXPECT_EQ(p->model.format(), ModelFormat::kUrdf);
  EXPECT_EQ(p->description.model_path, kUrdf);
  EXPECT_TRUE(CheckAgainstModel(p->description, p->model).ok());
  Result<ArmKinematics> k = ArmKinematics::Create(p->model, p->description.manipulator_chain().base,
                                                  p->description.tool_frame);
  ASSERT_TRUE(k.ok());
  EXPECT_TRUE(k->WithinLimits(p->description.manipulator_chain().home_q));
  EXPECT_DOUBLE_EQ(k->effort_limits()[0], 40);
}

TEST(UrdfReader, PackageNamingAMissingActuatorSaysWhereURDFActuatorsComeFrom) {
  ScopedTempDir dir("urdf_package");
  std::filesystem::copy(kUrdf, dir / "model.urdf");
  nlohmann::json j = nlohmann::json::parse(std::ifstream(kPackage + "/robot.json"));
  j["chains"][0]["actuators"][2] = "elbow_servo";
  WriteFile(dir.path(), "robot.json", j.dump(2));
  Result<RobotPackage> p = LoadRobotPackage(dir.path().string());
  ASSERT_FALSE(p.ok());
  const std::string& msg = p.status().message();
  EXPECT_NE(msg.find("field 'chains[0].actuators[2]': no actuator 'elbow_servo'"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("<transmission>"), std::string::npos) << msg;
}

// ---- malformed URDFs ----------------------------------------------------------

/// A two-link URDF; `joint` is the joint element (starting on line 8) and
/// `extra` goes before </robot>.
std::string TwoLinks(const std::string& joint, const std::string& extra = "") {
  return "<robot name=\"bad\">\n"                                 // 1
         "  <mujoco><compiler fusestatic=\"false\"/></mujoco>\n"  // 2
         "  <link name=\"base\"/>\n"                              // 3
         "  <link name=\"arm\">\n"                                // 4
         "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" "
         "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"  // 5
         "    <collision name=\"arm_geom\"><geometry><sphere "
         "radius=\"0.05\"/></geometry></collision>\n"  // 6
         "  </link>\n" +                               // 7
         joint +
         extra + "</robot>\n";
}

const std::string kGoodJoint =
    "  <joint name=\"j1\" type=\"revolute\">\n"                            // 8
    "    <parent link=\"base\"/><child link=\"arm\"/>\n"                   // 9
    "    <limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"1\"/>\n"  // 10
    "  </joint>\n";                                                        // 11

void ExpectError(const std::string& xml, const std::string& where, const std::string& what) {
  Result<RobotModel> r = RobotModel::ParseUrdfString(xml, "bad.urdf");
  ASSERT_FALSE(r.ok()) << "accepted:\n" << xml;
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  const std::string& msg = r.status().message();
  EXPECT_EQ(msg.rfind("bad.urdf:", 0), 0u) << msg;
  EXPECT_NE(msg.find(where), std::string::npos) << "expected '" << where << "' in: " << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
}

TEST(UrdfReader, TheTemplateIsValid) {
  Result<RobotModel> r = RobotModel::ParseUrdfString(TwoLinks(kGoodJoint), "good.urdf");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->num_joints(), 1);
  EXPECT_EQ(r->body(1).name, "base");
  EXPECT_EQ(r->body(2).parent, 1);
}

TEST(UrdfReader, MissingParentLinkIsNamed) {
  std::string joint = kGoodJoint;
  joint.replace(joint.find("link=\"base\""), 11, "link=\"bsae\"");
  ExpectError(TwoLinks(joint), "bad.urdf:8: <joint name=\"j1\">", "no link named 'bsae'");
  ExpectError(
      TwoLinks("  <joint name=\"j1\" type=\"fixed\">\n    <child link=\"arm\"/>\n  </joint>\n"),
      "bad.urdf:8: <joint name=\"j1\">", "missing <parent>");
}

TEST(UrdfReader, UnknownJointTypeIsNamed) {
  std::string joint = kGoodJoint;
  joint.replace(joint.find("revolute"), 8, "hinge");
  ExpectError(TwoLinks(joint), "bad.urdf:8: <joint name=\"j1\">", "unknown joint type 'hinge'");
}

TEST(UrdfReader, BadLimitsAreNamed) {
  auto with_limit = [](const std::string& limit) {
    std::string joint = kGoodJoint;
    const size_t b = joint.find("<limit");
    joint.replace(b, joint.find("/>", b) + 2 - b, limit);
    return TwoLinks(joint);
  };
  ExpectError(with_limit("<limit lower=\"1\" upper=\"-1\" effort=\"5\" velocity=\"1\"/>"),
              "bad.urdf:10: <limit>", "'lower' (1) must be below 'upper' (-1)");
  ExpectError(with_limit("<limit lower=\"-1\" upper=\"1\" velocity=\"1\"/>"),
              "bad.urdf:10: <limit>", "missing attribute 'effort'");
  ExpectError(with_limit("<limit lower=\"-1\" upper=\"1\" effort=\"-5\" velocity=\"1\"/>"),
              "bad.urdf:10: <limit>", "attribute 'effort' must be >= 0");
  ExpectError(with_limit("<limit lower=\"-1\" upper=\"one\" effort=\"5\" velocity=\"1\"/>"),
              "bad.urdf:10: <limit>", "attribute 'upper' must be numbers, got 'one'");
  std::string no_limit = kGoodJoint;
  no_limit.erase(no_limit.find("    <limit"),
                 no_limit.find("\n", no_limit.find("<limit")) + 1 - no_limit.find("    <limit"));
  ExpectError(TwoLinks(no_limit), "bad.urdf:8: <joint name=\"j1\">", "missing <limit>");
}

TEST(UrdfReader, UnsupportedContentIsNamed) {
  // A mesh collision.
  std::string xml = TwoLinks(kGoodJoint);
  xml.replace(xml.find("<sphere radius=\"0.05\"/>"), 23, "<mesh filename=\"arm.stl\"/>");
  ExpectError(xml, "bad.urdf:6: <mesh>", "mesh geometry is not supported");
  // Static links without fusestatic="false".
  xml = TwoLinks(kGoodJoint);
  xml.replace(xml.find("fusestatic=\"false\""), 18, "");
  ExpectError(xml, "bad.urdf:2: <compiler>", "fusestatic=\"false\"");
  // Geometry without an inertial: MuJoCo would weigh it, the stack would not.
  xml = TwoLinks(kGoodJoint);
  xml.erase(xml.find("    <inertial>"),
            xml.find("</inertial>\n") + 12 - xml.find("    <inertial>"));
  ExpectError(xml, "bad.urdf:4: <link name=\"arm\">", "no <inertial>");
  // A position transmission, an unknown transmission joint.
  const std::string position =
      "  <transmission name=\"t1\"><type>transmission_interface/SimpleTransmission</type>\n"
      "    <joint name=\"j1\"><hardwareInterface>hardware_interface/PositionJointInterface"
      "</hardwareInterface></joint>\n"
      "    <actuator name=\"m1\"/></transmission>\n";
  ExpectError(TwoLinks(kGoodJoint, position), "bad.urdf:13: <joint name=\"j1\">",
              "only EffortJointInterface");
  std::string unknown = position;
  unknown.replace(unknown.find("Position"), 8, "Effort");
  unknown.replace(unknown.find("name=\"j1\""), 9, "name=\"j2\"");
  ExpectError(TwoLinks(kGoodJoint, unknown), "bad.urdf:13: <joint name=\"j2\">",
              "no moving joint named 'j2'");
  // Two collisions of one name (the sim's geoms carry them).
  xml = TwoLinks(kGoodJoint);
  xml.replace(xml.find("</collision>\n"), 13,
              "</collision><collision name=\"arm_geom\"><geometry><box size=\"1 1 1\"/>"
              "</geometry></collision>\n");
  ExpectError(xml, "bad.urdf:6: <collision name=\"arm_geom\">", "duplicate collision name");
  // Two roots; a bad inertia.
  ExpectError(TwoLinks(""), "bad.urdf:1: <robot name=\"bad\">",
              "more than one root link (base, arm)");
  xml = TwoLinks(kGoodJoint);
  xml.replace(xml.find("izz=\"0.01\""), 10, "izz=\"0.05\"");
  ExpectError(xml, "bad.urdf:5: <inertia>", "triangle inequality");
}

TEST(UrdfReader, MissingFileIsNotFound) {
  Result<RobotModel> r = RobotModel::Load(kPackage + "/nothing.urdf");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("URDF file"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace autograsp::robot
