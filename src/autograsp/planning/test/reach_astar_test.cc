#include "autograsp/planning/reach_astar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "autograsp/collision/shapes.h"
#include "autograsp/common/rng.h"

namespace autograsp::planning {
namespace {

/// n unit vectors on a Fibonacci spiral (the test's own direction set).
std::vector<Vec3> FibonacciDirections(int n) {
  std::vector<Vec3> d;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n;
    const double r = std::sqrt(1 - z * z);
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return d;
}

/// A grid of nx x ny x nz cells of 2 cm at the origin, every cell empty.
ReachGrid EmptyGrid(int nx, int ny, int nz, std::vector<Vec3> directions) {
  ReachGrid g;
  g.nx = nx, g.ny = ny, g.nz = nz;
  g.cell_m = 0.02;
  g.origin_S = Vec3(0.1, -0.2, -0.1);
  g.cells.assign(g.num_cells(), DirectionSet{});
  g.directions_S = std::move(directions);
  return g;
}

/// Every cell reachable with every direction.
ReachGrid FullGrid(int nx, int ny, int nz, int num_directions) {
  ReachGrid g = EmptyGrid(nx, ny, nz, FibonacciDirections(num_directions));
  for (DirectionSet& s : g.cells) {
    for (int i = 0; i < num_directions; ++i) s.set(i);
  }
  return g;
}

std::array<int, 3> Ijk(const ReachGrid& g, int c) {
  return {c % g.nx, (c / g.nx) % g.ny, c / (g.nx * g.ny)};
}
Vec3 CentreOf(const ReachGrid& g, int c) {
  const auto [i, j, k] = Ijk(g, c);
  return g.Centre_S(i, j, k);
}

/// The reference d(x): brute force over the set by chord to `reference`.
int NearestByChord(const ReachGrid& g, int c, const Vec3& reference) {
  int best = -1;
  double best_chord = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(g.directions_S.size()); ++i) {
    if (!g.cells[c].test(i)) continue;
    const double chord = (g.directions_S[i] - reference).norm();
    if (chord < best_chord) best_chord = chord, best = i;
  }
  return best;
}

/// Whether a single axial finger (the default model) at (p, d) meets an
/// obstacle, by the segment distance directly (no bounding spheres).
bool FingerCollides(const FingerModel& f, const Vec3& p, const Vec3& d,
                    const std::vector<ReachObstacle>& obstacles) {
  const Vec3 a0 = p + f.base_offset_m * d, a1 = a0 + f.length_m * d;
  for (const ReachObstacle& o : obstacles) {
    if (collision::SegmentSegmentDistance(a0, a1, o.p0_S, o.p1_S) < f.radius_m + o.radius_m) {
      return true;
    }
  }
  return false;
}

/// Exhaustive Dijkstra over the same graph (cells free by the file comment's
/// rules, d(x) by NearestByChord, eq. 9 edge costs): the cheapest cost from
/// the grasp cell to the hand cell, or infinity.
double DijkstraCost(const ReachGrid& g, const ReachQuery& q,
                    const std::vector<ReachObstacle>& obstacles, const ReachAStarOptions& o) {
  std::array<int, 3> hi{}, gi{};
  EXPECT_TRUE(g.CellOf(q.p_hand_S, &hi));
  EXPECT_TRUE(g.CellOf(q.p_grasp_S, &gi));
  const int hand = g.Index(hi[0], hi[1], hi[2]), grasp = g.Index(gi[0], gi[1], gi[2]);
  const int n = g.num_cells();
  std::vector<int> dir(n, -1);
  std::vector<bool> free(n, false);
  for (int c = 0; c < n; ++c) {
    Vec3 reference = q.d_hand_S.normalized();
    if (o.direction_reference == DirectionReference::kBlend) {
      // b d_grasp + a d_hand, a and b the distances to the grasp and hand cells.
      const double a = (CentreOf(g, c) - CentreOf(g, grasp)).norm();
      const double b = (CentreOf(g, c) - CentreOf(g, hand)).norm();
      const Vec3 blend = b * q.d_grasp_S.normalized() + a * q.d_hand_S.normalized();
      if (blend.norm() > 1e-12) reference = blend.normalized();
    }
    dir[c] = NearestByChord(g, c, reference);
    if (c == grasp) dir[c] = NearestByChord(g, c, q.d_grasp_S.normalized());
    free[c] = dir[c] >= 0 && (c == grasp || !FingerCollides(o.fingers, CentreOf(g, c),
                                                            g.directions_S[dir[c]], obstacles));
  }
  // The hand cell is checked with the hand's direction even when it is the
  // grasp cell too.
  const int hand_dir = NearestByChord(g, hand, q.d_hand_S.normalized());
  if (hand_dir < 0 || dir[grasp] < 0 ||
      FingerCollides(o.fingers, CentreOf(g, hand), g.directions_S[hand_dir], obstacles)) {
    return std::numeric_limits<double>::infinity();
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[grasp] = 0;
  pq.push({0, grasp});
  while (!pq.empty()) {
    const auto [d, c] = pq.top();
    pq.pop();
    if (d > dist[c]) continue;
    const auto [i, j, k] = Ijk(g, c);
    for (int dk = -1; dk <= 1; ++dk) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (!g.Contains(i + di, j + dj, k + dk) || (di == 0 && dj == 0 && dk == 0)) continue;
          const int m = g.Index(i + di, j + dj, k + dk);
          if (!free[m]) continue;
          const double w = o.f_c0 * (CentreOf(g, m) - CentreOf(g, c)).norm() +
                           o.f_c1 * (g.directions_S[dir[m]] - g.directions_S[dir[c]]).norm();
          if (d + w < dist[m]) {
            dist[m] = d + w;
            pq.push({dist[m], m});
          }
        }
      }
    }
  }
  return dist[hand];
}

