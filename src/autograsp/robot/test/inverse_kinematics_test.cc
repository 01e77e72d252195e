#include "autograsp/robot/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::RightArm;

/// Random q within the limits, kept `margin` rad inside them.
Eigen::VectorXd RandomQ(const ArmKinematics& arm, Rng& rng, double margin = 0.05) {
  Eigen::VectorXd q(arm.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    q[i] = rng.Uniform(arm.lower_limits()[i] + margin, arm.upper_limits()[i] - margin);
  }
  return q;
}

void ExpectReaches(const ArmKinematics& arm, const IkSolution& s, const Pose& X_target) {
  const Pose X = arm.ForwardKinematics(s.q);
  EXPECT_LT((X.translation() - X_target.translation()).norm(), 1e-4);
  EXPECT_LT(RotationAngle(X.linear(), X_target.linear()), 1e-3);
  EXPECT_TRUE(arm.WithinLimits(s.q));
}

TEST(InverseKinematicsTest, RoundTripsFromPerturbedSeeds) {
  const ArmKinematics& arm = RightArm();
  Rng rng(2024);
  const int n = 100;
  int ok = 0, iterations = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q_true = RandomQ(arm, rng);
    const Pose X_target = arm.ForwardKinematics(q_true);
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < 7; ++i) seed[i] += rng.Normal(0.1);
    IkOptions o;
    o.seed = 100 + k;
    const Result<IkSolution> s = SolveIk(arm, X_target, seed, o);
    if (!s.ok()) continue;
    ++ok;
    iterations += s->iterations;
    ExpectReaches(arm, *s, X_target);
    EXPECT_LE(s->position_error_m, o.position_tolerance_m);
    EXPECT_LE(s->rotation_error_rad, o.rotation_tolerance_rad);
  }
  // Speed is measured in benchmarks, not asserted here.
  EXPECT_GE(ok, 99);
  EXPECT_LT(static_cast<double>(iterations) / std::max(ok, 1), 50.0);
}

TEST(InverseKinematicsTest, RestartsFindSolutionsFromAFarSeed) {
  const ArmKinematics& arm = RightArm();
  Rng rng(77);
  const int n = 50;
  int ok = 0, used_restarts = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q_true = RandomQ(arm, rng);
    const Pose X_target = arm.ForwardKinematics(q_true);
    IkOptions o;
    o.seed = k;
    const Result<IkSolution> s = SolveIk(arm, X_target, arm.MidRange(), o);
    if (!s.ok()) continue;
    ++ok;
    used_restarts += s->restarts_used > 0;
    ExpectReaches(arm, *s, X_target);
  }
  std::cout << "[ IK ] mid-range seed: " << ok << "/" << n << " solved, " << used_restarts
            << " needed restarts\n";
  EXPECT_GE(ok, 48);
}

TEST(InverseKinematicsTest, ExactSeedConvergesImmediately) {
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7);
  q << 0.2, -0.5, 0.4, 1.3, -0.3, 0.8, 0.1;
  const Result<IkSolution> s = SolveIk(arm, arm.ForwardKinematics(q), q);
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_EQ(s->iterations, 0);
  EXPECT_EQ(s->restarts_used, 0);
  EXPECT_LT((s->q - q).norm(), 1e-12);
}

TEST(InverseKinematicsTest, SameSeedSameAnswer) {
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7);
  q << -0.4, 0.3, -1.0, 1.9, 1.0, -0.9, 2.5;
  const Pose X = arm.ForwardKinematics(q);
  const Result<IkSolution> a = SolveIk(arm, X, Eigen::VectorXd::Zero(7));
  const Result<IkSolution> b = SolveIk(arm, X, Eigen::VectorXd::Zero(7));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->q, b->q);
}

