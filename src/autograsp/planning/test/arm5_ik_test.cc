// Arm5Ik on the nao_like right arm: targets from the forward kinematics of
// random in-limit configurations are recovered; the solutions' poses agree with
// the robot's own ArmKinematics and its body frames; unreachable targets and
// malformed inputs are errors naming the problem.
#include "autograsp/planning/arm5_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"
#include "autograsp/planning/test/nao_arm_test_util.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning {
namespace {

using testing::Arm;
using testing::Home;
using testing::Ik;
using testing::Map;
using testing::Nao;

Eigen::VectorXd RandomQ(Rng* rng) {
  Eigen::VectorXd q(5);
  for (int j = 0; j < 5; ++j) q[j] = rng->Uniform(Arm().lower_limits()[j], Arm().upper_limits()[j]);
  return q;
}


/// The palm and lower arm at q from the robot's own kinematics, independently
/// of Arm5Ik: the tip pose and the bodies at the elbow roll and wrist yaw
/// joints (r_forearm, r_wrist), in S.
void TruthAt(const Eigen::VectorXd& q, Vec3* p_S, Vec3* d_S) {
  const Pose X_S_R = Map().X_R_S.inverse();
  *p_S = X_S_R * Arm().ForwardKinematics(q).translation();
  *d_S = X_S_R.linear() * (Arm().FramePose(q, "r_wrist").translation() -
                           Arm().FramePose(q, "r_forearm").translation())
                              .normalized();
}

TEST(Arm5Ik, ForwardMatchesTheRobotsBodies) {
  Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = RandomQ(&rng);
    Vec3 p, d;
    TruthAt(q, &p, &d);
    const Arm5HandState h = Ik().Forward(q);
    EXPECT_LT((h.p_S - p).norm(), 1e-12);
    EXPECT_LT((h.d_S - d).norm(), 1e-12);
    EXPECT_LT(h.wrist_axis_S.cross(h.d_S).norm(), 1e-9) << "the wrist turns about the lower arm";
    // The forearm: elbow roll to wrist yaw, 55.95 mm (docs/nao_like.md).
    EXPECT_NEAR((h.wrist_S - h.elbow_S).norm(), 0.05595, 1e-12);
  }
  // Upper arm (0.105, -0.015) + forearm 0.05595 + palm (0.05775, -0.01231).
  EXPECT_NEAR(Ik().reach_m(), std::hypot(0.105, 0.015) + 0.05595 + std::hypot(0.05775, 0.01231),
              1e-9);
}

TEST(Arm5Ik, RecoversRandomConfigurationsWithTheWristGiven) {
  Rng rng(11);
  Arm5IkOptions o;
  o.max_position_error_m = 1e-6;
  o.max_direction_error_rad = 1e-6;
  double worst_p = 0, worst_d = 0;
  int from_seed = 0, failed = 0;
  const int kSamples = 400;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::VectorXd q = RandomQ(&rng);
    Arm5Target t;
    TruthAt(q, &t.p_S, &t.d_S);
    t.wrist.kind = WristRuleKind::kFixedAngle;
    t.wrist.angle_rad = q[4];
    Result<Arm5IkSolution> s = Ik().Solve(t, Home(), o);
    if (!s.ok()) {
      // Only at the edge of the workspace: the arm within 5 mm of stretched,
      // where the self-motion of the palm passes the singularity.
      EXPECT_GT(t.p_S.norm(), Ik().reach_m() - 0.005) << k << ": " << s.status().ToString();
      ++failed;
      continue;
    }
    // Checked against the robot's own kinematics, not the solver's report.
    Vec3 p, d;
    TruthAt(s->q, &p, &d);
    const double ep = (p - t.p_S).norm(), ed = std::atan2(d.cross(t.d_S).norm(), d.dot(t.d_S));
    EXPECT_LT(ep, 1e-6) << k;
    EXPECT_LT(ed, 1e-6) << k;
    EXPECT_NEAR(ep, s->position_error_m, 1e-12);
    EXPECT_NEAR(s->q[4], q[4], 1e-15);
    EXPECT_TRUE(Arm().WithinLimits(s->q));
    worst_p = std::max(worst_p, ep);
    worst_d = std::max(worst_d, ed);
    from_seed += s->restarts_used == 0;
  }
  EXPECT_LE(failed, 2);
  RecordProperty("worst_position_m", std::to_string(worst_p));
  RecordProperty("worst_direction_rad", std::to_string(worst_d));
  std::printf(
      "fixed wrist: %d / %d solved, worst palm residual %.3g m, direction %.3g rad; %d from the "
      "seed\n",
      kSamples - failed, kSamples, worst_p, worst_d, from_seed);
}

