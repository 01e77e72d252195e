#include "autograsp/planning/reach_astar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "autograsp/collision/shapes.h"
#include "autograsp/common/timer.h"

namespace autograsp::planning {
namespace {

constexpr int kMaxFingers = 8;
constexpr double kPi = 3.14159265358979323846;

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string VecText(const Vec3& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

std::string CellText(const ReachGrid& grid, int cell) {
  const int i = cell % grid.nx, j = (cell / grid.nx) % grid.ny, k = cell / (grid.nx * grid.ny);
  std::ostringstream os;
  os << "cell (" << i << ", " << j << ", " << k << ")";
  return os.str();
}

Status CheckFactor(const char* name, double v) {
  if (!std::isfinite(v) || v < 0) {
    return InvalidInput(std::string("ReachAStarOptions: ") + name +
                        " must be finite and >= 0, got " + Num(v));
  }
  return Status::Ok();
}

Status CheckLength(const char* name, double v) {
  if (!std::isfinite(v) || v < 0) {
    return InvalidInput(std::string("ReachAStarOptions: fingers.") + name +
                        " must be finite and >= 0 m, got " + Num(v));
  }
  return Status::Ok();
}

/// The grid must be usable as an array of cells with directions.
Status CheckGrid(const ReachGrid& grid) {
  if (grid.nx <= 0 || grid.ny <= 0 || grid.nz <= 0) {
    return InvalidInput("ReachAStar: the grid has no cells (" + std::to_string(grid.nx) + " x " +
                        std::to_string(grid.ny) + " x " + std::to_string(grid.nz) + ")");
  }
  if (grid.cells.size() != static_cast<size_t>(grid.num_cells())) {
    return InvalidInput("ReachAStar: the grid has " + std::to_string(grid.cells.size()) +
                        " cell sets for " + std::to_string(grid.num_cells()) + " cells");
  }
  if (!std::isfinite(grid.cell_m) || grid.cell_m <= 0 || !grid.origin_S.allFinite()) {
    return InvalidInput("ReachAStar: the grid's cell_m must be > 0 and its origin finite, got " +
                        Num(grid.cell_m) + " m at " + VecText(grid.origin_S));
  }
  if (grid.directions_S.empty() ||
      grid.directions_S.size() > static_cast<size_t>(DirectionSet::kMaxDirections)) {
    return InvalidInput("ReachAStar: the grid needs 1.." +
                        std::to_string(DirectionSet::kMaxDirections) + " directions, has " +
                        std::to_string(grid.directions_S.size()));
  }
  return Status::Ok();
}

/// `v` normalized, or an error naming it.
Status UnitOf(const char* name, const Vec3& v, Vec3* unit) {
  const double n = v.norm();
  if (!v.allFinite() || !(n > 1e-9)) {
    return InvalidInput(std::string("ReachAStar: query.") + name +
                        " must be a finite non-zero direction, got " + VecText(v));
  }
  *unit = v / n;
  return Status::Ok();
}

/// Index of the direction in `set` with the largest score(i) (the nearest by
/// chord when the score is the dot product with the reference), ties to the
/// lower index; -1 if the set has no direction below `num_directions`.
template <typename Score>
int NearestInSet(const DirectionSet& set, const Score& score, int num_directions) {
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < set.bits.size(); ++w) {
    uint64_t word = set.bits[w];
    while (word) {
      const int i = static_cast<int>(w * 64) + __builtin_ctzll(word);
      word &= word - 1;
      if (i >= num_directions) return best;
      const double si = score(i);
      if (si > best_score) {
        best_score = si;
        best = i;
      }
    }
  }
  return best;
}

/// One 26-neighbour step: cell offset, index delta, length in m.
struct Step {
  int di, dj, dk;
  int delta;
  double length_m;
};

/// The ordering of the open set: lowest f first, then highest g (deeper),
/// then lowest cell index, so ties are broken the same on every run.
struct OpenEntry {
  double f;
  double g;
  int32_t cell;
};
struct LaterInOpenSet {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.cell > b.cell;
  }
};

/// An obstacle prepared for the per-node test: its round segment and a
/// bounding sphere of it.
struct PreparedObstacle {
  collision::RoundSegment axis;
  Vec3 centre;
  double reach_m;  ///< half the axis length + radius
};

}  // namespace

