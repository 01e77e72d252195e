// Robot packages: the shipped ones load and agree with their models; every
// kind of description error is refused with a message naming file and field.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using nlohmann::json;
using testing::ScopedTempDir;

const std::string kRobots = std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots";
const std::string kBaxter = kRobots + "/baxter_like";

json BaxterJson() {
  std::ifstream in(kBaxter + "/robot.json");
  return json::parse(in);
}

/// Writes `j` as a package in a fresh folder (its model: the real Baxter-like
/// model by absolute path) and loads it.
Result<RobotPackage> LoadEdited(const std::string& test, const std::function<void(json&)>& edit) {
  ScopedTempDir dir(test);
  json j = BaxterJson();
  j["model"] = kBaxter + "/model.xml";
  edit(j);
  testing::WriteFile(dir.path(), "robot.json", j.dump(2));
  return LoadRobotPackage(dir.path().string());
}

/// Expects kInvalidInput whose message names robot.json, `field` and `problem`.
void ExpectError(const Result<RobotPackage>& r, const std::string& field, const std::string& problem) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput) << r.status().ToString();
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("robot.json"), std::string::npos) << m;
  EXPECT_NE(m.find("field '" + field + "'"), std::string::npos) << m;
  EXPECT_NE(m.find(problem), std::string::npos) << m;
}

TEST(RobotPackage, BaxterLikeLoadsAndItsChainsMatchTheModel) {
  Result<RobotPackage> p = LoadRobotPackage(kBaxter);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  const RobotDescription& d = p->description;
  EXPECT_EQ(d.name, "baxter_like");
  ASSERT_EQ(d.chains.size(), 2u);
  const ChainDescription& arm = d.manipulator_chain();
  EXPECT_EQ(arm.control, ControlMode::kTorque);
  EXPECT_EQ(d.chain("left_arm").control, ControlMode::kPosition);
  // The chain's joints are the kinematic chain base -> tool frame of the model.
  Result<ArmKinematics> k = ArmKinematics::Create(p->model, arm.base, d.tool_frame);
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->joint_names(), arm.joints);
  EXPECT_TRUE(k->WithinLimits(arm.home_q));
  EXPECT_EQ(d.manipulator_hand().kind, HandKind::kParallelJaw);
  Result<CameraDescription> ref = d.CameraForRole("stereo_reference");
  ASSERT_TRUE(ref.ok());
  EXPECT_TRUE(k->HasFrame(ref->optical_frame));
  Result<CameraDescription> none = d.CameraForRole("depth");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("stereo_reference"), std::string::npos)
      << "lists the roles it has: " << none.status().message();
}

TEST(RobotPackage, FindsTheShippedPackages) {
  Result<std::vector<std::string>> found = FindRobotPackages(kRobots);
  ASSERT_TRUE(found.ok());
  ASSERT_FALSE(found->empty());
  for (const std::string& dir : *found) {
    Result<RobotPackage> p = LoadRobotPackage(dir);
    EXPECT_TRUE(p.ok()) << dir << ": " << p.status().ToString();
  }
  EXPECT_FALSE(FindRobotPackages(kRobots + "/no_such_folder").ok());
}

TEST(RobotPackage, MissingFilesAreNotFound) {
  EXPECT_EQ(LoadRobotPackage(kRobots + "/no_such_robot").status().code(), StatusCode::kNotFound);
  Result<RobotPackage> r = LoadEdited("missing_model", [](json& j) { j["model"] = "nothing.xml"; });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("field 'model'"), std::string::npos) << r.status().message();
}

TEST(RobotPackage, MissingChainIsNamed) {
  ExpectError(LoadEdited("missing_chain", [](json& j) { j["manipulator"]["chain"] = "arm"; }),
              "manipulator.chain", "no chain named 'arm' (chains: right_arm, left_arm)");
  ExpectError(LoadEdited("no_chains", [](json& j) { j["chains"] = json::array(); }), "chains",
              "at least one chain");
  ExpectError(LoadEdited("chain_without_joints", [](json& j) { j["chains"][0].erase("joints"); }),
              "chains[0].joints", "missing");
}