TEST(Arm5Ik, RecoversTheWristFromAPreferredPalmNormal) {
  Rng rng(12);
  Arm5IkOptions o;
  o.max_position_error_m = 1e-6;
  o.max_direction_error_rad = 1e-6;
  int failed = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = RandomQ(&rng);
    Arm5Target t;
    TruthAt(q, &t.p_S, &t.d_S);
    t.wrist.kind = WristRuleKind::kHandAxisToward;
    t.wrist.hand_axis_T = -Vec3::UnitZ();
    t.wrist.toward_S = Ik().Forward(q).R_S_T * -Vec3::UnitZ();
    // Seeded near the answer (as the previous waypoint would): the rule's
    // angle is the configuration's own.
    Eigen::VectorXd seed = q;
    for (int j = 0; j < 5; ++j) seed[j] += rng.Uniform(-0.1, 0.1);
    Result<Arm5IkSolution> s = Ik().Solve(t, seed, o);
    if (!s.ok()) {
      EXPECT_GT(t.p_S.norm(), Ik().reach_m() - 0.005) << k << ": " << s.status().ToString();
      ++failed;
      continue;
    }
    Vec3 p, d;
    TruthAt(s->q, &p, &d);
    EXPECT_LT((p - t.p_S).norm(), 1e-6) << k;
    EXPECT_LT(d.cross(t.d_S).norm(), 1e-6) << k;
    EXPECT_LT(s->wrist_error_rad, 1e-9) << k;
    const Vec3 axis = Arm().ForwardKinematics(s->q).linear() * -Vec3::UnitZ();
    EXPECT_LT((Map().X_R_S.linear().transpose() * axis - t.wrist.toward_S).norm(), 1e-5) << k;
  }
  // Measured: 6 of 200 (seed 12), all within 5 mm of the stretched arm, where
  // the rule's fixed point converges slowly.
  EXPECT_LE(failed, 8);
}

TEST(Arm5Ik, WristRuleClampsToTheLimitsAndReportsTheResidual) {
  // At home the hand's -z points down; asking for it to point up needs the
  // wrist at pi, beyond its +-1.82 rad.
  Eigen::VectorXd q = Home();
  const Arm5HandState h = Ik().Forward(q);
  WristRule r;
  r.kind = WristRuleKind::kHandAxisToward;
  r.toward_S = -(h.R_S_T * -Vec3::UnitZ());
  double err = 0;
  const double w = Ik().WristAngle(q, r, &err).value();
  EXPECT_NEAR(std::fabs(w), Arm().upper_limits()[4], 1e-12);
  EXPECT_NEAR(err, M_PI - Arm().upper_limits()[4], 1e-9);
  // Toward along the lower arm: any angle is as good; the current one stays.
  r.toward_S = h.d_S;
  q[4] = 0.3;
  EXPECT_NEAR(Ik().WristAngle(q, r, &err).value(), 0.3, 1e-12);
  // A hand axis along the wrist's axis is refused.
  r.hand_axis_T = Vec3::UnitX();
  EXPECT_EQ(Ik().WristAngle(q, r).status().code(), StatusCode::kInvalidInput);
}

TEST(Arm5Ik, KeepsThePalmExactAndTheDirectionNearestWhenInconsistent) {
  // A map-like target: a reachable palm position with its direction tilted by
  // 6 degrees (about a direction bin): the palm is reached exactly, the
  // direction as nearly as the fourth joint's freedom allows.
  Rng rng(13);
  Arm5IkOptions o;
  o.max_direction_error_rad = 0.2;
  int n = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = RandomQ(&rng);
    Arm5Target t;
    TruthAt(q, &t.p_S, &t.d_S);
    const Vec3 tilt_axis = t.d_S.unitOrthogonal();
    t.d_S = Eigen::AngleAxisd(6 * M_PI / 180, tilt_axis) * t.d_S;
    t.wrist.angle_rad = q[4];
    Result<Arm5IkSolution> s = Ik().Solve(t, q, o);
    if (!s.ok()) continue;  // near a limit the tilt may be out of reach
    ++n;
    Vec3 p, d;
    TruthAt(s->q, &p, &d);
    EXPECT_LT((p - t.p_S).norm(), 1e-6) << k;
    EXPECT_LE(s->direction_error_rad, 6 * M_PI / 180 + 1e-9) << k;
  }
  EXPECT_GT(n, 80);
}

