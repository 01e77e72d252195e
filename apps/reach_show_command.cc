// autograsp reach show: a reachability map file drawn like paper 000's Fig. 4
// (eval/reach_figure.h), with its contents summarized.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/reach_figure.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/planning/shoulder_poses.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::apps {

Command AddReachShowCommand(CLI::App& reach) {
  struct Settings {
    std::string map, out;
    bool union_over_poses = true;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = reach.add_subcommand("show", "draw a reachability map (cells by how well reached)");
  CLI::App* cmd = command.app;
  cmd->add_option("--map", s->map, "the map file (autograsp reach build)")->required();
  cmd->add_option("--out", s->out, "the PNG to write")->required();
  cmd->add_flag("!--no-poses", s->union_over_poses,
                "leave out the union over the robot's shoulder poses (Fig. 4 right)");
  command.run = [s](const std::string& root) {
    const WallTimer timer;
    auto map = planning::LoadReachabilityMap(s->map);
    const double load_ms = timer.ElapsedMs();
    if (!map.ok()) return Fail(map.status());
    // The union over the shoulder poses of the robot the map was built for,
    // checked against that robot.
    std::vector<planning::ShoulderPose> poses;
    if (s->union_over_poses) {
      auto package = robot::LoadRobotPackage(root + "/models/robots/" + map->robot);
      if (!package.ok()) return Fail(package.status());
      auto arm = robot::ChainKinematics(*package, map->chain);
      if (!arm.ok()) return Fail(arm.status());
      if (Status st = planning::CheckReachabilityMapFor(*map, *arm, s->map); !st.ok())
        return Fail(st);
      auto sp = planning::ShoulderPoses(*package, *map);
      if (!sp.ok()) return Fail(sp.status());
      poses = std::move(sp).value();
    }
    if (Status st = eval::WriteReachabilityFigure(*map, poses, s->out); !st.ok()) return Fail(st);
    std::printf("%s: %s chain '%s' (tip %s), loaded in %.1f ms\n", s->map.c_str(),
                map->robot.c_str(), map->chain.c_str(), map->tip_frame.c_str(), load_ms);
    std::printf(
        "  %d x %d x %d cells of %.3f m, %d reachable, %d directions, %lld configurations "
        "swept at %.2f deg\n",
        map->grid.nx, map->grid.ny, map->grid.nz, map->grid.cell_m, map->reachable_cells(),
        static_cast<int>(map->grid.directions_S.size()), static_cast<long long>(map->samples),
        map->options.joint_step_deg);
    std::printf("wrote %s\n", s->out.c_str());
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