/// Checks what every plan must satisfy: it runs from the hand cell to the
/// grasp cell through 26-neighbours, every cell reachable with its direction
/// in its set, no fingers colliding except at the grasp (exempt by default),
/// and the reported lengths are those of the waypoints.
void ExpectValidPath(const ReachGrid& g, const ReachQuery& q,
                     const std::vector<ReachObstacle>& obstacles, const ReachAStarOptions& o,
                     const ReachPlan& plan) {
  ASSERT_FALSE(plan.waypoints.empty());
  std::array<int, 3> hi{}, gi{};
  ASSERT_TRUE(g.CellOf(q.p_hand_S, &hi));
  ASSERT_TRUE(g.CellOf(q.p_grasp_S, &gi));
  EXPECT_EQ(plan.waypoints.front().cell, g.Index(hi[0], hi[1], hi[2]));
  EXPECT_EQ(plan.waypoints.back().cell, g.Index(gi[0], gi[1], gi[2]));
  double length = 0;
  for (size_t w = 0; w < plan.waypoints.size(); ++w) {
    const ReachWaypoint& p = plan.waypoints[w];
    ASSERT_FALSE(g.cells[p.cell].empty()) << "waypoint " << w << " is unreachable";
    EXPECT_TRUE(g.cells[p.cell].test(p.direction)) << "waypoint " << w;
    EXPECT_NEAR((p.p_S - CentreOf(g, p.cell)).norm(), 0, 1e-12);
    EXPECT_NEAR((p.d_S - g.directions_S[p.direction]).norm(), 0, 1e-12);
    if (w + 1 < plan.waypoints.size()) {
      EXPECT_FALSE(FingerCollides(o.fingers, p.p_S, p.d_S, obstacles)) << "waypoint " << w;
    }
    if (w > 0) {
      const auto a = Ijk(g, plan.waypoints[w - 1].cell), b = Ijk(g, p.cell);
      int cheb = 0;
      for (int x = 0; x < 3; ++x) cheb = std::max(cheb, std::abs(a[x] - b[x]));
      EXPECT_EQ(cheb, 1) << "waypoints " << w - 1 << " and " << w << " are not 26-neighbours";
      length += (p.p_S - plan.waypoints[w - 1].p_S).norm();
    }
  }
  EXPECT_NEAR(plan.path_length_m, length, 1e-12);
}

struct RandomCase {
  ReachGrid grid;
  ReachQuery query;
  std::vector<ReachObstacle> obstacles;
};