TEST(Arm5Ik, UnreachableTargetsAreErrors) {
  Arm5Target t;
  t.d_S = Vec3::UnitX();
  // Beyond the reach sphere.
  t.p_S = Vec3(0.30, -0.02, 0);
  Result<Arm5IkSolution> s = Ik().Solve(t, Home());
  ASSERT_EQ(s.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(s.status().message().find("beyond the arm's reach"), std::string::npos)
      << s.status().message();
  // Inside the sphere but where the map has no direction in a cell or any of
  // its 26 neighbours (the wrist moves the palm by at most 2.5 cm, the
  // neighbours cover 3 cm about the centre).
  const ReachGrid& g = Map().grid;
  int tried = 0;
  for (int k = 1; k + 1 < g.nz && tried < 5; k += 3) {
    for (int j = 1; j + 1 < g.ny && tried < 5; j += 3) {
      for (int i = 1; i + 1 < g.nx && tried < 5; i += 3) {
        const Vec3 c = g.Centre_S(i, j, k);
        if (c.norm() > Ik().reach_m() - 0.03) continue;
        bool empty = true;
        for (int dk = -1; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
              empty = empty && g.cells[g.Index(i + di, j + dj, k + dk)].empty();
        if (!empty) continue;
        ++tried;
        t.p_S = c;
        Arm5IkOptions o;
        o.max_direction_error_rad = M_PI;  // any direction: the position alone is out of reach
        s = Ik().Solve(t, Home(), o);
        EXPECT_EQ(s.status().code(), StatusCode::kNoSolution) << c.transpose();
        EXPECT_NE(s.status().message().find("not reached"), std::string::npos)
            << s.status().message();
      }
    }
  }
  EXPECT_GE(tried, 3);
  // A reachable palm position with the lower arm pointing back at the shoulder.
  t.p_S = Ik().Forward(Home()).p_S;
  t.d_S = -t.p_S;
  s = Ik().Solve(t, Home());
  ASSERT_EQ(s.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(s.status().message().find("lower-arm direction"), std::string::npos)
      << s.status().message();
}

TEST(Arm5Ik, MalformedInputsAreErrors) {
  const double nan = std::nan("");
  Arm5Target ok;
  ok.p_S = Ik().Forward(Home()).p_S;
  ok.d_S = Ik().Forward(Home()).d_S;
  ASSERT_TRUE(Ik().Solve(ok, Home()).ok());
  auto code = [&](const Arm5Target& t, const Eigen::VectorXd& seed, const Arm5IkOptions& o) {
    return Ik().Solve(t, seed, o).status().code();
  };
  Arm5Target t = ok;
  t.p_S.y() = nan;
  EXPECT_EQ(code(t, Home(), {}), StatusCode::kInvalidInput);
  t = ok;
  t.d_S.z() = nan;
  EXPECT_EQ(code(t, Home(), {}), StatusCode::kInvalidInput);
  t.d_S = Vec3::Zero();
  EXPECT_EQ(code(t, Home(), {}), StatusCode::kInvalidInput);
  t = ok;
  t.wrist.angle_rad = nan;
  EXPECT_EQ(code(t, Home(), {}), StatusCode::kInvalidInput);
  t.wrist.angle_rad = 2.5;  // beyond +-1.82 rad
  Result<Arm5IkSolution> s = Ik().Solve(t, Home());
  EXPECT_EQ(s.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.status().message().find("RWristYaw"), std::string::npos) << s.status().message();
  t = ok;
  t.wrist.kind = WristRuleKind::kHandAxisToward;
  t.wrist.toward_S = Vec3(nan, 0, 0);
  EXPECT_EQ(code(t, Home(), {}), StatusCode::kInvalidInput);
  Eigen::VectorXd seed = Home();
  seed[2] = nan;
  EXPECT_EQ(code(ok, seed, {}), StatusCode::kInvalidInput);
  Arm5IkOptions o;
  o.max_position_error_m = nan;
  EXPECT_EQ(code(ok, Home(), o), StatusCode::kInvalidInput);
  o = {};
  o.restarts = -1;
  EXPECT_EQ(code(ok, Home(), o), StatusCode::kInvalidInput);
  EXPECT_THROW(Ik().Solve(ok, Eigen::VectorXd::Zero(4)), UsageError);
}

TEST(Arm5Ik, RefusesChainsThatAreNotSuchAnArm) {
  // The shoulder's anchor to the wrist is not along the wrist's axis.
  Result<Arm5Ik> r = Arm5Ik::Create(Arm(), Map().X_R_S, 1, 4);
  ASSERT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("not along the lower arm"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(Arm5Ik::Create(Arm(), Map().X_R_S, 3, 3).status().code(), StatusCode::kInvalidInput);
  ReachabilityMap other = Map();
  other.fingerprint ^= 1;
  EXPECT_EQ(Arm5Ik::ForMap(Arm(), other).status().code(), StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace autograsp::planning
