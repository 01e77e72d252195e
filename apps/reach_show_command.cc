// autograsp reach show: a reachability map file drawn like paper 000's Fig. 4
// (eval/reach_figure.h), with its contents summarized.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/reach_figure.h"
#include "autograsp/planning/reachability_map.h"

namespace autograsp::apps {

Command AddReachShowCommand(CLI::App& reach) {
  struct Settings {
    std::string map, out;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = reach.add_subcommand("show", "draw a reachability map (cells by how well reached)");
  CLI::App* cmd = command.app;
  cmd->add_option("--map", s->map, "the map file (autograsp reach build)")->required();
  cmd->add_option("--out", s->out, "the PNG to write")->required();
  command.run = [s](const std::string&) {
    const WallTimer timer;
    auto map = planning::LoadReachabilityMap(s->map);
    const double load_ms = timer.ElapsedMs();
    if (!map.ok()) return Fail(map.status());
    if (Status st = eval::WriteReachabilityFigure(*map, s->out); !st.ok()) return Fail(st);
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