TEST(RobotPackage, UnknownJointIsNamed) {
  ExpectError(LoadEdited("unknown_joint", [](json& j) { j["chains"][0]["joints"][3] = "r_e9"; }),
              "chains[0].joints[3]", "no joint 'r_e9'");
  // Joints that exist but are not the chain from base to tip, in order.
  ExpectError(LoadEdited("swapped_joints",
                         [](json& j) { std::swap(j["chains"][0]["joints"][0], j["chains"][0]["joints"][1]); }),
              "chains[0].joints", "the model's chain base -> r_grip has the joints");
  ExpectError(LoadEdited("unknown_actuator",
                         [](json& j) { j["chains"][1]["actuators"][0] = "l_s0_motor"; }),
              "chains[1].actuators[0]", "no actuator 'l_s0_motor'");
  ExpectError(LoadEdited("wrong_actuator",
                         [](json& j) { j["chains"][0]["actuators"][0] = "r_s1_motor"; }),
              "chains[0].actuators[0]", "does not drive joint 'r_s0'");
  ExpectError(LoadEdited("mode_mismatch", [](json& j) { j["chains"][1]["control"] = "torque"; }),
              "chains[1].actuators[0]", "is a <position>, but torque control needs a <motor>");
  ExpectError(LoadEdited("unknown_tip", [](json& j) { j["chains"][0]["tip"] = "r_gripper"; }),
              "chains[0].tip", "no site or body 'r_gripper'");
  ExpectError(LoadEdited("unknown_pad_joint",
                         [](json& j) { j["hands"][0]["joints"][1] = "r_finger_joint"; }),
              "hands[0].joints[1]", "no joint 'r_finger_joint'");
  ExpectError(LoadEdited("hinge_finger", [](json& j) { j["hands"][0]["joints"][0] = "r_w2"; }),
              "hands[0].joints[0]", "must slide");
}

TEST(RobotPackage, BadLimitsAreNamed) {
  ExpectError(LoadEdited("home_outside", [](json& j) { j["chains"][0]["home_q"][3] = 3.0; }),
              "chains[0].home_q[3]", "outside joint r_e1's limits");
  ExpectError(LoadEdited("home_size", [](json& j) { j["chains"][0]["home_q"] = {0, 0, 0}; }),
              "chains[0].home_q", "expected an array of 7 numbers");
  ExpectError(LoadEdited("speed_negative",
                         [](json& j) { j["chains"][0]["max_velocity_rad_s"][2] = -1.0; }),
              "chains[0].max_velocity_rad_s[2]", "must be > 0");
  ExpectError(LoadEdited("accel_zero",
                         [](json& j) {
                           j["chains"][0]["max_acceleration_rad_s2"] = {1, 1, 1, 0, 1, 1, 1};
                         }),
              "chains[0].max_acceleration_rad_s2[3]", "an acceleration limit must be > 0");
  ExpectError(LoadEdited("opening", [](json& j) { j["hands"][0]["max_opening_m"] = 0.005; }),
              "hands[0].max_opening_m", "must be > min_opening_m");
  ExpectError(LoadEdited("force", [](json& j) { j["hands"][0]["max_force_N"] = 0; }),
              "hands[0].max_force_N", "expected > 0");
}

TEST(RobotPackage, OtherDescriptionErrorsAreNamed) {
  ExpectError(LoadEdited("format", [](json& j) { j["format"] = "autograsp-robot-0"; }), "format",
              "expected \"autograsp-robot-1\"");
  ExpectError(LoadEdited("typo", [](json& j) { j["chains"][0]["home_qq"] = j["chains"][0]["home_q"]; }),
              "chains[0].home_qq", "unknown field");
  ExpectError(LoadEdited("role", [](json& j) { j["camera_roles"]["hand_eye"] = "wrist_camera"; }),
              "camera_roles.hand_eye", "no camera named 'wrist_camera'");
  ExpectError(LoadEdited("duplicate_camera",
                         [](json& j) { j["cameras"][1]["name"] = j["cameras"][0]["name"]; }),
              "cameras[1].name", "used twice");
  ExpectError(LoadEdited("optical_off_mount",
                         [](json& j) { j["cameras"][0]["optical_frame"] = "right_hand_camera_optical"; }),
              "cameras[0].optical_frame", "not on the mount body 'head'");
  ExpectError(LoadEdited("hand_kind", [](json& j) { j["hands"][0]["kind"] = "suction"; }),
              "hands[0].kind", "unknown hand kind 'suction'");
  ExpectError(LoadEdited("tool", [](json& j) { j["manipulator"]["tool_frame"] = "l_flange"; }),
              "manipulator.tool_frame", "not a frame fixed to a link of chain right_arm");
  ExpectError(LoadEdited("ft", [](json& j) {
                j["ft_sensors"] = json::array({{{"name", "wrist"}, {"frame", "r_wrist_ft"},
                                                {"max_force_N", 100}, {"max_torque_Nm", 10}}});
              }),
              "ft_sensors[0].frame", "no site 'r_wrist_ft'");
}