/// A small grid with about a quarter of its cells unreachable, each other cell
/// with a random subset of 26 directions, 0-3 random vertical cylinders, and
/// the hand and grasp in random reachable cells.
RandomCase MakeRandomCase(Rng& rng) {
  RandomCase rc;
  rc.grid = EmptyGrid(rng.UniformInt(4, 9), rng.UniformInt(4, 8), rng.UniformInt(3, 6),
                      FibonacciDirections(26));
  ReachGrid& g = rc.grid;
  std::vector<int> reachable;
  for (int c = 0; c < g.num_cells(); ++c) {
    if (rng.Uniform() < 0.25) continue;
    for (int i = 0; i < 26; ++i) {
      if (rng.Uniform() < 0.3) g.cells[c].set(i);
    }
    g.cells[c].set(rng.UniformInt(0, 25));
    reachable.push_back(c);
  }
  const Vec3 lo = g.origin_S, size = g.cell_m * Vec3(g.nx, g.ny, g.nz);
  const int num_obstacles = rng.UniformInt(0, 3);
  for (int o = 0; o < num_obstacles; ++o) {
    const double x = lo.x() + rng.Uniform() * size.x();
    const double y = lo.y() + rng.Uniform() * size.y();
    const Vec3 base(x, y, lo.z() - 0.05);
    rc.obstacles.push_back(
        VerticalCylinder("c" + std::to_string(o), base, size.z() + 0.1, rng.Uniform(0.005, 0.02)));
  }
  const auto cell_point = [&](int c) -> Vec3 {
    Vec3 u;
    for (int a = 0; a < 3; ++a) u[a] = rng.Uniform(-0.45, 0.45);
    return CentreOf(g, c) + g.cell_m * u;
  };
  const auto random_vector = [&]() -> Vec3 {
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = rng.Normal();
    return v;
  };
  rc.query.p_hand_S = cell_point(reachable[rng.UniformInt(0, reachable.size() - 1)]);
  rc.query.p_grasp_S = cell_point(reachable[rng.UniformInt(0, reachable.size() - 1)]);
  rc.query.d_hand_S = random_vector().normalized();
  rc.query.d_grasp_S = 3 * random_vector();  // not unit: the planner normalizes it
  return rc;
}

TEST(ReachAStarTest, AdmissibleSettingsMatchDijkstra) {
  Rng rng(7001);
  std::vector<ReachAStarOptions> settings = {
      ReachAStarOptions::Preset(ReachCostPreset::kSet1Homogeneous),
      ReachAStarOptions::Preset(ReachCostPreset::kSet2Distance)};
  ReachAStarOptions custom;
  custom.f_c0 = 1.0, custom.f_c1 = 1.0, custom.f_h0 = 0.7, custom.f_h1 = 0.3;
  settings.push_back(custom);
  ReachAStarOptions dijkstra;  // no heuristic at all
  dijkstra.f_c0 = 2.0, dijkstra.f_c1 = 0.25, dijkstra.f_h0 = 0, dijkstra.f_h1 = 0;
  settings.push_back(dijkstra);
  // The same with d(x) nearest to the blend of the grasp's and the hand's directions.
  for (size_t k = 0, n = settings.size(); k < n; ++k) {
    ReachAStarOptions blend = settings[k];
    blend.direction_reference = DirectionReference::kBlend;
    settings.push_back(blend);
  }
  ReachAStar planner;  // one workspace for every plan: the generations must keep them apart
  ReachPlan plan;
  int solved = 0, unsolved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomCase rc = MakeRandomCase(rng);
    for (const ReachAStarOptions& o : settings) {
      ASSERT_TRUE(o.Admissible());
      const double best = DijkstraCost(rc.grid, rc.query, rc.obstacles, o);
      const Status st = planner.Plan(rc.grid, rc.query, rc.obstacles, o, &plan);
      if (std::isinf(best)) {
        EXPECT_FALSE(st.ok()) << "trial " << trial;
        EXPECT_TRUE(plan.failure == ReachFailure::kNoPath ||
                    plan.failure == ReachFailure::kHandCollides)
            << ReachFailureName(plan.failure);
        ++unsolved;
        continue;
      }
      ASSERT_TRUE(st.ok()) << "trial " << trial << ": " << st.ToString();
      EXPECT_NEAR(plan.cost, best, 1e-9) << "trial " << trial;
      ExpectValidPath(rc.grid, rc.query, rc.obstacles, o, plan);
      EXPECT_LE(plan.nodes_expanded, rc.grid.num_cells());  // consistent: none re-expanded
      ++solved;
    }
  }
  EXPECT_GT(solved, 600);
  EXPECT_GT(unsolved, 20);
}