TEST(InverseKinematicsTest, UnreachableTargetIsNoSolution) {
  const ArmKinematics& arm = RightArm();
  const Pose far = Translation(Vec3(3.0, -0.3, 1.0));
  IkOptions o;
  o.restarts = 5;
  const Result<IkSolution> s = SolveIk(arm, far, arm.MidRange(), o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(s.status().message().find("best residual"), std::string::npos) << s.status().message();
  // The race: DLS and SQP from the seed, then the 5 restarts.
  EXPECT_NE(s.status().message().find("7 attempts"), std::string::npos) << s.status().message();
  o.solver = IkSolverKind::kDls;
  const Result<IkSolution> dls = SolveIk(arm, far, arm.MidRange(), o);
  EXPECT_NE(dls.status().message().find("6 attempts"), std::string::npos) << dls.status().message();
}

TEST(InverseKinematicsTest, SqpAloneRoundTripsWithinTheLimits) {
  const ArmKinematics& arm = RightArm();
  Rng rng(4048);
  const int n = 100;
  int ok = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q_true = RandomQ(arm, rng);
    const Pose X_target = arm.ForwardKinematics(q_true);
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < 7; ++i) seed[i] += rng.Normal(0.1);
    IkOptions o;
    o.solver = IkSolverKind::kSqp;
    o.seed = 300 + k;
    const Result<IkSolution> s = SolveIk(arm, X_target, seed, o);
    if (!s.ok()) continue;
    ++ok;
    EXPECT_EQ(s->solver, IkSolverKind::kSqp);
    ExpectReaches(arm, *s, X_target);
  }
  EXPECT_GE(ok, 97);
}

TEST(InverseKinematicsTest, ALockedJointKeepsTheSeedsValueInBothSolvers) {
  // Targets reached by some q_true; the seed is q_true perturbed except the
  // locked joint, which sits at q_true's value: a 6-joint problem with a
  // solution, and the locked joint must come back untouched.
  const ArmKinematics& arm = RightArm();
  Rng rng(91);
  for (IkSolverKind kind : {IkSolverKind::kDls, IkSolverKind::kSqp}) {
    int ok = 0;
    for (int k = 0; k < 40; ++k) {
      const Eigen::VectorXd q_true = RandomQ(arm, rng);
      Eigen::VectorXd seed = q_true;
      for (int i = 0; i < 7; ++i) seed[i] += i == 2 ? 0.0 : rng.Normal(0.05);
      IkOptions o;
      o.solver = kind;
      o.locked_joint = 2;
      o.restarts = 5;
      const Result<IkSolution> s = SolveIk(arm, arm.ForwardKinematics(q_true), seed, o);
      if (!s.ok()) continue;
      ++ok;
      EXPECT_EQ(s->q[2], arm.Clamp(seed)[2]) << IkSolverName(kind);
      ExpectReaches(arm, *s, arm.ForwardKinematics(q_true));
    }
    EXPECT_GE(ok, 36) << IkSolverName(kind);
  }
  IkOptions bad;
  bad.locked_joint = 7;
  EXPECT_EQ(SolveIk(arm, Pose::Identity(), Eigen::VectorXd::Zero(7), bad).status().code(),
            StatusCode::kInvalidInput);
}

TEST(InverseKinematicsTest, SolverNamesRoundTrip) {
  for (IkSolverKind k : {IkSolverKind::kDls, IkSolverKind::kSqp, IkSolverKind::kRace}) {
    Result<IkSolverKind> parsed = ParseIkSolver(IkSolverName(k));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, k);
  }
  EXPECT_EQ(ParseIkSolver("trac").status().code(), StatusCode::kInvalidInput);
}

TEST(InverseKinematicsTest, BadInputs) {
  const ArmKinematics& arm = RightArm();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
  Pose nan_target = Pose::Identity();
  nan_target.translation().x() = std::nan("");
  EXPECT_EQ(SolveIk(arm, nan_target, q0).status().code(), StatusCode::kInvalidInput);
  Eigen::VectorXd nan_seed = q0;
  nan_seed[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(SolveIk(arm, Pose::Identity(), nan_seed).status().code(), StatusCode::kInvalidInput);
  Pose skewed = Pose::Identity();
  skewed.linear()(0, 1) = 0.5;
  EXPECT_EQ(SolveIk(arm, skewed, q0).status().code(), StatusCode::kInvalidInput);
  IkOptions bad;
  bad.position_tolerance_m = 0;
  const Status s = SolveIk(arm, Pose::Identity(), q0, bad).status();
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.message().find("position_tolerance_m"), std::string::npos);
  EXPECT_THROW(SolveIk(arm, Pose::Identity(), Eigen::VectorXd::Zero(3)), UsageError);
}

}  // namespace
}  // namespace autograsp::robot
