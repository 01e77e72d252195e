// The nao_like package: it loads; its arm, left arm and neck chains are the
// Aldebaran Nao H25 published offsets and axes, checked against an independent
// closed-form product of them (not the MJCF reader); its joint limits are the
// published ranges; the torso chain's four named poses (paper 000 Fig. 4) move
// the shoulders as robot.json states.
#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::robot {
namespace {

const std::string kNao = std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/nao_like";

// Nao H25 (V4/V5) link offsets, m (Aldebaran's documentation).
constexpr double kNeckOffsetZ = 0.1265;
constexpr double kShoulderOffsetY = 0.098;
constexpr double kShoulderOffsetZ = 0.100;
constexpr double kUpperArmLength = 0.105;
constexpr double kElbowOffsetY = 0.015;
constexpr double kLowerArmLength = 0.05595;
constexpr double kHandOffsetX = 0.05775;
constexpr double kHandOffsetZ = 0.01231;
constexpr double kHipOffsetZ = 0.085;

double Deg(double d) { return d * M_PI / 180.0; }

Pose Rot(const Mat3& R) { return MakePose(R, Vec3::Zero()); }

/// X_torso_palm of an arm from the published offsets: side = +1 left, -1 right.
/// ShoulderPitch (y), ShoulderRoll (z), ElbowYaw (x), ElbowRoll (z), WristYaw (x).
Pose NaoPalmPose(const Eigen::VectorXd& q, double side) {
  return Translation(Vec3(0, side * kShoulderOffsetY, kShoulderOffsetZ)) * Rot(RotY(q[0])) *
         Rot(RotZ(q[1])) * Translation(Vec3(kUpperArmLength, side * kElbowOffsetY, 0)) *
         Rot(RotX(q[2])) * Rot(RotZ(q[3])) * Translation(Vec3(kLowerArmLength, 0, 0)) *
         Rot(RotX(q[4])) * Translation(Vec3(kHandOffsetX, 0, -kHandOffsetZ));
}

/// X_torso_head: HeadYaw (z), then HeadPitch (y), NeckOffsetZ above the torso.
Pose NaoHeadPose(const Eigen::VectorXd& q) {
  return Translation(Vec3(0, 0, kNeckOffsetZ)) * Rot(RotZ(q[0])) * Rot(RotY(q[1]));
}

/// X_base_torso of the torso chain: lift along z, then roll about x through
/// the hip centre, HipOffsetZ below the torso origin.
Pose TorsoPose(const Eigen::VectorXd& q) {
  return Translation(Vec3(0, 0, q[0])) * Rot(RotX(q[1])) * Translation(Vec3(0, 0, kHipOffsetZ));
}

double MaxAbsDifference(const Pose& a, const Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

std::vector<Eigen::VectorXd> Configurations(const ArmKinematics& arm, uint64_t seed) {
  std::vector<Eigen::VectorXd> qs = {arm.MidRange(), arm.lower_limits(), arm.upper_limits()};
  Rng rng(seed);
  for (int k = 0; k < 60; ++k) {
    Eigen::VectorXd q(arm.num_joints());
    for (int i = 0; i < q.size(); ++i)
      q[i] = rng.Uniform(arm.lower_limits()[i], arm.upper_limits()[i]);
    qs.push_back(q);
  }
  return qs;
}

const RobotPackage& Nao() {
  static const RobotPackage p = [] {
    Result<RobotPackage> r = LoadRobotPackage(kNao);
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return std::move(r).value();
  }();
  return p;
}

TEST(NaoLikePackage, LoadsWithItsChainsHandAndStereoPair) {
  const RobotDescription& d = Nao().description;
  EXPECT_EQ(d.name, "nao_like");
  EXPECT_EQ(d.manipulator, "arm");
  EXPECT_EQ(d.tool_frame, "palm");
  EXPECT_EQ(d.manipulator_chain().control, ControlMode::kTorque);
  EXPECT_EQ(d.manipulator_chain().base, "torso");
  for (const char* held : {"left_arm", "neck", "torso"}) {
    EXPECT_EQ(d.chain(held).control, ControlMode::kPosition) << held;
  }
  EXPECT_EQ(d.neck, "neck");
  const HandDescription& hand = d.manipulator_hand();
  EXPECT_EQ(hand.kind, HandKind::kMultiFinger);
  ASSERT_EQ(hand.fingers.size(), 3u);
  for (const FingerDescription& f : hand.fingers) EXPECT_EQ(f.actuator, "r_hand_motor") << f.name;
  // The stereo pair: 640x480, both on the head, parallel optical axes 6 cm apart.
  Result<ArmKinematics> neck = ArmKinematics::Create(Nao().model, "torso", "head");
  ASSERT_TRUE(neck.ok()) << neck.status().ToString();
  const Result<CameraDescription> left = d.CameraForRole("stereo_reference");
  const Result<CameraDescription> right = d.CameraForRole("stereo_second");
  ASSERT_TRUE(left.ok() && right.ok());
  for (const CameraDescription* c : {&*left, &*right}) {
    EXPECT_EQ(c->width, 640);
    EXPECT_EQ(c->height, 480);
    EXPECT_EQ(c->mount, "head");
  }
  const Eigen::VectorXd q = d.chain("neck").home_q;
  const Pose X_L = neck->FramePose(q, left->optical_frame);
  const Pose X_R = neck->FramePose(q, right->optical_frame);
  EXPECT_LT((X_L.linear() - X_R.linear()).cwiseAbs().maxCoeff(), 1e-12) << "parallel axes";
  const Vec3 baseline_L = X_L.inverse() * X_R.translation();
  EXPECT_NEAR(baseline_L.x(), 0.06, 1e-12) << "the right camera 6 cm along the left's image x";
  EXPECT_NEAR(baseline_L.tail<2>().norm(), 0, 1e-12);
}

TEST(NaoLikePackage, ArmChainsMatchThePublishedOffsets) {
  for (const auto& [chain, side] : {std::pair{"arm", -1.0}, std::pair{"left_arm", 1.0}}) {
    const ChainDescription& c = Nao().description.chain(chain);
    Result<ArmKinematics> arm = ArmKinematics::Create(Nao().model, c.base, c.tip);
    ASSERT_TRUE(arm.ok()) << arm.status().ToString();
    ASSERT_EQ(arm->num_joints(), 5);
    std::vector<Eigen::VectorXd> qs = Configurations(*arm, side > 0 ? 5 : 6);
    qs.push_back(c.home_q);
    for (const Eigen::VectorXd& q : qs) {
      EXPECT_LT(MaxAbsDifference(arm->ForwardKinematics(q), NaoPalmPose(q, side)), 1e-9)
          << chain << " " << q.transpose();
    }
  }
  Result<ArmKinematics> neck = ArmKinematics::Create(Nao().model, "torso", "head");
  ASSERT_TRUE(neck.ok());
  for (const Eigen::VectorXd& q : Configurations(*neck, 7)) {
    EXPECT_LT(MaxAbsDifference(neck->ForwardKinematics(q), NaoHeadPose(q)), 1e-9) << q.transpose();
  }
}

TEST(NaoLikePackage, HomeHoldsTheRightHandLevelBesideTheBody) {
  const Eigen::VectorXd q = Nao().description.manipulator_chain().home_q;
  const Pose X = NaoPalmPose(q, -1);
  // The hand points forward (its x along torso x), the palm 0.121 m in front of the torso.
  EXPECT_NEAR(X.linear().col(0).x(), 1.0, 1e-9);
  const Vec3 p(kUpperArmLength * std::cos(1.5) + kLowerArmLength + kHandOffsetX,
               -kShoulderOffsetY - kElbowOffsetY + kHandOffsetZ,
               kShoulderOffsetZ - kUpperArmLength * std::sin(1.5));
  EXPECT_LT((X.translation() - p).norm(), 1e-12);
}

TEST(NaoLikePackage, JointLimitsAreThePublishedOnes) {
  struct Limits {
    const char* joint;
    double lower_deg, upper_deg;
  };
  const Limits published[] = {
      {"HeadYaw", -119.5, 119.5},        {"HeadPitch", -38.5, 29.5},
      {"LShoulderPitch", -119.5, 119.5}, {"LShoulderRoll", -18, 76},
      {"LElbowYaw", -119.5, 119.5},      {"LElbowRoll", -88.5, -2},
      {"LWristYaw", -104.5, 104.5},      {"RShoulderPitch", -119.5, 119.5},
      {"RShoulderRoll", -76, 18},        {"RElbowYaw", -119.5, 119.5},
      {"RElbowRoll", 2, 88.5},           {"RWristYaw", -104.5, 104.5},
  };
  for (const Limits& l : published) {
    const int j = Nao().model.FindJoint(l.joint);
    ASSERT_GE(j, 0) << l.joint;
    const Joint& joint = Nao().model.joint(j);
    EXPECT_TRUE(joint.limited) << l.joint;
    EXPECT_NEAR(joint.lower, Deg(l.lower_deg), 1e-12) << l.joint;
    EXPECT_NEAR(joint.upper, Deg(l.upper_deg), 1e-12) << l.joint;
  }
}

TEST(NaoLikePackage, MassesAreRoughlyNaos) {
  double total = 0;
  for (int b = 0; b < Nao().model.num_bodies(); ++b) total += Nao().model.body(b).inertial.mass_kg;
  EXPECT_NEAR(total, 5.3, 0.1);
  const auto mass = [](const char* body) {
    return Nao().model.body(Nao().model.FindBody(body)).inertial.mass_kg;
  };
  EXPECT_NEAR(mass("torso"), 1.05, 0.01);
  EXPECT_NEAR(mass("head"), 0.6, 0.01);
  EXPECT_NEAR(mass("r_bicep"), 0.16, 0.01);
  EXPECT_NEAR(mass("r_forearm"), 0.08, 0.01);
  double hand = mass("r_wrist");
  for (const char* f : {"r_f1", "r_f2", "r_thumb"}) {
    hand +=
        mass((std::string(f) + "_proximal").c_str()) + mass((std::string(f) + "_distal").c_str());
  }
  EXPECT_NEAR(hand, 0.19, 0.01);
}

TEST(NaoLikePackage, TorsoPosesMoveTheShoulders) {
  const RobotDescription& d = Nao().description;
  const ChainDescription& torso = d.chain("torso");
  Result<ArmKinematics> chain = ArmKinematics::Create(Nao().model, torso.base, torso.tip);
  ASSERT_TRUE(chain.ok()) << chain.status().ToString();
  const Vec3 right_T(0, -kShoulderOffsetY, kShoulderOffsetZ),
      left_T(0, kShoulderOffsetY, kShoulderOffsetZ);
  const auto shoulders = [&](const char* pose) {
    Result<Eigen::VectorXd> q = d.NamedPose("torso", pose);
    EXPECT_TRUE(q.ok()) << pose;
    EXPECT_TRUE(chain->WithinLimits(*q)) << pose;
    const Pose X = chain->ForwardKinematics(*q);
    EXPECT_LT(MaxAbsDifference(X, TorsoPose(*q)), 1e-12) << pose;
    return std::pair{X * right_T, X * left_T};
  };
  const auto [r_stand, l_stand] = shoulders("stand");
  const auto [r_sit, l_sit] = shoulders("sit");
  const auto [r_left, l_left] = shoulders("lean_left");
  const auto [r_right, l_right] = shoulders("lean_right");
  // Standing: the shoulders ShoulderOffsetZ + HipOffsetZ above the hips.
  EXPECT_NEAR(r_stand.z(), 0.185, 1e-12);
  // Sitting lowers both by 0.12 m.
  EXPECT_LT((r_sit - (r_stand - Vec3(0, 0, 0.12))).norm(), 1e-12);
  EXPECT_LT((l_sit - (l_stand - Vec3(0, 0, 0.12))).norm(), 1e-12);
  // Leaning turns the torso 0.3 rad about the hips' x axis: the shoulders' midpoint
  // moves 0.185 sin(0.3) m to that side, the shoulder on that side goes down.
  const double side = 0.185 * std::sin(0.3);
  EXPECT_NEAR((0.5 * (r_left + l_left)).y(), side, 1e-12);
  EXPECT_NEAR((0.5 * (r_right + l_right)).y(), -side, 1e-12);
  EXPECT_LT(l_left.z(), l_stand.z());
  EXPECT_GT(r_left.z(), r_stand.z());
  EXPECT_LT(r_right.z(), r_stand.z());
  EXPECT_NEAR((r_left - l_left).norm(), 2 * kShoulderOffsetY, 1e-12);
}

}  // namespace
}  // namespace autograsp::robot
