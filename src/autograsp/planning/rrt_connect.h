#pragma once
/// RRT-Connect (Kuffner and LaValle, 2000) in joint space: two trees, from
/// the start and from the goal, each step extending one toward a uniform
/// random sample and then greedily connecting the other to the new node, the
/// trees swapping roles every step. Edges are checked by the
/// ConfigurationChecker (the arm's batch collision checker at its segment
/// resolution). The path found is then shortened by random shortcutting and
/// re-checked. A plan is returned only when solved: never an approximate one.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/configuration_checker.h"

namespace autograsp::planning {

/// Options of PlanRrtConnect.
struct RrtConnectOptions {
  /// Longest tree edge (Euclidean joint distance), rad, > 0.
  double range_rad = 1.0;
  /// Wall-clock budget of the search (shortcutting excluded), s, > 0.
  double time_budget_s = 1.0;
  /// Largest number of tree nodes (both trees), > 0.
  int max_nodes = 200000;
  /// Random partial shortcut attempts on the path found (after the greedy
  /// pass), >= 0.
  int shortcut_attempts = 20;
  /// A partial shortcut is checked only if it would shorten the path by at
  /// least this fraction of its length, [0, 1): smaller gains are not worth
  /// the segment check (most of the shortcutting time went to them).
  double shortcut_min_gain = 0.02;
  uint64_t seed = 1;
  Status Check() const;
};

/// A solved plan.
struct JointPlan {
  std::vector<Eigen::VectorXd> waypoints;  ///< start ... goal, rad; straight segments between
  double length_rad = 0;                   ///< sum of the segments' Euclidean lengths, rad
  double search_s = 0;                     ///< wall time of the search, s
  double shortcut_s = 0;                   ///< wall time of shortcutting, s
  int nodes = 0;                           ///< tree nodes when solved
  int waypoints_before_shortcut = 0;
};

/// Plans from q_start to q_goal. kInvalidInput for bad options, a start or
/// goal of the wrong size or outside the limits or in collision (the message
/// says which and why, DescribeInvalid); kTimeout when the budget or the
/// node limit runs out first (the message gives the node count).
Result<JointPlan> PlanRrtConnect(const ConfigurationChecker& checker,
                                 const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                                 const RrtConnectOptions& options = {});

/// Sum of the Euclidean lengths of a waypoint list's segments, rad.
double PathLength(const std::vector<Eigen::VectorXd>& waypoints);

/// Shortcutting: first greedily (each waypoint joined to the farthest later
/// one it reaches by a valid segment, dropping those between), then
/// `attempts` random partial shortcuts (a point inside one segment joined to a
/// point inside a later one, kept when valid and shorter by at least
/// `min_gain` of the path's length). Returns the number of shortcuts taken.
int ShortcutPath(const ConfigurationChecker& checker, std::vector<Eigen::VectorXd>* waypoints,
                 int attempts, uint64_t seed, double min_gain = 0);

}  // namespace autograsp::planning
