// Kinematics and planning benchmarks on the Baxter-like right arm:
//   BM_SolveIkNearSeed   IK from a seed 0.1 rad (sd) away, as trajectory sampling does
//   BM_SolveIkFromHome   IK of a table pose from the home configuration
//   BM_SampleCarryOver   the lift-over spline (4 s) sampled into joint space
#include <benchmark/benchmark.h>

#include "autograsp/common/rng.h"
#include "autograsp/planning/cartesian_path.h"
#include "autograsp/planning/joint_space_sampling.h"
#include "autograsp/planning/lift_over_spline.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_model.h"

namespace ag = autograsp;

namespace {

const ag::robot::ArmKinematics& Arm() {
  static const ag::robot::ArmKinematics arm = [] {
    auto model = ag::robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                                 "/models/robots/baxter_like/model.xml");
    return ag::robot::ArmKinematics::Create(model.value(), "base", "r_grip").value();
  }();
  return arm;
}

Eigen::VectorXd Home() {
  Eigen::VectorXd q(7);
  q << -0.3912, -1.4593, 0.5526, 1.8082, -0.0618, 1.2389, -2.1774;
  return q;
}

ag::Pose TopGrasp(double x, double y, double z) {
  ag::Mat3 R;
  R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return ag::MakePose(R, ag::Vec3(x, y, z));
}

void BM_SolveIkNearSeed(benchmark::State& state) {
  const auto& arm = Arm();
  ag::Rng rng(1);
  std::vector<std::pair<ag::Pose, Eigen::VectorXd>> cases;
  for (int i = 0; i < 64; ++i) {
    Eigen::VectorXd q = arm.MidRange();
    for (int j = 0; j < 7; ++j) {
      q[j] = rng.Uniform(arm.lower_limits()[j] + 0.2, arm.upper_limits()[j] - 0.2);
    }
    Eigen::VectorXd seed = q;
    for (int j = 0; j < 7; ++j) seed[j] += rng.Normal(0.1);
    cases.emplace_back(arm.ForwardKinematics(q), seed);
  }
  size_t k = 0;
  for (auto _ : state) {
    const auto& [X, seed] = cases[k++ % cases.size()];
    benchmark::DoNotOptimize(ag::robot::SolveIk(arm, X, seed));
  }
}

void BM_SolveIkFromHome(benchmark::State& state) {
  const auto& arm = Arm();
  const Eigen::VectorXd home = Home();
  for (auto _ : state) benchmark::DoNotOptimize(ag::robot::SolveIk(arm, TopGrasp(0.7, -0.2, 0.76), home));
}

void BM_SampleCarryOver(benchmark::State& state) {
  const auto& arm = Arm();
  const ag::Pose X_lift = TopGrasp(0.70, 0.0, 0.82);
  const Eigen::VectorXd q0 = ag::robot::SolveIk(arm, X_lift, Home()).value().q;
  ag::planning::LiftOverSplineOptions o;
  o.k1 = 1.0;
  o.duration_s = 4.0;
  const ag::Vec3 p_obj = X_lift.translation() + ag::Vec3(0, 0, -0.013);
  auto spline = ag::planning::LiftOverSpline::Create(p_obj, 0.05, {0.7, -0.2, 0.79}, 0.14,
                                                     {0.7, -0.42, 0.722}, 0.004, o)
                    .value();
  // O shares G's axes (z down), 13 mm below G in B: G is at -13 mm along O's z.
  const ag::Pose X_OG = ag::Translation(ag::Vec3(0, 0, -0.013));
  auto seg = ag::planning::LiftOverSegment::Create(spline, X_lift.linear(), 0.0, X_OG).value();
  ag::planning::CartesianPath path;
  if (!path.Append("carry_over", seg).ok()) throw std::runtime_error("path");
  const auto check = ag::planning::SampleIntoJointSpace(path, arm, q0, {});
  if (!check.ok()) throw std::runtime_error(check.status().ToString());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ag::planning::SampleIntoJointSpace(path, arm, q0, {}));
  }
}

}  // namespace

BENCHMARK(BM_SolveIkNearSeed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SolveIkFromHome)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SampleCarryOver)->Unit(benchmark::kMillisecond);
