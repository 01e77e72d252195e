#pragma once
/// Motion-planning problems in a plain text format that other tools can
/// write (docs/planning.md). One problem:
///
///   P <family> <index> <n_obstacles>
///   S <q1> ... <qn>                                          start, rad
///   G <q1> ... <qn>                                          goal, rad
///   O box <x> <y> <z> <roll> <pitch> <yaw> <sx> <sy> <sz>    full side lengths, m
///   O cylinder <x> <y> <z> <roll> <pitch> <yaw> <height> <radius>   axis along local z
///   O sphere <x> <y> <z> <roll> <pitch> <yaw> <radius>
///
/// then the next P. Poses: the primitive's centre in the robot base frame B,
/// rotation Rz(yaw) Ry(pitch) Rx(roll) (URDF rpy), m and rad. Blank lines and
/// lines starting with '#' are ignored. Exactly n_obstacles O lines, one S and
/// one G per problem, in any order after its P.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autograsp/collision/shapes.h"
#include "autograsp/common/status.h"

namespace autograsp::planning {

struct PlanningProblem {
  std::string family;  ///< e.g. "table_pick"
  int index = 0;
  Eigen::VectorXd start, goal;  ///< rad
  std::vector<collision::Obstacle> obstacles;
  int line = 0;  ///< line of its P record in the file it came from
};

/// Parses problems for a `dof`-joint arm. kInvalidInput "<source>:<line>:
/// problem" for anything malformed: an unknown record or shape, a wrong count
/// of numbers, a non-finite number, a size <= 0, a record before any P, a
/// missing or repeated S or G, an obstacle count that differs from the P line.
Result<std::vector<PlanningProblem>> ParsePlanningProblems(const std::string& text,
                                                           const std::string& source_name, int dof);
/// Reads and parses a file (kNotFound when it cannot be read).
Result<std::vector<PlanningProblem>> LoadPlanningProblems(const std::string& path, int dof);
/// The problems in the format above (17 significant digits: reading them
/// back gives the same numbers). kInvalidInput for a capsule obstacle, which
/// the format has no record for.
Result<std::string> FormatPlanningProblems(const std::vector<PlanningProblem>& problems);

}  // namespace autograsp::planning
