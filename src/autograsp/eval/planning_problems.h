#pragma once
/// `autograsp plan-problems`: motion-planning problems in the manner of
/// MotionBenchMaker's (Chamzas et al.) families, for a robot package's
/// manipulator: clutter drawn at random in the base frame B, the start a fixed
/// configuration, the goal an IK solution for a pre-grasp pose of an object
/// inside the clutter that is valid under the arm's collision model
/// (docs/planning.md describes each family). Written in the problem format of
/// planning/problem_file.h.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/problem_file.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {

/// The families, in file order: table_pick, table_under_pick, bookshelf_small,
/// bookshelf_tall, bookshelf_thin, box, cage.
const std::vector<std::string>& PlanningProblemFamilies();

/// Options of GeneratePlanningProblems.
struct PlanningProblemOptions {
  int per_family = 100;               ///< problems per family, >= 1
  uint64_t seed = 1;                  ///< problem i of family f draws from (seed, f, i)
  std::vector<std::string> families;  ///< empty: all of PlanningProblemFamilies()
  /// Start configuration, rad; empty: the Panda's ready pose
  /// (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4) when the arm has 7 joints.
  std::vector<double> start;
  double standoff_m = 0.08;  ///< pre-grasp: tool centre this far short of the grasp, m
  /// Start and goal keep this clearance under the collision model (its spheres
  /// padded by it), m, >= 0: plan-bench plans with spheres padded by half its
  /// 1 cm resolution.
  double clearance_m = 0.005;
  int max_draws = 200;       ///< scenes drawn per problem before giving up, >= 1
  Status Check() const;
};

/// Draws the problems. `progress(done, total)` after each. kInvalidInput for
/// bad options or an unknown family; kNoSolution naming the family and index
/// when max_draws scenes gave no valid start and goal.
Result<std::vector<planning::PlanningProblem>> GeneratePlanningProblems(
    const robot::RobotPackage& package, const PlanningProblemOptions& options,
    const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::eval
