// Example 3: a collision-free joint-space path. Reads one problem of the
// planning problem set (data/planning/panda_like_seed1.txt: the Panda-like
// arm's ready pose, a pre-grasp goal inside clutter, the clutter as boxes and
// cylinders), plans with RRT-Connect on the arm's sphere model padded by half
// the segment resolution (as `autograsp plan-bench` does), then checks every
// segment of the path again, unpadded, at 1 mm. Exits 1 if no path is found or
// the check fails.
//   03_plan_path [FAMILY [INDEX]]     (default: cage 0, an item inside a ring of bars)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/collision/robot_collision_model.h"
#include "autograsp/common/data_root.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/planning/problem_file.h"
#include "autograsp/planning/rrt_connect.h"
#include "autograsp/robot/robot_package.h"

namespace ag = autograsp;
namespace co = autograsp::collision;
namespace pl = autograsp::planning;

namespace {

int Fail(const ag::Status& s) {
  std::fprintf(stderr, "03_plan_path: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string family = argc > 1 ? argv[1] : "cage";
  const int index = argc > 2 ? std::atoi(argv[2]) : 0;
  const std::string root = ag::DataRoot();

  ag::Result<ag::robot::RobotPackage> package =
      ag::robot::LoadRobotPackage(root + "/models/robots/panda_like");
  if (!package.ok()) return Fail(package.status());
  // The arm's sphere model, and the same padded for planning.
  const pl::ArmCheckOptions plan_resolution = {0.01, 0.05};  // m, rad per checked state
  const pl::ArmCheckOptions validate_resolution = {0.001, 0.01};
  co::CollisionModelOptions padded_options;
  padded_options.padding_m = 0.5 * plan_resolution.max_step_m;
  ag::Result<co::RobotCollisionModel> model = co::ManipulatorCollisionModel(*package);
  if (!model.ok()) return Fail(model.status());
  ag::Result<co::RobotCollisionModel> padded =
      co::ManipulatorCollisionModel(*package, padded_options);
  if (!padded.ok()) return Fail(padded.status());

  ag::Result<std::vector<pl::PlanningProblem>> problems =
      pl::LoadPlanningProblems(root + "/data/planning/panda_like_seed1.txt", model->dof());
  if (!problems.ok()) return Fail(problems.status());
  const pl::PlanningProblem* problem = nullptr;
  for (const pl::PlanningProblem& p : *problems) {
    if (p.family == family && p.index == index) problem = &p;
  }
  if (problem == nullptr) {
    return Fail(ag::NotFound("no problem " + family + " " + std::to_string(index)));
  }

  ag::Result<co::CollisionChecker> scene = co::CollisionChecker::Create(*model, problem->obstacles);
  if (!scene.ok()) return Fail(scene.status());
  ag::Result<co::CollisionChecker> padded_scene =
      co::CollisionChecker::Create(*padded, problem->obstacles);
  if (!padded_scene.ok()) return Fail(padded_scene.status());
  ag::Result<pl::ArmConfigurationChecker> planner_view =
      pl::ArmConfigurationChecker::Create(*padded_scene, plan_resolution);
  if (!planner_view.ok()) return Fail(planner_view.status());
  ag::Result<pl::ArmConfigurationChecker> validator =
      pl::ArmConfigurationChecker::Create(*scene, validate_resolution);
  if (!validator.ok()) return Fail(validator.status());

  std::printf("problem %s %d: %zu obstacles, %d joints, %d robot spheres (%s kernel)\n",
              family.c_str(), index, problem->obstacles.size(), model->dof(), model->num_spheres(),
              scene->batch_kernel());
  std::printf("straight joint-space line from start to goal: %s\n",
              planner_view->MotionValid(problem->start, problem->goal) ? "clear" : "blocked");
  pl::RrtConnectOptions options;
  options.time_budget_s = 5;
  ag::Result<pl::JointPlan> plan =
      pl::PlanRrtConnect(*planner_view, problem->start, problem->goal, options);
  if (!plan.ok()) return Fail(plan.status());
  std::printf(
      "RRT-Connect: %zu waypoints (%d before shortcutting), %.3f rad, %d nodes, "
      "search %.1f ms, shortcut %.1f ms\n",
      plan->waypoints.size(), plan->waypoints_before_shortcut, plan->length_rad, plan->nodes,
      plan->search_s * 1e3, plan->shortcut_s * 1e3);

  // Every waypoint and segment again on the unpadded model, finer.
  bool clear = true;
  for (size_t i = 0; i < plan->waypoints.size(); ++i) {
    if (!validator->StateValid(plan->waypoints[i])) {
      std::printf("waypoint %zu is invalid: %s\n", i,
                  validator->DescribeInvalid(plan->waypoints[i]).c_str());
      clear = false;
    }
    if (i > 0 && !validator->MotionValid(plan->waypoints[i - 1], plan->waypoints[i])) {
      std::printf("segment %zu -> %zu collides\n", i - 1, i);
      clear = false;
    }
  }
  std::printf(
      "path checked at 1 mm: %lld states, %s; start clearance %.3f m, goal clearance "
      "%.3f m\n",
      static_cast<long long>(validator->states_checked()), clear ? "clear" : "COLLIDES",
      scene->Clearance(problem->start), scene->Clearance(problem->goal));
  std::printf("%s\n", clear ? "ok" : "FAILED");
  return clear ? 0 : 1;
}