TEST(ReachAStarTest, GreedySetsStillReachTheGoal) {
  Rng rng(7002);
  ReachAStar planner;
  ReachPlan plan;
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomCase rc = MakeRandomCase(rng);
    const double best = DijkstraCost(rc.grid, rc.query, rc.obstacles, ReachAStarOptions{});
    for (ReachCostPreset p :
         {ReachCostPreset::kSet3GreedyHomogeneous, ReachCostPreset::kSet4GreedyDistance}) {
      const ReachAStarOptions o = ReachAStarOptions::Preset(p);
      EXPECT_FALSE(o.Admissible());
      const Status st = planner.Plan(rc.grid, rc.query, rc.obstacles, o, &plan);
      ASSERT_EQ(st.ok(), !std::isinf(best)) << "trial " << trial << ": " << st.ToString();
      if (!st.ok()) continue;
      ExpectValidPath(rc.grid, rc.query, rc.obstacles, o, plan);
      EXPECT_EQ(plan.cost, 0.0);  // f_c0 = f_c1 = 0
      // Not shorter than the shortest path through the same cells.
      ReachAStarOptions shortest = ReachAStarOptions::Preset(ReachCostPreset::kSet2Distance);
      EXPECT_GE(plan.path_length_m + 1e-12,
                DijkstraCost(rc.grid, rc.query, rc.obstacles, shortest));
      ++solved;
    }
  }
  EXPECT_GT(solved, 300);
}

/// Free space, one direction everywhere: the cost is the 26-connected
/// distance, (a - b) + sqrt(2) (b - c) + sqrt(3) c cells for the sorted
/// offsets a >= b >= c.
TEST(ReachAStarTest, FreeGridGivesThe26ConnectedDistance) {
  ReachGrid g = EmptyGrid(12, 10, 8, FibonacciDirections(26));
  for (DirectionSet& s : g.cells) s.set(5);
  ReachQuery q;
  q.p_hand_S = g.Centre_S(1, 2, 3);
  q.p_grasp_S = g.Centre_S(11, 5, 0);
  std::array<int, 3> off = {10, 3, 3};
  std::sort(off.begin(), off.end(), std::greater<int>());
  const double expected =
      g.cell_m * ((off[0] - off[1]) + std::sqrt(2.0) * (off[1] - off[2]) + std::sqrt(3.0) * off[2]);
  for (ReachCostPreset p : {ReachCostPreset::kSet1Homogeneous, ReachCostPreset::kSet2Distance}) {
    auto plan = PlanReach(g, q, {}, ReachAStarOptions::Preset(p));
    ASSERT_TRUE(plan.ok()) << plan.status().ToString();
    EXPECT_NEAR(plan->path_length_m, expected, 1e-12);
    EXPECT_NEAR(plan->direction_change, 0, 1e-15);
    EXPECT_EQ(plan->waypoints.size(), 11u);  // one step per cell along the longest axis
    EXPECT_EQ(plan->waypoints.front().direction, 5);
    // The heuristic saves expansions against a search without it (Dijkstra).
    ReachAStarOptions no_h = ReachAStarOptions::Preset(p);
    no_h.f_h0 = no_h.f_h1 = 0;
    auto dijkstra = PlanReach(g, q, {}, no_h);
    ASSERT_TRUE(dijkstra.ok());
    EXPECT_NEAR(dijkstra->path_length_m, expected, 1e-12);
    EXPECT_LT(plan->nodes_expanded, dijkstra->nodes_expanded / 3);
    EXPECT_EQ(plan->nodes_evaluated, static_cast<int>(plan->evaluated.size()));
  }
  // The same cell: one waypoint with the grasp's direction.
  q.p_grasp_S = q.p_hand_S + Vec3(0.004, 0, 0);
  auto one = PlanReach(g, q, {}, ReachAStarOptions{});
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->waypoints.size(), 1u);
  EXPECT_EQ(one->path_length_m, 0);
}

