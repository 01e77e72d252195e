#pragma once
/// The grasp motion planner of paper 000 ("Grab a Mug - Object Detection and
/// Grasp Motion Planning with the Nao Robot", section IV-D, Table I): A* over
/// the 3D cells of a reachability map (ReachGrid), 26-connected, from the grasp
/// cell to the current hand cell, rejecting cells that are unreachable or whose
/// fingers meet an obstacle cylinder. docs/planning.md has the derivations.
///
/// Frames and units: everything is in the shoulder frame S of the grid
/// (reach_grid.h; z up, as every autograsp frame), metres. Lower-arm
/// directions are unit vectors (elbow to wrist) in S; the difference of two is
/// their chord |d - d'| (in [0, 2], no unit).
///
/// Search direction. As in the paper ("evaluate nodes starting with the goal
/// node (grasp pose) in order to find a path to the current hand pose"), the
/// search starts at the grasp cell and its target (x_goal of eq. 7-8) is the
/// cell of the current hand. The waypoints are returned in the order the hand
/// moves: from the current hand cell to the grasp cell.
///
/// The lower-arm direction of a cell, d(x). A cell holds a set of reachable
/// directions, but eq. 8 and 11 need one direction per node. The planner
/// searches the 3D grid (the paper: "initially only uses the 3D area grid"), so
/// d(x) must be a function of the cell alone, not of the path into it:
///  - for every cell but the grasp cell, d(x) is the reachable direction of x
///    nearest (by chord, ties to the lower index) to the current lower-arm
///    direction d_hand (ReachQuery::d_hand_S); so d(x_goal) is the hand cell's
///    direction nearest to the arm's actual one;
///  - for the grasp cell (the search's start) d(x) is its reachable direction
///    nearest to the grasp's own direction (ReachQuery::d_grasp_S), the one
///    grasp selection chose.
/// Why nearest to d_hand: d_hand is the reference eq. 8 compares every node
/// with (d(x_goal)), and choosing d(x) as the reachable direction minimizing
/// |d(x) - d(x_goal)| gives each cell its best rating under eq. 8, the paper's
/// "nodes with more suitable lower arm directions are rated better". A
/// path-dependent choice (nearest to the predecessor's direction) would make
/// the node a (cell, direction) pair, the 6D search the paper avoids, and
/// would break A*'s guarantees on the 3D graph. With d(x) per cell the search
/// graph is fixed: cells, 26-neighbour edges of cost (eq. 9-11)
///   c(x, y) = f_c0 |x - y| + f_c1 |d(x) - d(y)|,
/// heuristic (eq. 6-8)
///   h(x) = f_h0 |x - x_goal| + f_h1 |d(x) - d(x_goal)|,
/// with x the cell centres. When f_h0 <= f_c0 and f_h1 <= f_c1 the heuristic
/// is consistent (triangle inequality on both terms), and the plan is a
/// cheapest path of that graph (tested against Dijkstra). With f_c0 = f_c1 = 0
/// (Table I sets 3 and 4) every g is 0 and the search is greedy best-first on
/// h, as the paper says.
///
/// Checks before the heuristic (the paper: "nodes are checked for
/// reachability and obstacle collision in order to calculate the heuristics
/// only for verified nodes"): the first time a cell is generated in a plan it
/// is evaluated: an empty DirectionSet rejects it, otherwise d(x) is found and
/// every finger segment at (centre, d(x)) is tested against every obstacle
/// (collision::RoundSegmentsCollide: distance of the axis segments below the
/// sum of the radii); only a free cell gets h and enters the open set.
///
/// Speed: ReachAStar keeps its per-cell state between plans and marks it with
/// generation counters, so a plan allocates nothing once the buffers (sized for
/// the grid on the first plan) and the caller's ReachPlan have grown.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/reach_grid.h"

