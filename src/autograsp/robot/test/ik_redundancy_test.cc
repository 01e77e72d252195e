#include "autograsp/robot/ik_redundancy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "autograsp/common/rng.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::RightArm;

Eigen::VectorXd RandomInside(const ArmKinematics& arm, Rng& rng, double margin = 0.3) {
  Eigen::VectorXd q(arm.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    q[i] = rng.Uniform(arm.lower_limits()[i] + margin, arm.upper_limits()[i] - margin);
  }
  return q;
}

/// The i-th of n sample values across [a, b].
double SampleValue(double a, double b, int i, int n) { return a + (b - a) * (i + 0.5) / n; }

void ExpectSampleValue(const ArmKinematics& arm, const RedundancyOptions& o, double v) {
  const double a = arm.lower_limits()[o.joint], b = arm.upper_limits()[o.joint];
  const double step = (b - a) / o.samples;
  const double k = (v - a) / step - 0.5;
  EXPECT_NEAR(k, std::round(k), 1e-9) << "not a sample value: " << v;
  EXPECT_NEAR(v, SampleValue(a, b, static_cast<int>(std::round(k)), o.samples), 1e-12);
}

/// Yoshikawa's measure of the position rows, computed here from the Jacobian.
double Manipulability(const ArmKinematics& arm, const Eigen::VectorXd& q) {
  const Jacobian6X J = arm.Jacobian(q);
  const Eigen::Matrix3d A = J.topRows<3>() * J.topRows<3>().transpose();
  return std::sqrt(A.determinant());
}

TEST(IkRedundancyTest, EveryCandidateReachesTheTargetAndTheCheapestIsChosen) {
  // Brute force over what the search returns: each candidate reaches the
  // target within the limits, the samples hold the redundant joint at their
  // sample values, and the documented cost, recomputed here from q alone,
  // is each candidate's and is least for the chosen one.
  const ArmKinematics& arm = RightArm();
  Rng rng(5);
  const int n = arm.num_joints();
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::VectorXd q_true = RandomInside(arm, rng);
    const Pose X = arm.ForwardKinematics(q_true);
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < n; ++i) seed[i] += rng.Normal(0.2);
    seed = arm.Clamp(seed);
    RedundancyOptions o;
    o.manipulability_weight = 0.5;
    Result<RedundantIkSolution> r = SolveIkRedundant(arm, X, seed, o);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    ASSERT_EQ(static_cast<int>(r->candidates.size()), r->solved + 1);  // the anchor first
    EXPECT_GT(r->solved, 10) << "trial " << trial;
    double m_max = 0;
    for (const RedundancyCandidate& c : r->candidates) {
      m_max = std::max(m_max, Manipulability(arm, c.q));
    }
    int argmin = -1;
    double min_cost = 1e300;
    for (size_t k = 0; k < r->candidates.size(); ++k) {
      const RedundancyCandidate& c = r->candidates[k];
      EXPECT_LT((arm.ForwardKinematics(c.q).translation() - X.translation()).norm(), 1e-4);
      EXPECT_LT(RotationAngle(arm.ForwardKinematics(c.q).linear(), X.linear()), 1e-3);
      EXPECT_TRUE(arm.WithinLimits(c.q));
      if (k > 0) ExpectSampleValue(arm, o, c.q[o.joint]);
      double limit = 0;
      for (int i = 0; i < n; ++i) {
        const double mid = 0.5 * (arm.lower_limits()[i] + arm.upper_limits()[i]);
        const double half = 0.5 * (arm.upper_limits()[i] - arm.lower_limits()[i]);
        limit += std::pow((c.q[i] - mid) / half, 2) / n;
      }
      const double cost = (c.q - seed).norm() / (M_PI * std::sqrt(7.0)) + limit +
                          0.5 * (1 - Manipulability(arm, c.q) / m_max);
      EXPECT_NEAR(c.cost, cost, 1e-9);
      if (cost < min_cost) {
        min_cost = cost;
        argmin = static_cast<int>(k);
      }
    }
    EXPECT_EQ(r->chosen, argmin);
    EXPECT_EQ(r->solution.q, r->candidates[argmin].q);
  }
}