/// The direction term: a corridor of cells with two routes of equal length,
/// one whose cells can keep the hand's direction and one whose cells only
/// allow a turned one. Set 1 takes the homogeneous route; the route it takes
/// has d(x) = the direction nearest to d_hand.
TEST(ReachAStarTest, DirectionTermPrefersHomogeneousCells) {
  ReachGrid g = EmptyGrid(7, 3, 1, {Vec3::UnitX(), Vec3(0, 1, 0), Vec3(0.6, 0.8, 0)});
  // Row j = 0 allows +x (and the turned one), row j = 2 only +y; the ends
  // (j = 1 at i = 0 and i = 6) allow everything.
  for (int i = 0; i < 7; ++i) {
    g.cells[g.Index(i, 0, 0)].set(0);
    g.cells[g.Index(i, 0, 0)].set(2);
    g.cells[g.Index(i, 2, 0)].set(1);
  }
  for (int i : {0, 6}) {
    for (int d = 0; d < 3; ++d) g.cells[g.Index(i, 1, 0)].set(d);
  }
  ReachQuery q;
  q.p_hand_S = g.Centre_S(0, 1, 0);
  q.p_grasp_S = g.Centre_S(6, 1, 0);
  q.d_hand_S = Vec3::UnitX();
  q.d_grasp_S = Vec3::UnitX();
  auto plan = PlanReach(g, q, {}, ReachAStarOptions::Preset(ReachCostPreset::kSet1Homogeneous));
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  for (const ReachWaypoint& w : plan->waypoints) {
    EXPECT_EQ(w.direction, 0) << "cell " << w.cell;
    EXPECT_NE(Ijk(g, w.cell)[1], 2);
  }
  EXPECT_EQ(plan->direction_change, 0);
}

/// A wall of vertical cylinders across the grid at x = 0.2 m with one gap at
/// the high-y end: the plan goes through the gap, and no waypoint's fingers
/// meet a cylinder. Closing the gap leaves no path.
TEST(ReachAStarTest, WallOfCylindersForcesADetour) {
  ReachGrid g = FullGrid(20, 20, 6, 64);
  const double z0 = g.origin_S.z() - 0.05, height = 6 * g.cell_m + 0.1;
  const double wall_x = g.origin_S.x() + 0.2;
  std::vector<ReachObstacle> wall;
  for (int k = 0; k < 16; ++k) {  // y from the low edge to 0.3 of 0.4 m
    wall.push_back(VerticalCylinder("wall" + std::to_string(k),
                                    Vec3(wall_x, g.origin_S.y() + 0.02 * k, z0), height, 0.012));
  }
  ReachQuery q;
  q.p_hand_S = g.Centre_S(2, 3, 2);
  q.p_grasp_S = g.Centre_S(17, 3, 2);
  q.d_hand_S = Vec3(0, 0, -1);  // fingers hang down: the wall is met by their whole length
  q.d_grasp_S = Vec3(0, 0, -1);
  for (ReachCostPreset p :
       {ReachCostPreset::kSet1Homogeneous, ReachCostPreset::kSet2Distance,
        ReachCostPreset::kSet3GreedyHomogeneous, ReachCostPreset::kSet4GreedyDistance}) {
    const ReachAStarOptions o = ReachAStarOptions::Preset(p);
    auto plan = PlanReach(g, q, wall, o);
    ASSERT_TRUE(plan.ok()) << ReachCostPresetName(p) << ": " << plan.status().ToString();
    ExpectValidPath(g, q, wall, o, plan.value());
    // The straight line is 0.3 m; through the gap above y = 0.3 m it is more
    // than twice that.
    EXPECT_GT(plan->path_length_m, 0.6) << ReachCostPresetName(p);
    bool through_gap = false;
    for (const ReachWaypoint& w : plan->waypoints) {
      if (std::abs(w.p_S.x() - wall_x) < 0.02) through_gap |= w.p_S.y() > g.origin_S.y() + 0.31;
    }
    EXPECT_TRUE(through_gap) << ReachCostPresetName(p);
    int collided = 0;
    for (const EvaluatedCell& e : plan->evaluated) collided += e.verdict == CellVerdict::kCollides;
    EXPECT_GT(collided, 0);
  }
  for (int k = 16; k < 21; ++k) {
    wall.push_back(VerticalCylinder("wall" + std::to_string(k),
                                    Vec3(wall_x, g.origin_S.y() + 0.02 * k, z0), height, 0.012));
  }
  ReachAStar planner;
  ReachPlan plan;
  const Status st = planner.Plan(g, q, wall, ReachAStarOptions{}, &plan);
  EXPECT_EQ(st.code(), StatusCode::kNoSolution);
  EXPECT_EQ(plan.failure, ReachFailure::kNoPath);
  EXPECT_NE(st.message().find("no collision-free path"), std::string::npos) << st.message();
  EXPECT_TRUE(plan.waypoints.empty());
  EXPECT_GT(plan.nodes_evaluated, 100);  // the diagnostics are kept on failure
}