TEST(RobotPackage, CollisionAllowedPairsAreReadAndChecked) {
  Result<RobotPackage> panda = LoadRobotPackage(kRobots + "/panda_like");
  ASSERT_TRUE(panda.ok()) << panda.status().ToString();
  ASSERT_EQ(panda->description.collision_allowed_pairs.size(), 1u);
  EXPECT_EQ(panda->description.collision_allowed_pairs[0].second, "link3");
  EXPECT_EQ(panda->description.manipulator_chain().max_acceleration_rad_s2.size(), 7);
  ExpectError(LoadEdited("pair_body",
                         [](json& j) {
                           j["collision"]["allowed_pairs"] =
                               json::array({json::array({"r_link1", "r_link9"})});
                         }),
              "collision.allowed_pairs[0]", "r_link9");
  ExpectError(LoadEdited("pair_shape",
                         [](json& j) {
                           j["collision"]["allowed_pairs"] = json::array({json::array({"r_link1"})});
                         }),
              "collision.allowed_pairs[0]", "expected a pair of body names");
  ExpectError(LoadEdited("collision_key", [](json& j) { j["collision"]["padding"] = 1; }),
              "collision.padding", "unknown field");
}

TEST(RobotPackage, MultiFingerHandsAreCheckedAgainstTheModel) {
  // A three-finger description on the Baxter model: the finger joints must exist.
  const auto three_fingers = [](json& j) {
    json hand = {{"name", "bh"}, {"kind", "multi_finger"}, {"mount", "r_flange"},
                 {"control", "position"}, {"max_force_N", 20}, {"breakaway", true}};
    hand["fingers"] = json::array({{{"name", "f1"},
                                    {"joints", {"f1_inner", "f1_outer"}},
                                    {"coupling", {1.0, 0.33}},
                                    {"actuator", "f1_motor"}}});
    j["hands"].push_back(hand);
  };
  ExpectError(LoadEdited("multi_finger", three_fingers), "hands[1].fingers[0].joints[0]",
              "no joint 'f1_inner'");
  ExpectError(LoadEdited("multi_finger_coupling",
                         [&](json& j) {
                           three_fingers(j);
                           j["hands"][1]["fingers"][0]["coupling"] = {1.0};
                         }),
              "hands[1].fingers[0].coupling", "expected an array of 2 numbers");
  ExpectError(LoadEdited("multi_finger_strain",
                         [&](json& j) {
                           three_fingers(j);
                           j["hands"][1]["fingers"][0]["strain_sensor"] = "f1_tip";
                         }),
              "hands[1].fingers[0].strain_sensor", "'f1_tip' is not one of the finger's joints");
}

TEST(RobotPackage, FingersMayShareOnlyATendonMotor) {
  // Two fingers naming one joint motor: a shared motor must pull a tendon.
  const auto shared = [](json& j) {
    json hand = {{"name", "two"},
                 {"kind", "multi_finger"},
                 {"mount", "r_flange"},
                 {"control", "torque"},
                 {"max_force_N", 20}};
    hand["fingers"] = json::array({{{"name", "a"},
                                    {"joints", {"r_finger_left_joint"}},
                                    {"coupling", {1.0}},
                                    {"actuator", "r_finger_left_motor"}},
                                   {{"name", "b"},
                                    {"joints", {"r_finger_right_joint"}},
                                    {"coupling", {1.0}},
                                    {"actuator", "r_finger_left_motor"}}});
    j["hands"].push_back(hand);
  };
  ExpectError(LoadEdited("shared_joint_motor", shared), "hands[1].fingers[0].actuator",
              "is shared with finger b but drives the single joint 'r_finger_left_joint'");
}

