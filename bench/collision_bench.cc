// Collision-checking benchmarks on the Panda-like arm among 8 random
// primitives (boxes, cylinders, spheres, capsules within its reach), the same
// scenes and configurations for every checker; items/s = configurations/s.
//   BM_CollisionSphereBatch      CollisionChecker::InCollisionBatch (AVX2 kernel when present)
//   BM_CollisionSphereBaseline   the same, baseline x86-64 kernel
//   BM_CollisionSphereReference  CollisionChecker::InCollision, double, one q at a time
//   BM_CollisionFcl              FclReference::InCollision: FCL on the exact primitives
#include <benchmark/benchmark.h>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/collision/fcl_reference.h"
#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

namespace ag = autograsp;
namespace col = autograsp::collision;

namespace {

constexpr int kScenes = 8;
constexpr int kConfigs = 1024;

struct Fixture {
  std::vector<col::CollisionChecker> checkers;
  std::vector<std::unique_ptr<col::FclReference>> fcl;
  std::vector<double> q;  // kConfigs x 7
  std::vector<Eigen::VectorXd> qs;
};

const Fixture& Get() {
  static const Fixture* f = [] {
    auto* fx = new Fixture;
    auto model = ag::robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                                 "/models/robots/panda_like/model.xml");
    auto arm = ag::robot::ArmKinematics::Create(model.value(), "base", "tcp").value();
    col::CollisionModelOptions o;
    o.allowed_body_pairs = {{"link1", "link3"}};
    auto cm = col::RobotCollisionModel::Create(model.value(), arm, o).value();
    ag::Rng rng(2026);
    for (int s = 0; s < kScenes; ++s) {
      std::vector<col::Obstacle> obs;
      for (int i = 0; i < 8; ++i) {
        const ag::Quat r(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
        const ag::Pose X = ag::MakePose(
            r.normalized().toRotationMatrix(),
            ag::Vec3(rng.Uniform(-0.8, 0.8), rng.Uniform(-0.8, 0.8), rng.Uniform(0.0, 1.1)));
        const std::string name = "o" + std::to_string(i);
        switch (i % 4) {
          case 0:
            obs.push_back(col::MakeBox(name, X,
                                       ag::Vec3(rng.Uniform(0.02, 0.25), rng.Uniform(0.02, 0.25),
                                                rng.Uniform(0.02, 0.25))));
            break;
          case 1:
            obs.push_back(
                col::MakeCylinder(name, X, rng.Uniform(0.02, 0.25), rng.Uniform(0.01, 0.12)));
            break;
          case 2:
            obs.push_back(col::MakeSphere(name, X.translation(), rng.Uniform(0.01, 0.12)));
            break;
          default:
            obs.push_back(
                col::MakeCapsule(name, X, rng.Uniform(0.0, 0.25), rng.Uniform(0.01, 0.1)));
        }
      }
      fx->checkers.push_back(col::CollisionChecker::Create(cm, obs).value());
    }
    for (const auto& c : fx->checkers) fx->fcl.push_back(std::make_unique<col::FclReference>(c));
    for (int i = 0; i < kConfigs; ++i) {
      Eigen::VectorXd q(7);
      for (int j = 0; j < 7; ++j) q[j] = rng.Uniform(arm.lower_limits()[j], arm.upper_limits()[j]);
      fx->qs.push_back(q);
      for (int j = 0; j < 7; ++j) fx->q.push_back(q[j]);
    }
    return fx;
  }();
  return *f;
}

void Batch(benchmark::State& state, col::CollisionChecker::Kernel kernel) {
  const Fixture& f = Get();
  std::vector<uint8_t> out(kConfigs);
  int64_t hits = 0;
  for (auto _ : state) {
    for (const auto& c : f.checkers) {
      c.InCollisionBatch(f.q.data(), kConfigs, out.data(), kernel);
      for (uint8_t o : out) hits += o;
    }
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kScenes * kConfigs);
  state.counters["in_collision"] =
      static_cast<double>(hits) / (state.iterations() * kScenes * kConfigs);
}

void BM_CollisionSphereBatch(benchmark::State& state) {
  Batch(state, col::CollisionChecker::Kernel::kAuto);
  state.SetLabel(Get().checkers[0].batch_kernel());
}
BENCHMARK(BM_CollisionSphereBatch)->Unit(benchmark::kMicrosecond);

void BM_CollisionSphereBaseline(benchmark::State& state) {
  Batch(state, col::CollisionChecker::Kernel::kBaseline);
}
BENCHMARK(BM_CollisionSphereBaseline)->Unit(benchmark::kMicrosecond);

void BM_CollisionSphereReference(benchmark::State& state) {
  const Fixture& f = Get();
  int64_t hits = 0;
  for (auto _ : state) {
    for (const auto& c : f.checkers) {
      for (const Eigen::VectorXd& q : f.qs) hits += c.InCollision(q);
    }
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kScenes * kConfigs);
}
BENCHMARK(BM_CollisionSphereReference)->Unit(benchmark::kMillisecond);

void BM_CollisionFcl(benchmark::State& state) {
  const Fixture& f = Get();
  int64_t hits = 0;
  for (auto _ : state) {
    for (const auto& c : f.fcl) {
      for (const Eigen::VectorXd& q : f.qs) hits += c->InCollision(q);
    }
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kScenes * kConfigs);
  state.counters["in_collision"] =
      static_cast<double>(hits) / (state.iterations() * kScenes * kConfigs);
}
BENCHMARK(BM_CollisionFcl)->Unit(benchmark::kMillisecond);

}  // namespace