/// A slab of unreachable cells with one reachable hole: the path goes
/// through the hole.
TEST(ReachAStarTest, UnreachableCellsAreNeverOnThePath) {
  ReachGrid g = FullGrid(9, 9, 9, 26);
  for (int j = 0; j < 9; ++j) {
    for (int k = 0; k < 9; ++k) {
      if (j == 7 && k == 1) continue;
      g.cells[g.Index(4, j, k)] = DirectionSet{};
    }
  }
  ReachQuery q;
  q.p_hand_S = g.Centre_S(0, 1, 7);
  q.p_grasp_S = g.Centre_S(8, 1, 7);
  auto plan = PlanReach(g, q, {}, ReachAStarOptions{});
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ExpectValidPath(g, q, {}, ReachAStarOptions{}, plan.value());
  bool hole = false;
  for (const ReachWaypoint& w : plan->waypoints) hole |= w.cell == g.Index(4, 7, 1);
  EXPECT_TRUE(hole);
  int unreachable = 0;
  for (const EvaluatedCell& e : plan->evaluated) {
    unreachable += e.verdict == CellVerdict::kUnreachable;
    EXPECT_EQ(e.verdict == CellVerdict::kUnreachable, g.cells[e.cell].empty());
  }
  EXPECT_GT(unreachable, 0);
}

