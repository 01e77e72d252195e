#pragma once
/// `autograsp eval reach-plan`: paper 000's planner experiment (section V-B,
/// Table I) rerun. Grasp i draws a mug pose from (seed, i): upright on the
/// table top in front of the robot (x, y uniform in the region, yaw uniform;
/// redrawn while it would stand where the hand is at home, standing, or no
/// grasp rule matches the reachability map at any shoulder pose: "within
/// reach of some shoulder pose"; metric mug_draws), takes as the grasp the
/// best rule match (grasp_rules.h) that set 1 finds a path to, trying up to
/// max_grasp_attempts matches in rank order (metric grasp_attempts), and plans with A*
/// (reach_astar.h) from the grasp to the hand at its home configuration, with each of Table I's
/// four parameter sets, first with the mug as the only obstacle and then with an extra upright
/// cylinder halfway between the hand and the mug.
///
/// Written in the eval schema: one trial per grasp; success = a grasp matched
/// and all four sets found a path without the extra obstacle. Timings
/// plan_set1 .. plan_set4 (thread CPU time of one plan, ms) and, with the
/// obstacle, plan_obstacle_set1 ..; metrics per set: nodes_expanded_setK,
/// nodes_evaluated_setK, path_length_setK_m, and with the obstacle
/// obstacle_solved_setK (1 or 0) and the same counts; grasp_quality (1..3),
/// mug_x_m and mug_y_m (B), grasp_rule (index into MugGraspRules) and
/// shoulder_pose (index into ShoulderPoses, sorted by name).
/// followed_set1 (1 or 0): whether the arm's IK follows set 1's smoothed
/// path from home (planning/arm_path_follow.h; the path's ends moved to the
/// exact hand and grasp positions), with follow_direction_error_deg_set1, the
/// largest lower-arm direction error along it, when it does.
/// The baseline for the timings, measured in the same run on the same
/// queries: plan_dijkstra, set 1's costs with no heuristic (and
/// nodes_expanded_dijkstra).
/// Ground truth is not involved: the mug pose is the planner's input as the
/// detector would give it. The fingers are two segments beside the lower
/// arm's axis, opened around the mug (FingerModel count 2), the table is not
/// an obstacle (the paper's planner knows only cylinders) and the legs are
/// below the table top.
#include <cstdint>
#include <functional>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/planning/reach_astar.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {

struct ReachPlanEvalOptions {
  int grasps = 200;  ///< >= 1
  uint64_t seed = 1;
  /// The mug's region in B, m (x forward, y left), on the table top at
  /// table_top_z_m (nao_mug scene: 0.28 m in W, the pelvis 0.248 m up).
  double x_min_m = 0.08, x_max_m = 0.28, y_min_m = -0.26, y_max_m = 0.04;
  double table_top_z_m = 0.032;
  double mug_radius_m = 0.0375;  ///< paper 000's cup: 95 x 75 mm
  double mug_height_m = 0.095;
  int max_grasp_attempts = 5;        ///< rule matches tried in rank order, >= 1
  double obstacle_radius_m = 0.015;  ///< the extra cylinder
  double obstacle_height_m = 0.15;
  planning::FingerModel fingers;  ///< two fingers opened around the mug (set in the constructor)
  /// d(x) of the plans (reach_astar.h): kBlend, so that the fingers come in
  /// along the grasp's direction near the mug.
  planning::DirectionReference direction_reference = planning::DirectionReference::kBlend;
  /// Writes reach_plan.png (evaluated cells and paths of every set, Fig.
  /// 10/11-like) for the first grasp with a path into this folder if not empty.
  std::string figure_dir;
  ReachPlanEvalOptions();
  Status Check() const;
};

/// Runs the eval (suite "reach-plan") on `package`'s arm with `map`.
/// `progress(done, total)` after each grasp.
Result<SuiteReport> RunReachPlanEval(const robot::RobotPackage& package,
                                     const planning::ReachabilityMap& map,
                                     const ReachPlanEvalOptions& options,
                                     const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::eval