namespace autograsp::planning {

/// The four parameter sets of the paper's Table I, (f_c0, f_c1, f_h0, f_h1).
enum class ReachCostPreset {
  kSet1Homogeneous,  ///< (1, 0.5, 1, 0.5): admissible; short paths with homogeneous directions
  kSet2Distance,     ///< (1, 0, 1, 0): admissible; shortest paths, directions ignored
  kSet3GreedyHomogeneous,  ///< (0, 0, 1, 1): greedy on distance and direction to the goal
  kSet4GreedyDistance,     ///< (0, 0, 1, 0): greedy on distance to the goal
};

/// Stable lowercase name: "set1_homogeneous", "set2_distance",
/// "set3_greedy_homogeneous", "set4_greedy_distance".
const char* ReachCostPresetName(ReachCostPreset preset);

/// The fingers as the planner sees them (paper 000, IV-D2: segments with a
/// radius, computed per node from the hand position and d(x)). Each finger is
/// a segment parallel to d(x) starting base_offset_m along d(x) from the hand
/// position (the cell centre, the palm) and length_m long. The default is one
/// segment on the lower-arm axis standing for Nao's three fingers (about 6 cm
/// long; 1 cm radius); count > 1 spreads `count` segments evenly on a circle
/// of radius spread_m about the axis, the first towards e1 = unit(d x z_S)
/// (x_S when d is parallel to z_S), e2 = d x e1: a fixed roll, since the planner
/// ignores the wrist angle as the paper does.
struct FingerModel {
  double base_offset_m = 0.0;  ///< hand position to the fingers' base, along d(x), m
  double length_m = 0.06;      ///< finger length, m (>= 0)
  double radius_m = 0.01;      ///< finger radius, m (>= 0)
  int count = 1;               ///< number of finger segments, 1..8
  double spread_m = 0.0;       ///< distance of the finger axes from the lower-arm axis, m (>= 0)
};

/// What d(x) is nearest to (the file comment). kHand: the current lower-arm
/// direction d_hand for every cell but the grasp cell. kBlend: for a cell at
/// distances a from the grasp cell's centre and b from the hand cell's, the
/// unit vector along (b d_grasp + a d_hand) / (a + b) (d_hand where that sum
/// vanishes): cells near the grasp take the grasp's direction, cells near the
/// hand the hand's. Both are functions of the cell alone, so the search graph
/// is fixed and A*'s guarantees hold. kBlend lets the fingers come in along
/// the grasp's direction where the object is (with kHand, the cells beside an
/// object point the fingers the way the hand points now, often into it).
enum class DirectionReference { kHand, kBlend };

/// Options of ReachAStar::Plan.
struct ReachAStarOptions {
  double f_c0 = 1.0;  ///< eq. 9: weight of the path length c_0, per m
  double f_c1 = 0.5;  ///< eq. 9: weight of the summed direction chords c_1
  double f_h0 = 1.0;  ///< eq. 6: weight of the distance to the goal h_0, per m
  double f_h1 = 0.5;  ///< eq. 6: weight of the direction chord to the goal's h_1
  FingerModel fingers;
  DirectionReference direction_reference = DirectionReference::kHand;
  /// Node budget: the plan fails with kTimeout (ReachFailure::kBudgetExhausted)
  /// after this many expansions (> 0).
  int max_expanded_nodes = 200000;
  /// Whether the grasp cell's fingers are tested too. Off by default: at the
  /// grasp the fingers embrace the object, which is itself an obstacle.
  bool check_grasp_collision = false;