TEST(ReachAStarTest, FingerModelWithSeveralFingers) {
  // One cylinder beside the axis: one axial finger misses it, three fingers
  // spread 2 cm around the axis reach it.
  ReachGrid g = FullGrid(6, 6, 6, 1);
  g.directions_S = {Vec3::UnitZ()};
  ReachQuery q;
  q.p_hand_S = g.Centre_S(1, 1, 1);
  q.p_grasp_S = g.Centre_S(4, 1, 1);
  q.d_hand_S = q.d_grasp_S = Vec3::UnitZ();
  // With d = z, e1 = x: the first finger sits 2 cm along +x of the axis.
  const Vec3 p = g.Centre_S(1, 1, 1);
  const std::vector<ReachObstacle> obstacles = {
      {"post", p + Vec3(0.035, 0, -0.1), p + Vec3(0.035, 0, 0.1), 0.003}};
  ReachAStarOptions o;
  o.fingers.radius_m = 0.005;
  EXPECT_TRUE(PlanReach(g, q, obstacles, o).ok());  // 3.5 cm > 0.8 cm
  o.fingers.count = 3;
  o.fingers.spread_m = 0.02;
  auto plan = PlanReach(g, q, obstacles, o);  // 1.5 cm > 0.8 cm: still free
  EXPECT_TRUE(plan.ok());
  o.fingers.spread_m = 0.03;  // 0.5 cm < 0.8 cm
  plan = PlanReach(g, q, obstacles, o);
  EXPECT_EQ(plan.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(plan.status().message().find("'post'"), std::string::npos) << plan.status().message();
}

TEST(ReachAStarTest, ErrorsNameTheProblem) {
  const ReachGrid g = FullGrid(5, 5, 5, 26);
  ReachQuery q;
  q.p_hand_S = g.Centre_S(0, 0, 0);
  q.p_grasp_S = g.Centre_S(4, 4, 4);
  ReachAStar planner;
  ReachPlan plan;
  const auto expect = [&](const ReachGrid& grid, const ReachQuery& query,
                          const std::vector<ReachObstacle>& obs, const ReachAStarOptions& o,
                          StatusCode code, ReachFailure failure, const std::string& text) {
    const Status st = planner.Plan(grid, query, obs, o, &plan);
    EXPECT_EQ(st.code(), code) << st.ToString();
    EXPECT_EQ(plan.failure, failure) << ReachFailureName(plan.failure);
    EXPECT_NE(st.message().find(text), std::string::npos) << st.message();
    EXPECT_TRUE(plan.waypoints.empty());
  };
  const ReachAStarOptions ok;
  ReachQuery bad = q;
  bad.p_hand_S.x() = std::nan("");
  expect(g, bad, {}, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput, "p_hand_S");
  bad = q;
  bad.d_grasp_S = Vec3::Zero();
  expect(g, bad, {}, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput, "d_grasp_S");
  bad = q;
  bad.d_hand_S.y() = std::numeric_limits<double>::infinity();
  expect(g, bad, {}, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput, "d_hand_S");
  bad = q;
  bad.p_hand_S = g.origin_S - Vec3(0.001, 0, 0);
  expect(g, bad, {}, ok, StatusCode::kNoSolution, ReachFailure::kHandOutsideGrid, "hand position");
  bad = q;
  bad.p_grasp_S = g.origin_S + Vec3(0.05, 0.05, 0.1);  // z = 5 cells: just outside
  expect(g, bad, {}, ok, StatusCode::kNoSolution, ReachFailure::kGraspOutsideGrid,
         "outside the reach grid");

  ReachGrid holes = g;
  holes.cells[holes.Index(0, 0, 0)] = DirectionSet{};
  expect(holes, q, {}, ok, StatusCode::kNoSolution, ReachFailure::kHandUnreachable,
         "hand cell (0, 0, 0)");
  holes = g;
  holes.cells[holes.Index(4, 4, 4)] = DirectionSet{};
  expect(holes, q, {}, ok, StatusCode::kNoSolution, ReachFailure::kGraspUnreachable,
         "no reachable lower-arm direction");
  ReachGrid malformed = g;
  malformed.cells.pop_back();
  expect(malformed, q, {}, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput,
         "124 cell sets for 125 cells");
  malformed = g;
  malformed.directions_S.clear();
  expect(malformed, q, {}, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput,
         "directions");

  const std::vector<ReachObstacle> at_hand = {
      VerticalCylinder("leg", q.p_hand_S - Vec3(0, 0, 0.1), 0.2, 0.01)};
  expect(g, q, at_hand, ok, StatusCode::kNoSolution, ReachFailure::kHandCollides, "'leg'");
  const std::vector<ReachObstacle> at_grasp = {
      VerticalCylinder("mug", q.p_grasp_S - Vec3(0, 0, 0.1), 0.2, 0.005)};
  EXPECT_TRUE(planner.Plan(g, q, at_grasp, ok, &plan).ok());  // the grasp cell is exempt
  ReachAStarOptions strict;
  strict.check_grasp_collision = true;
  expect(g, q, at_grasp, strict, StatusCode::kNoSolution, ReachFailure::kGraspCollides, "'mug'");
  std::vector<ReachObstacle> nan_obstacle = {at_hand[0]};
  nan_obstacle[0].radius_m = std::nan("");
  expect(g, q, nan_obstacle, ok, StatusCode::kInvalidInput, ReachFailure::kInvalidInput,
         "ReachObstacle 'leg': radius_m");

  ReachAStarOptions small_budget;
  small_budget.max_expanded_nodes = 2;
  expect(g, q, {}, small_budget, StatusCode::kTimeout, ReachFailure::kBudgetExhausted,
         "budget of 2");
  EXPECT_EQ(plan.nodes_expanded, 2);
  ReachAStarOptions negative;
  negative.f_h1 = -0.5;
  expect(g, q, {}, negative, StatusCode::kInvalidInput, ReachFailure::kInvalidInput, "f_h1");
}

TEST(ReachAStarTest, OptionsCheckAndPresets) {
  EXPECT_TRUE(ReachAStarOptions{}.Check().ok());
  const struct {
    ReachCostPreset preset;
    double f[4];
    bool admissible;
    const char* name;
  } table_i[] = {
      {ReachCostPreset::kSet1Homogeneous, {1, 0.5, 1, 0.5}, true, "set1_homogeneous"},
      {ReachCostPreset::kSet2Distance, {1, 0, 1, 0}, true, "set2_distance"},
      {ReachCostPreset::kSet3GreedyHomogeneous, {0, 0, 1, 1}, false, "set3_greedy_homogeneous"},
      {ReachCostPreset::kSet4GreedyDistance, {0, 0, 1, 0}, false, "set4_greedy_distance"},
  };
  for (const auto& row : table_i) {
    const ReachAStarOptions o = ReachAStarOptions::Preset(row.preset);
    EXPECT_EQ(o.f_c0, row.f[0]);
    EXPECT_EQ(o.f_c1, row.f[1]);
    EXPECT_EQ(o.f_h0, row.f[2]);
    EXPECT_EQ(o.f_h1, row.f[3]);
    EXPECT_EQ(o.Admissible(), row.admissible);
    EXPECT_STREQ(ReachCostPresetName(row.preset), row.name);
    EXPECT_TRUE(o.Check().ok());
  }
  const ReachAStarOptions defaults;
  EXPECT_EQ(defaults.f_c0, 1.0);
  EXPECT_EQ(defaults.f_c1, 0.5);
  const auto message = [](ReachAStarOptions o) { return o.Check().message(); };
  ReachAStarOptions o;
  o.f_c0 = -1;
  EXPECT_NE(message(o).find("f_c0"), std::string::npos);
  o = {};
  o.f_c1 = std::nan("");
  EXPECT_NE(message(o).find("f_c1"), std::string::npos);
  o = {};
  o.f_c0 = o.f_c1 = o.f_h0 = o.f_h1 = 0;
  EXPECT_NE(message(o).find("all 0"), std::string::npos);
  o = {};
  o.fingers.count = 0;
  EXPECT_NE(message(o).find("fingers.count"), std::string::npos);
  o = {};
  o.fingers.radius_m = -0.01;
  EXPECT_NE(message(o).find("fingers.radius_m"), std::string::npos);
  o = {};
  o.fingers.base_offset_m = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(o).find("fingers.base_offset_m"), std::string::npos);
  o = {};
  o.max_expanded_nodes = 0;
  EXPECT_NE(message(o).find("max_expanded_nodes"), std::string::npos);
}