TEST(IkRedundancyTest, TheSeedTermAloneKeepsTheSeedsSolution) {
  // Known answer: the seed is an exact solution (the anchor converges at
  // once), so with only the seed distance weighted it is the answer.
  const ArmKinematics& arm = RightArm();
  Rng rng(6);
  RedundancyOptions o;
  o.limit_weight = o.manipulability_weight = o.clearance_weight = 0;
  const Eigen::VectorXd q_true = RandomInside(arm, rng);
  Result<RedundantIkSolution> r = SolveIkRedundant(arm, arm.ForwardKinematics(q_true), q_true, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->chosen, 0);
  EXPECT_LT((r->solution.q - q_true).norm(), 1e-9);
}

TEST(IkRedundancyTest, SolutionsInCollisionAreNeverChosen) {
  // A clearance function that puts every q with joint 2 above -0.2 rad "in
  // collision": the chosen solution lies below, and the rejected are counted.
  const ArmKinematics& arm = RightArm();
  Rng rng(17);
  Eigen::VectorXd q_true = RandomInside(arm, rng);
  q_true[2] = 0.4;
  const Pose X = arm.ForwardKinematics(q_true);
  const ClearanceFn clearance = [](const Eigen::VectorXd& q) { return -0.2 - q[2]; };
  Result<RedundantIkSolution> r = SolveIkRedundant(arm, X, q_true, {}, clearance);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_LE(r->solution.q[2], -0.2);
  EXPECT_GT(r->rejected, 0);
  EXPECT_GE(r->best().clearance_m, 0);
  // All of them in collision: no solution, with the counts.
  Result<RedundantIkSolution> none =
      SolveIkRedundant(arm, X, q_true, {}, [](const Eigen::VectorXd&) { return -1.0; });
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(none.status().message().find("of them in collision"), std::string::npos)
      << none.status().message();
}

TEST(IkRedundancyTest, TheLimitTermMovesTheChoiceTowardMidRange) {
  // Against the seed term alone, weighting the joint-limit distance never
  // gives a solution nearer the hard stops.
  const ArmKinematics& arm = RightArm();
  Rng rng(23);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q_true = RandomInside(arm, rng);
    const Pose X = arm.ForwardKinematics(q_true);
    RedundancyOptions seed_only;
    seed_only.limit_weight = seed_only.manipulability_weight = 0;
    RedundancyOptions limits_only = seed_only;
    limits_only.seed_weight = 0;
    limits_only.limit_weight = 1;
    Result<RedundantIkSolution> a = SolveIkRedundant(arm, X, q_true, seed_only);
    Result<RedundantIkSolution> b = SolveIkRedundant(arm, X, q_true, limits_only);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_LE(b->best().limit_term, a->best().limit_term + 1e-12) << "trial " << k;
  }
}

TEST(IkRedundancyTest, BadOptionsAndTargets) {
  const ArmKinematics& arm = RightArm();
  const Eigen::VectorXd q0 = arm.MidRange();
  RedundancyOptions o;
  o.joint = 7;
  EXPECT_EQ(SolveIkRedundant(arm, Pose::Identity(), q0, o).status().code(),
            StatusCode::kInvalidInput);
  o = {};
  o.samples = 1;
  EXPECT_EQ(SolveIkRedundant(arm, Pose::Identity(), q0, o).status().code(),
            StatusCode::kInvalidInput);
  EXPECT_EQ(SolveIkRedundant(arm, Pose::Identity(), Eigen::VectorXd::Zero(3)).status().code(),
            StatusCode::kInvalidInput);
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_EQ(SolveIkRedundant(arm, nan, q0).status().code(), StatusCode::kInvalidInput);
  const Result<RedundantIkSolution> far = SolveIkRedundant(arm, Translation(Vec3(3.0, 0, 1.0)), q0);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(far.status().message().find("0 solved"), std::string::npos) << far.status().message();
}

}  // namespace
}  // namespace autograsp::robot