TEST(RobotPackage, NamedPosesAreReadAndChecked) {
  const auto poses = [](json& j) {
    j["poses"] = {{"_comment", "ignored"},
                  {"left_arm",
                   {{"home", {1.524, -0.279, -2.868, 1.709, 0.161, 1.920, -1.294}},
                    {"tucked", {0, 0, 0, 1, 0, 0, 0}}}}};
  };
  Result<RobotPackage> good = LoadEdited("poses_good", poses);
  ASSERT_TRUE(good.ok()) << good.status().ToString();
  const RobotDescription& d = good->description;
  ASSERT_EQ(d.poses.size(), 1u);
  ASSERT_EQ(d.poses.at("left_arm").size(), 2u);
  Result<Eigen::VectorXd> tucked = d.NamedPose("left_arm", "tucked");
  ASSERT_TRUE(tucked.ok());
  EXPECT_EQ(tucked->size(), 7);
  EXPECT_DOUBLE_EQ((*tucked)[3], 1.0);
  Result<Eigen::VectorXd> none = d.NamedPose("left_arm", "wave");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNotFound);
  EXPECT_NE(none.status().message().find("home, tucked"), std::string::npos)
      << none.status().message();
  EXPECT_FALSE(d.NamedPose("right_arm", "home").ok());

  ExpectError(LoadEdited("poses_chain",
                         [&](json& j) {
                           poses(j);
                           j["poses"]["torso"] = {{"sit", {0.0}}};
                         }),
              "poses.torso", "no chain named 'torso' (chains: right_arm, left_arm)");
  ExpectError(LoadEdited("poses_length",
                         [&](json& j) {
                           poses(j);
                           j["poses"]["left_arm"]["tucked"] = {0, 0, 1};
                         }),
              "poses.left_arm.tucked", "expected an array of 7 numbers");
  ExpectError(LoadEdited("poses_type",
                         [&](json& j) {
                           poses(j);
                           j["poses"]["left_arm"]["tucked"] = "folded";
                         }),
              "poses.left_arm.tucked", "expected an array of 7 numbers");
  ExpectError(LoadEdited("poses_not_object",
                         [](json& j) {
                           j["poses"] = {{"left_arm", 3}};
                         }),
              "poses.left_arm", "expected an object");
  ExpectError(LoadEdited("poses_empty",
                         [](json& j) {
                           j["poses"] = {{"left_arm", json::object()}};
                         }),
              "poses.left_arm", "expected at least one named pose");
  // l_e1's limits are [-0.05, 2.618]: 3.0 is outside (checked against the model).
  ExpectError(LoadEdited("poses_limits",
                         [&](json& j) {
                           poses(j);
                           j["poses"]["left_arm"]["tucked"][3] = 3.0;
                         }),
              "poses.left_arm.tucked[3]", "3.000000 is outside joint l_e1's limits");
}

TEST(RobotPackage, TheTestHandAndSensorRigPackagesLoad) {
  Result<RobotPackage> hand = LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) +
                                               "/models/robots/test_three_finger_hand");
  ASSERT_TRUE(hand.ok()) << hand.status().ToString();
  const HandDescription& h = hand->description.manipulator_hand();
  EXPECT_EQ(h.kind, HandKind::kMultiFinger);
  ASSERT_EQ(h.fingers.size(), 3u);
  EXPECT_EQ(h.fingers[2].strain_sensor, "f3_distal_joint");
  Result<RobotPackage> rig =
      LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/test_sensor_rig");
  ASSERT_TRUE(rig.ok()) << rig.status().ToString();
  ASSERT_EQ(rig->description.tactile_arrays.size(), 1u);
  EXPECT_EQ(rig->description.tactile_arrays[0].frame, "palm_tactile");
  EXPECT_EQ(rig->description.ft_sensors[0].frame, "wrist_ft");
}

}  // namespace
}  // namespace autograsp::robot