/// A planner reused across grids of different sizes gives what fresh ones give.
TEST(ReachAStarTest, ReusedWorkspaceMatchesFreshPlanner) {
  Rng rng(7003);
  ReachAStar planner;
  ReachPlan plan;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomCase rc = MakeRandomCase(rng);
    const ReachAStarOptions o = ReachAStarOptions::Preset(static_cast<ReachCostPreset>(trial % 4));
    const Status st = planner.Plan(rc.grid, rc.query, rc.obstacles, o, &plan);
    auto fresh = PlanReach(rc.grid, rc.query, rc.obstacles, o);
    ASSERT_EQ(st.ok(), fresh.ok());
    if (!st.ok()) continue;
    ASSERT_EQ(plan.waypoints.size(), fresh->waypoints.size());
    for (size_t w = 0; w < plan.waypoints.size(); ++w) {
      EXPECT_EQ(plan.waypoints[w].cell, fresh->waypoints[w].cell);
      EXPECT_EQ(plan.waypoints[w].direction, fresh->waypoints[w].direction);
    }
    EXPECT_EQ(plan.nodes_evaluated, fresh->nodes_evaluated);
    EXPECT_EQ(plan.nodes_expanded, fresh->nodes_expanded);
  }
}

}  // namespace
}  // namespace autograsp::planning
