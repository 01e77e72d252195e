// autograsp eval reach-plan: paper 000's Table I rerun (eval/reach_plan_suite.h);
// exit status 3 if a grasp found no grasp rule match or a set found no path.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/reach_plan_suite.h"
#include "autograsp/planning/reachability_map.h"

namespace autograsp::apps {

Command AddEvalReachPlanCommand(CLI::App& eval) {
  struct Settings {
    std::string robot = "nao_like", map, out;
    eval::ReachPlanEvalOptions options;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = eval.add_subcommand(
      "reach-plan", "A* grasp motion plans over the reachability map, Table I's four sets");
  CLI::App* cmd = command.app;
  cmd->add_option("--robot", s->robot, "robot package under models/robots/");
  cmd->add_option("--map", s->map, "reachability map file (default: data/reach/<robot>_arm.reach)");
  cmd->add_option("--grasps", s->options.grasps, "number of mug poses");
  cmd->add_option("--seed", s->options.seed, "seed of the mug poses");
  cmd->add_option_function<std::string>(
         "--direction-reference",
         [s](const std::string& v) {
           if (v == "hand") {
             s->options.direction_reference = planning::DirectionReference::kHand;
           } else if (v == "blend") {
             s->options.direction_reference = planning::DirectionReference::kBlend;
           } else {
             throw CLI::ValidationError("--direction-reference: 'hand' or 'blend', got '" + v +
                                        "'");
           }
         },
         "what a cell's lower-arm direction is nearest to: hand (the arm's current one) or blend "
         "(the grasp's near the grasp, the hand's near the hand; default)")
      ->type_name("hand|blend");
  cmd->add_option("--out", s->out, "output directory")->required();
  command.run = [s](const std::string& root) {
    Result<robot::RobotPackage> package =
        robot::LoadRobotPackage(root + "/models/robots/" + s->robot);
    if (!package.ok()) return Fail(package.status());
    const std::string map_path =
        s->map.empty() ? root + "/data/reach/" + s->robot + "_arm.reach" : s->map;
    auto arm = robot::ChainKinematics(*package, package->description.manipulator);
    if (!arm.ok()) return Fail(arm.status());
    auto map = planning::LoadReachabilityMapFor(map_path, *arm);
    if (!map.ok()) return Fail(map.status());
    if (Status st = CreateDirectories(s->out, "output directory"); !st.ok()) return Fail(st);
    s->options.figure_dir = s->out;
    auto progress = MakeProgress("grasps", s->options.grasps);
    auto r = eval::RunReachPlanEval(*package, *map, s->options,
                                    [&](int done, int) { progress->Update(done); });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    return WriteReportAndExitStatus(s->out, *r, "grasps (no grasp or no path)");
  };
  return command;
}

}  // namespace autograsp::apps
