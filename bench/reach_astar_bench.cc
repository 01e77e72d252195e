// Paper 000's grasp planner (ReachAStar) on a synthetic reach grid: 30 x 30 x 30
// cells of 2 cm about the shoulder, 512 directions, each cell holding the
// lower-arm directions of a two-link arm (upper and lower arm 0.25 m, elbow
// not above the shoulder by more than 5 cm) whose hand reaches the cell's
// centre, within 1.5 cm: a circle of directions per cell, as on Nao. One plan
// from a grasp beside a mug to a hand below it, around a leg and a post, per
// iteration, for each of Table I's sets:
//   BM_ReachAStar/0   set 1 (1, 0.5, 1, 0.5)
//   BM_ReachAStar/1   set 2 (1, 0, 1, 0)
//   BM_ReachAStar/2   set 3 (0, 0, 1, 1)
//   BM_ReachAStar/3   set 4 (0, 0, 1, 0)
// Counters: cells expanded and evaluated per plan, waypoints, path length (mm).
// For medians: --benchmark_filter=ReachAStar --benchmark_repetitions=20
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "autograsp/planning/reach_astar.h"
#include "autograsp/planning/sphere_directions.h"

namespace ag = autograsp;
namespace pl = autograsp::planning;

namespace {

constexpr double kUpperArm = 0.25, kLowerArm = 0.25;

const pl::ReachGrid& Grid() {
  static const pl::ReachGrid grid = [] {
    pl::ReachGrid g;
    g.nx = g.ny = g.nz = 30;
    g.cell_m = 0.02;
    g.origin_S = ag::Vec3(-0.3, -0.3, -0.3);
    g.directions_S = pl::SaffKuijlaarsSpiral(pl::DirectionSet::kMaxDirections);
    g.cells.resize(g.num_cells());
    for (int k = 0; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) {
          const ag::Vec3 p = g.Centre_S(i, j, k);
          for (int d = 0; d < static_cast<int>(g.directions_S.size()); ++d) {
            const ag::Vec3 elbow = p - kLowerArm * g.directions_S[d];
            if (std::abs(elbow.norm() - kUpperArm) < 0.015 && elbow.z() < 0.05) {
              g.cells[g.Index(i, j, k)].set(d);
            }
          }
        }
      }
    }
    return g;
  }();
  return grid;
}

/// The direction of a reachable arm at p with the elbow out to -y and down.
ag::Vec3 ArmDirection(const ag::Vec3& p) {
  const double r = p.norm();
  const double a =
      std::acos((kUpperArm * kUpperArm + r * r - kLowerArm * kLowerArm) / (2 * kUpperArm * r));
  const ag::Vec3 u = p / r;
  ag::Vec3 side = u.cross(ag::Vec3(0.3, -1, -0.6).normalized()).cross(u).normalized();
  const ag::Vec3 elbow = kUpperArm * (std::cos(a) * u + std::sin(a) * side);
  return (p - elbow).normalized();
}

void BM_ReachAStar(benchmark::State& state) {
  const pl::ReachGrid& grid = Grid();
  const pl::ReachAStarOptions options =
      pl::ReachAStarOptions::Preset(static_cast<pl::ReachCostPreset>(state.range(0)));
  pl::ReachQuery q;
  q.p_grasp_S = ag::Vec3(0.24, 0.12, -0.10);
  q.p_hand_S = ag::Vec3(0.10, -0.20, -0.25);
  q.d_grasp_S = ArmDirection(q.p_grasp_S);
  q.d_hand_S = ArmDirection(q.p_hand_S);
  // The mug stands beside the grasp, 8 cm from the lower-arm axis (a mug in
  // the hand would meet the axial finger of every cell the hand backs out
  // through).
  const ag::Vec3 side = q.d_grasp_S.cross(ag::Vec3::UnitZ()).normalized();
  const ag::Vec3 mug = q.p_grasp_S + 0.08 * side;
  const std::vector<pl::ReachObstacle> obstacles = {
      pl::VerticalCylinder("mug", ag::Vec3(mug.x(), mug.y(), -0.30), 0.22, 0.04),
      pl::VerticalCylinder("leg", ag::Vec3(0.05, -0.10, -0.60), 0.30, 0.05),
      pl::VerticalCylinder("post", ag::Vec3(0.22, -0.04, -0.40), 0.35, 0.03),
  };
  pl::ReachAStar planner;
  pl::ReachPlan plan;
  const ag::Status first = planner.Plan(grid, q, obstacles, options, &plan);  // sizes the buffers
  if (!first.ok()) {
    state.SkipWithError(first.ToString().c_str());
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.Plan(grid, q, obstacles, options, &plan));
  }
  state.counters["expanded"] = plan.nodes_expanded;
  state.counters["evaluated"] = plan.nodes_evaluated;
  state.counters["waypoints"] = static_cast<double>(plan.waypoints.size());
  state.counters["length_mm"] = 1e3 * plan.path_length_m;
  state.SetLabel(pl::ReachCostPresetName(static_cast<pl::ReachCostPreset>(state.range(0))));
}

}  // namespace

BENCHMARK(BM_ReachAStar)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