  /// Table I's set `preset`; every other field at its default.
  static ReachAStarOptions Preset(ReachCostPreset preset);
  /// f_h0 <= f_c0 and f_h1 <= f_c1: the plan is a cheapest path.
  bool Admissible() const { return f_h0 <= f_c0 && f_h1 <= f_c1; }
  /// kInvalidInput naming the field: a factor negative or not finite, all four
  /// zero, a finger size negative or not finite, count outside 1..8, or a
  /// budget <= 0.
  Status Check() const;
};

/// An obstacle cylinder in S (the object, a leg, anything else): the axis
/// segment p0_S -> p1_S and the radius, m. Tested as the paper does: by the
/// distance to the axis segment, so its ends count as rounded.
struct ReachObstacle {
  std::string name;
  Vec3 p0_S = Vec3::Zero();
  Vec3 p1_S = Vec3::Zero();
  double radius_m = 0;
  /// kInvalidInput naming the obstacle: a non-finite end or a negative or
  /// non-finite radius.
  Status Check() const;
};

/// An upright cylinder (axis along z_S) standing on p_base_S, height_m tall, m.
ReachObstacle VerticalCylinder(const std::string& name, const Vec3& p_base_S, double height_m,
                               double radius_m);

/// What a plan is asked: where the hand is and where it is to grasp, in S.
struct ReachQuery {
  Vec3 p_hand_S = Vec3::Zero();    ///< current hand position, m: the search's goal
  Vec3 d_hand_S = Vec3::UnitX();   ///< current lower-arm direction (normalized on use)
  Vec3 p_grasp_S = Vec3::Zero();   ///< the grasp's hand position, m: the search's start
  Vec3 d_grasp_S = Vec3::UnitX();  ///< the grasp's lower-arm direction (normalized on use)
};

/// Why a plan failed (kNone on success).
enum class ReachFailure {
  kNone,
  kInvalidInput,      ///< options, grid, query or obstacles malformed (kInvalidInput)
  kHandOutsideGrid,   ///< p_hand_S is not in any cell (kNoSolution)
  kGraspOutsideGrid,  ///< p_grasp_S is not in any cell (kNoSolution)
  kHandUnreachable,   ///< the hand cell has no reachable direction (kNoSolution)
  kGraspUnreachable,  ///< the grasp cell has no reachable direction (kNoSolution)
  kHandCollides,      ///< the hand cell's fingers meet an obstacle (kNoSolution)
  kGraspCollides,     ///< only with check_grasp_collision (kNoSolution)
  kNoPath,            ///< the open set emptied: no free path (kNoSolution)
  kBudgetExhausted,   ///< max_expanded_nodes reached (kTimeout)
};

/// Stable lowercase name, e.g. "no_path".
const char* ReachFailureName(ReachFailure failure);

/// One waypoint: a cell centre and the cell's d(x).
struct ReachWaypoint {
  Vec3 p_S = Vec3::Zero();   ///< cell centre, m, S
  Vec3 d_S = Vec3::UnitX();  ///< d(x): directions_S[direction], unit, S
  int cell = -1;             ///< index into ReachGrid::cells
  int direction = -1;        ///< index into ReachGrid::directions_S
};

/// How a cell fared when it was evaluated.
enum class CellVerdict : uint8_t {
  kFree,         ///< reachable and collision-free: it got a heuristic
  kUnreachable,  ///< empty DirectionSet
  kCollides,     ///< a finger meets an obstacle at (centre, d(x))
};

/// A cell evaluated during a plan (for figures like the paper's Fig. 10, 11).
struct EvaluatedCell {
  int32_t cell = -1;
  CellVerdict verdict = CellVerdict::kFree;
};

/// A plan and its diagnostics. Filled on failure too (the counts and
/// evaluated cells up to the failure; no waypoints).
struct ReachPlan {
  ReachFailure failure = ReachFailure::kNone;
  /// From the current hand cell to the grasp cell (one waypoint when they are
  /// the same cell, with the grasp's direction).
  std::vector<ReachWaypoint> waypoints;
  double path_length_m = 0;              ///< c_0 of the path: sum of |x_k - x_(k-1)|, m
  double direction_change = 0;           ///< c_1 of the path: sum of |d(x_k) - d(x_(k-1))|
  double cost = 0;                       ///< c_sigma = f_c0 c_0 + f_c1 c_1 (eq. 9)
  int nodes_expanded = 0;                ///< pops of the open set that were expanded
  int nodes_evaluated = 0;               ///< cells checked (reachability, collision)
  std::vector<EvaluatedCell> evaluated;  ///< in the order they were checked
  double time_ms = 0;                    ///< wall time of the plan, ms
};

/// The planner with its reusable workspace (per-cell state with generation
/// counters, the open set's heap). The grid is passed to every plan and may
/// change between plans; a differently sized grid re-sizes the workspace. Not
/// thread-safe: one planner per thread.
class ReachAStar {
 public:
  ReachAStar();
  ~ReachAStar();
  ReachAStar(ReachAStar&&) noexcept;
  ReachAStar& operator=(ReachAStar&&) noexcept;

  /// Plans from query.p_grasp_S's cell to query.p_hand_S's cell through
  /// `grid` around `obstacles` (see the file comment). Fills *plan (cleared
  /// first; its vectors keep their capacity). Returns ok, or the failure with
  /// a message naming it (plan->failure says which): kInvalidInput for bad
  /// options, a malformed grid, a non-finite or zero query vector, a bad
  /// obstacle; kNoSolution when the hand or grasp is outside the grid or in a
  /// cell without reachable directions, when the hand cell collides, or when no
  /// path exists; kTimeout when the node budget ran out.
  Status Plan(const ReachGrid& grid, const ReachQuery& query,
              const std::vector<ReachObstacle>& obstacles, const ReachAStarOptions& options,
              ReachPlan* plan);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
};

/// One plan with a fresh planner (allocates its workspace): the plan, or the
/// error ReachAStar::Plan returned.
Result<ReachPlan> PlanReach(const ReachGrid& grid, const ReachQuery& query,
                            const std::vector<ReachObstacle>& obstacles,
                            const ReachAStarOptions& options);

}  // namespace autograsp::planning
