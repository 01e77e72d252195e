// autograsp reach build: the reachability map of a robot's arm (paper 000,
// section IV-B; planning/reachability_map.h), written to a file the planner
// loads in milliseconds.
#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/common/timer.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::apps {

Command AddReachBuildCommand(CLI::App& reach) {
  struct Settings {
    std::string robot = "nao_like", chain, out;
    planning::ReachabilityMapOptions options;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = reach.add_subcommand(
      "build", "sweep an arm's joints through forward kinematics into a reachability map file");
  CLI::App* cmd = command.app;
  cmd->add_option("--robot", s->robot, "robot package under models/robots/");
  cmd->add_option("--chain", s->chain, "the chain to map (default: the manipulator)");
  cmd->add_option("--out", s->out, "the map file to write")->required();
  cmd->add_option("--cell", s->options.cell_m, "edge of a sub-cube, m");
  cmd->add_option("--directions", s->options.num_directions,
                  "lower-arm directions (Saff-Kuijlaars spiral points)");
  cmd->add_option("--joint-step", s->options.joint_step_deg,
                  "sweep step of every swept joint, deg (the paper: 0.5)");
  cmd->add_option("--swept-joints", s->options.sampled_joints,
                  "joints swept from the chain's root; the rest are held at 0");
  cmd->add_option("--elbow-joint", s->options.elbow_joint,
                  "chain joint (0-based) at the elbow: the lower arm starts at its anchor");
  cmd->add_option("--wrist-joint", s->options.wrist_joint,
                  "chain joint (0-based) at the wrist: the lower arm ends at its anchor");
  cmd->add_option("--half-extent", s->options.half_extent_m,
                  "half edge of the mapped cube about the shoulder, m (0: the arm's reach)");
  command.run = [s](const std::string& root) {
    Result<robot::RobotPackage> package =
        robot::LoadRobotPackage(root + "/models/robots/" + s->robot);
    if (!package.ok()) return Fail(package.status());
    const robot::RobotDescription& d = package->description;
    const std::string chain_name = s->chain.empty() ? d.manipulator : s->chain;
    auto arm = robot::ChainKinematics(*package, chain_name);
    if (!arm.ok()) return Fail(arm.status());
    std::unique_ptr<ProgressReporter> progress;
    const WallTimer timer;
    auto map = planning::BuildReachabilityMap(
        *arm, d.name, chain_name, s->options, [&](int64_t done, int64_t total) {
          const int total_m = static_cast<int>(std::ceil(total / 1e6));
          if (!progress) progress = MakeProgress("M configurations", total_m);
          progress->Update(static_cast<int>(done / 1000000));
        });
    if (progress) progress->Finish();
    if (!map.ok()) return Fail(map.status());
    if (Status st = planning::SaveReachabilityMap(*map, s->out); !st.ok()) return Fail(st);
    int counts[4] = {0, 0, 0, 0};
    for (planning::ReachQuality q : map->quality) ++counts[static_cast<int>(q)];
    std::printf("%s: %s chain '%s', %lld configurations in %.1f s\n", s->out.c_str(),
                d.name.c_str(), chain_name.c_str(), static_cast<long long>(map->samples),
                timer.ElapsedMs() / 1000);
    std::printf("  %d x %d x %d cells of %.3f m, %d reachable: %d well, %d less well, %d badly\n",
                map->grid.nx, map->grid.ny, map->grid.nz, map->grid.cell_m, map->reachable_cells(),
                counts[3], counts[2], counts[1]);
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