const char* ReachCostPresetName(ReachCostPreset preset) {
  switch (preset) {
    case ReachCostPreset::kSet1Homogeneous:
      return "set1_homogeneous";
    case ReachCostPreset::kSet2Distance:
      return "set2_distance";
    case ReachCostPreset::kSet3GreedyHomogeneous:
      return "set3_greedy_homogeneous";
    case ReachCostPreset::kSet4GreedyDistance:
      return "set4_greedy_distance";
  }
  return "unknown";
}

const char* ReachFailureName(ReachFailure failure) {
  switch (failure) {
    case ReachFailure::kNone:
      return "none";
    case ReachFailure::kInvalidInput:
      return "invalid_input";
    case ReachFailure::kHandOutsideGrid:
      return "hand_outside_grid";
    case ReachFailure::kGraspOutsideGrid:
      return "grasp_outside_grid";
    case ReachFailure::kHandUnreachable:
      return "hand_unreachable";
    case ReachFailure::kGraspUnreachable:
      return "grasp_unreachable";
    case ReachFailure::kHandCollides:
      return "hand_collides";
    case ReachFailure::kGraspCollides:
      return "grasp_collides";
    case ReachFailure::kNoPath:
      return "no_path";
    case ReachFailure::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

ReachAStarOptions ReachAStarOptions::Preset(ReachCostPreset preset) {
  ReachAStarOptions o;
  switch (preset) {
    case ReachCostPreset::kSet1Homogeneous:
      o.f_c0 = 1, o.f_c1 = 0.5, o.f_h0 = 1, o.f_h1 = 0.5;
      break;
    case ReachCostPreset::kSet2Distance:
      o.f_c0 = 1, o.f_c1 = 0, o.f_h0 = 1, o.f_h1 = 0;
      break;
    case ReachCostPreset::kSet3GreedyHomogeneous:
      o.f_c0 = 0, o.f_c1 = 0, o.f_h0 = 1, o.f_h1 = 1;
      break;
    case ReachCostPreset::kSet4GreedyDistance:
      o.f_c0 = 0, o.f_c1 = 0, o.f_h0 = 1, o.f_h1 = 0;
      break;
  }
  return o;
}

Status ReachAStarOptions::Check() const {
  AG_RETURN_IF_ERROR(CheckFactor("f_c0", f_c0));
  AG_RETURN_IF_ERROR(CheckFactor("f_c1", f_c1));
  AG_RETURN_IF_ERROR(CheckFactor("f_h0", f_h0));
  AG_RETURN_IF_ERROR(CheckFactor("f_h1", f_h1));
  if (f_c0 + f_c1 + f_h0 + f_h1 == 0) {
    return InvalidInput(
        "ReachAStarOptions: f_c0, f_c1, f_h0 and f_h1 are all 0: nothing ranks the nodes");
  }
  if (!std::isfinite(fingers.base_offset_m)) {
    return InvalidInput("ReachAStarOptions: fingers.base_offset_m must be finite, got " +
                        Num(fingers.base_offset_m));
  }
  AG_RETURN_IF_ERROR(CheckLength("length_m", fingers.length_m));
  AG_RETURN_IF_ERROR(CheckLength("radius_m", fingers.radius_m));
  AG_RETURN_IF_ERROR(CheckLength("spread_m", fingers.spread_m));
  if (fingers.count < 1 || fingers.count > kMaxFingers) {
    return InvalidInput("ReachAStarOptions: fingers.count must be in 1.." +
                        std::to_string(kMaxFingers) + ", got " + std::to_string(fingers.count));
  }
  if (max_expanded_nodes <= 0) {
    return InvalidInput("ReachAStarOptions: max_expanded_nodes must be > 0, got " +
                        std::to_string(max_expanded_nodes));
  }
  return Status::Ok();
}

Status ReachObstacle::Check() const {
  if (!p0_S.allFinite() || !p1_S.allFinite()) {
    return InvalidInput("ReachObstacle '" + name + "': axis ends must be finite, got " +
                        VecText(p0_S) + " and " + VecText(p1_S));
  }
  if (!std::isfinite(radius_m) || radius_m < 0) {
    return InvalidInput("ReachObstacle '" + name + "': radius_m must be finite and >= 0, got " +
                        Num(radius_m));
  }
  return Status::Ok();
}

ReachObstacle VerticalCylinder(const std::string& name, const Vec3& p_base_S, double height_m,
                               double radius_m) {
  ReachObstacle o;
  o.name = name;
  o.p0_S = p_base_S;
  o.p1_S = p_base_S + Vec3(0, 0, height_m);
  o.radius_m = radius_m;
  return o;
}

/// Per-cell state, valid for a plan only where its generation is current.
struct CellState {
  uint32_t eval_gen = 0;  ///< evaluated in the plan with this generation
  uint32_t g_gen = 0;     ///< g and parent set in the plan with this generation
  double g = 0;
  double h = 0;
  int32_t parent = -1;
  int16_t direction = -1;
  CellVerdict verdict = CellVerdict::kFree;
};

struct ReachAStar::Workspace {
  std::vector<CellState> cells;
  uint32_t generation = 0;
  std::vector<OpenEntry> open;
  std::vector<PreparedObstacle> obstacles;
  std::array<double, DirectionSet::kMaxDirections> score{};  ///< dot with d_hand per direction
  std::array<double, DirectionSet::kMaxDirections> grasp_score{};

  void Resize(int num_cells) {
    if (cells.size() != static_cast<size_t>(num_cells)) {
      cells.assign(num_cells, CellState{});
      generation = 0;
      open.reserve(num_cells);
    }
    if (++generation == 0) {  // wrapped: every stamp is stale again
      std::fill(cells.begin(), cells.end(), CellState{});
      generation = 1;
    }
  }
};

ReachAStar::ReachAStar() : ws_(std::make_unique<Workspace>()) {}
ReachAStar::~ReachAStar() = default;
ReachAStar::ReachAStar(ReachAStar&&) noexcept = default;
ReachAStar& ReachAStar::operator=(ReachAStar&&) noexcept = default;

namespace {

/// The finger segments at hand position p with lower-arm direction d.
int FingerSegments(const FingerModel& f, const Vec3& p, const Vec3& d,
                   std::array<collision::RoundSegment, kMaxFingers>* out) {
  const Vec3 base = p + f.base_offset_m * d;
  const Vec3 along = f.length_m * d;
  if (f.count == 1 && f.spread_m == 0) {
    (*out)[0] = {base, base + along, f.radius_m};
    return 1;
  }
  Vec3 e1 = d.cross(Vec3::UnitZ());
  e1 = e1.norm() > 1e-9 ? Vec3(e1.normalized()) : Vec3::UnitX();
  const Vec3 e2 = d.cross(e1);
  for (int k = 0; k < f.count; ++k) {
    const double a = 2 * kPi * k / f.count;
    const Vec3 b = base + f.spread_m * (std::cos(a) * e1 + std::sin(a) * e2);
    (*out)[k] = {b, b + along, f.radius_m};
  }
  return f.count;
}

/// Index of the first obstacle a finger at (p, d) meets, or -1.
int FirstCollision(const FingerModel& f, const Vec3& p, const Vec3& d,
                   const std::vector<PreparedObstacle>& obstacles) {
  if (obstacles.empty()) return -1;
  std::array<collision::RoundSegment, kMaxFingers> fingers;
  const int n = FingerSegments(f, p, d, &fingers);
  const double finger_reach = 0.5 * f.length_m + f.radius_m;
  for (int k = 0; k < n; ++k) {
    const collision::RoundSegment& s = fingers[k];
    const Vec3 c = 0.5 * (s.p0 + s.p1);
    for (size_t o = 0; o < obstacles.size(); ++o) {
      const PreparedObstacle& ob = obstacles[o];
      const double r = finger_reach + ob.reach_m;
      if ((c - ob.centre).squaredNorm() >= r * r) continue;  // bounding spheres apart
      if (collision::RoundSegmentsCollide(s, ob.axis)) return static_cast<int>(o);
    }
  }
  return -1;
}

}  // namespace

Status ReachAStar::Plan(const ReachGrid& grid, const ReachQuery& query,
                        const std::vector<ReachObstacle>& obstacles,
                        const ReachAStarOptions& options, ReachPlan* plan) {
  const WallTimer timer;
  plan->failure = ReachFailure::kNone;
  plan->waypoints.clear();
  plan->path_length_m = plan->direction_change = plan->cost = 0;
  plan->nodes_expanded = plan->nodes_evaluated = 0;
  plan->evaluated.clear();
  plan->time_ms = 0;
  const auto fail = [&](ReachFailure why, Status status) {
    plan->failure = why;
    plan->time_ms = timer.ElapsedMs();
    return status;
  };

  // Inputs.
  Status st = options.Check();
  if (st.ok()) st = CheckGrid(grid);
  Vec3 d_hand, d_grasp;
  if (st.ok() && !query.p_hand_S.allFinite()) {
    st = InvalidInput("ReachAStar: query.p_hand_S must be finite, got " + VecText(query.p_hand_S));
  }
  if (st.ok() && !query.p_grasp_S.allFinite()) {
    st =
        InvalidInput("ReachAStar: query.p_grasp_S must be finite, got " + VecText(query.p_grasp_S));
  }
  if (st.ok()) st = UnitOf("d_hand_S", query.d_hand_S, &d_hand);
  if (st.ok()) st = UnitOf("d_grasp_S", query.d_grasp_S, &d_grasp);
  for (size_t o = 0; st.ok() && o < obstacles.size(); ++o) st = obstacles[o].Check();
  if (!st.ok()) return fail(ReachFailure::kInvalidInput, st);

  std::array<int, 3> hand_ijk{}, grasp_ijk{};
  if (!grid.CellOf(query.p_hand_S, &hand_ijk)) {
    return fail(ReachFailure::kHandOutsideGrid,
                NoSolution("ReachAStar: the hand position " + VecText(query.p_hand_S) +
                           " m (S) is outside the reach grid"));
  }
  if (!grid.CellOf(query.p_grasp_S, &grasp_ijk)) {
    return fail(ReachFailure::kGraspOutsideGrid,
                NoSolution("ReachAStar: the grasp position " + VecText(query.p_grasp_S) +
                           " m (S) is outside the reach grid"));
  }

  Workspace& ws = *ws_;
  ws.Resize(grid.num_cells());
  const uint32_t gen = ws.generation;
  const int num_dirs = static_cast<int>(grid.directions_S.size());
  for (int i = 0; i < num_dirs; ++i) {
    ws.score[i] = grid.directions_S[i].dot(d_hand);
    ws.grasp_score[i] = grid.directions_S[i].dot(d_grasp);
  }
  ws.obstacles.clear();
  for (const ReachObstacle& o : obstacles) {
    ws.obstacles.push_back({{o.p0_S, o.p1_S, o.radius_m},
                            0.5 * (o.p0_S + o.p1_S),
                            0.5 * (o.p1_S - o.p0_S).norm() + o.radius_m});
  }

  const int nx = grid.nx, nxy = grid.nx * grid.ny;
  const int hand = grid.Index(hand_ijk[0], hand_ijk[1], hand_ijk[2]);
  const int grasp = grid.Index(grasp_ijk[0], grasp_ijk[1], grasp_ijk[2]);
  const Vec3 p_goal = grid.Centre_S(hand_ijk[0], hand_ijk[1], hand_ijk[2]);
  Vec3 d_goal = Vec3::Zero();  // set when the hand cell is evaluated
  const Vec3 p_grasp = grid.Centre_S(grasp_ijk[0], grasp_ijk[1], grasp_ijk[2]);
  const bool blend = options.direction_reference == DirectionReference::kBlend;

  // Evaluates cell c (the paper's check before the heuristic): reachability,
  // d(x), fingers against obstacles, then h for a free cell. Returns the
  // obstacle hit or -1.
  const auto evaluate = [&](int c, const double* score, bool check_collision) {
    CellState& s = ws.cells[c];
    s.eval_gen = gen;
    if (blend && score == ws.score.data()) {
      // d(x) nearest to the blend of d_grasp and d_hand by the cell's distances.
      const int bi = c % nx, bj = (c / nx) % grid.ny, bk = c / nxy;
      const Vec3 p = grid.Centre_S(bi, bj, bk);
      const double a = (p - p_grasp).norm(), b = (p - p_goal).norm();
      Vec3 ref = b * d_grasp + a * d_hand;
      ref = ref.norm() > 1e-12 ? Vec3(ref.normalized()) : d_hand;
      s.direction = static_cast<int16_t>(NearestInSet(
          grid.cells[c], [&](int i) { return grid.directions_S[i].dot(ref); }, num_dirs));
    } else {
      s.direction = static_cast<int16_t>(NearestInSet(
          grid.cells[c], [score](int i) { return score[i]; }, num_dirs));
    }
    int hit = -1;
    if (s.direction < 0) {
      s.verdict = CellVerdict::kUnreachable;
    } else {
      const int i = c % nx, j = (c / nx) % grid.ny, k = c / nxy;
      const Vec3 p = grid.Centre_S(i, j, k);
      const Vec3& d = grid.directions_S[s.direction];
      hit = check_collision ? FirstCollision(options.fingers, p, d, ws.obstacles) : -1;
      s.verdict = hit >= 0 ? CellVerdict::kCollides : CellVerdict::kFree;
      if (hit < 0) {
        s.h = options.f_h0 * (p - p_goal).norm() + options.f_h1 * (d - d_goal).norm();
      }
    }
    plan->evaluated.push_back({c, s.verdict});
    ++plan->nodes_evaluated;
    return hit;
  };

  // The goal first: d(x_goal) is what every h compares with.
  {
    CellState& s = ws.cells[hand];
    const int hit = evaluate(hand, ws.score.data(), true);
    if (s.verdict == CellVerdict::kUnreachable) {
      return fail(ReachFailure::kHandUnreachable,
                  NoSolution("ReachAStar: the hand " + CellText(grid, hand) + " at " +
                             VecText(query.p_hand_S) + " m has no reachable lower-arm direction"));
    }
    if (hit >= 0) {
      return fail(ReachFailure::kHandCollides,
                  NoSolution("ReachAStar: at the hand " + CellText(grid, hand) +
                             " a finger meets obstacle '" + obstacles[hit].name + "'"));
    }
    d_goal = grid.directions_S[s.direction];
    s.h = 0;
  }
  if (grasp != hand) {
    CellState& s = ws.cells[grasp];
    const int hit = evaluate(grasp, ws.grasp_score.data(), options.check_grasp_collision);
    if (s.verdict == CellVerdict::kUnreachable) {
      return fail(ReachFailure::kGraspUnreachable,
                  NoSolution("ReachAStar: the grasp " + CellText(grid, grasp) + " at " +
                             VecText(query.p_grasp_S) + " m has no reachable lower-arm direction"));
    }
    if (hit >= 0) {
      return fail(ReachFailure::kGraspCollides,
                  NoSolution("ReachAStar: at the grasp " + CellText(grid, grasp) +
                             " a finger meets obstacle '" + obstacles[hit].name + "'"));
    }
  } else {
    // One cell: its single waypoint carries the grasp's direction.
    ws.cells[grasp].direction = static_cast<int16_t>(NearestInSet(
        grid.cells[grasp], [&](int i) { return ws.grasp_score[i]; }, num_dirs));
  }

  // The 26 neighbour steps.
  std::array<Step, 26> steps;
  {
    int n = 0;
    for (int dk = -1; dk <= 1; ++dk) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0 && dk == 0) continue;
          steps[n++] = {di, dj, dk, di + nx * (dj + grid.ny * dk),
                        grid.cell_m * std::sqrt(static_cast<double>(di * di + dj * dj + dk * dk))};
        }
      }
    }
  }

  // A* (re-opening a cell when a cheaper g reaches it: exact for every
  // admissible heuristic; with a consistent one no cell is re-expanded).
  ws.open.clear();
  LaterInOpenSet later;
  {
    CellState& s = ws.cells[grasp];
    s.g_gen = gen;
    s.g = 0;
    s.parent = -1;
    ws.open.push_back({s.h, 0.0, grasp});
  }
  bool found = false;
  while (!ws.open.empty()) {
    std::pop_heap(ws.open.begin(), ws.open.end(), later);
    const OpenEntry top = ws.open.back();
    ws.open.pop_back();
    const CellState& cur = ws.cells[top.cell];
    if (top.g > cur.g) continue;  // a stale entry: the cell was reached cheaper since
    if (top.cell == hand) {
      found = true;
      break;
    }
    if (plan->nodes_expanded >= options.max_expanded_nodes) {
      return fail(ReachFailure::kBudgetExhausted,
                  Timeout("ReachAStar: the node budget of " +
                          std::to_string(options.max_expanded_nodes) + " expansions ran out (" +
                          std::to_string(plan->nodes_evaluated) + " cells evaluated)"));
    }
    ++plan->nodes_expanded;
    const int c = top.cell;
    const int ci = c % nx, cj = (c / nx) % grid.ny, ck = c / nxy;
    const Vec3& d_cur = grid.directions_S[cur.direction];
    const double g_cur = cur.g;
    for (const Step& step : steps) {
      const int ni = ci + step.di, nj = cj + step.dj, nk = ck + step.dk;
      if (!grid.Contains(ni, nj, nk)) continue;
      const int n = c + step.delta;
      CellState& ns = ws.cells[n];
      if (ns.eval_gen != gen) evaluate(n, ws.score.data(), true);
      if (ns.verdict != CellVerdict::kFree) continue;
      const double g = g_cur + options.f_c0 * step.length_m +
                       options.f_c1 * (grid.directions_S[ns.direction] - d_cur).norm();
      if (ns.g_gen == gen && g >= ns.g) continue;
      ns.g_gen = gen;
      ns.g = g;
      ns.parent = c;
      ws.open.push_back({g + ns.h, g, n});
      std::push_heap(ws.open.begin(), ws.open.end(), later);
    }
  }
  if (!found) {
    return fail(ReachFailure::kNoPath,
                NoSolution("ReachAStar: no collision-free path through reachable cells from the "
                           "grasp " +
                           CellText(grid, grasp) + " to the hand " + CellText(grid, hand) + " (" +
                           std::to_string(plan->nodes_expanded) + " cells expanded, " +
                           std::to_string(plan->nodes_evaluated) + " evaluated)"));
  }

  // Waypoints: parents from the hand cell lead back to the grasp cell, which
  // is the order the hand moves in.
  for (int c = hand; c >= 0; c = ws.cells[c].parent) {
    const int i = c % nx, j = (c / nx) % grid.ny, k = c / nxy;
    const int dir = ws.cells[c].direction;
    plan->waypoints.push_back({grid.Centre_S(i, j, k), grid.directions_S[dir], c, dir});
    if (c == grasp) break;
  }
  for (size_t w = 1; w < plan->waypoints.size(); ++w) {
    plan->path_length_m += (plan->waypoints[w].p_S - plan->waypoints[w - 1].p_S).norm();
    plan->direction_change += (plan->waypoints[w].d_S - plan->waypoints[w - 1].d_S).norm();
  }
  plan->cost = options.f_c0 * plan->path_length_m + options.f_c1 * plan->direction_change;
  plan->time_ms = timer.ElapsedMs();
  return Status::Ok();
}

Result<ReachPlan> PlanReach(const ReachGrid& grid, const ReachQuery& query,
                            const std::vector<ReachObstacle>& obstacles,
                            const ReachAStarOptions& options) {
  ReachAStar planner;
  ReachPlan plan;
  AG_RETURN_IF_ERROR(planner.Plan(grid, query, obstacles, options, &plan));
  return plan;
}

}  // namespace autograsp::planning
