// autograsp robots: the robot packages under models/robots/ and what each has.
#include <cstdio>
#include <string>

#include "apps/commands.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::apps {
namespace {

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& e : v) s += (s.empty() ? "" : " ") + e;
  return s;
}

void PrintPackage(const robot::RobotPackage& p) {
  const robot::RobotDescription& d = p.description;
  std::printf("%s  (%s)\n", d.name.c_str(), p.dir.c_str());
  if (!d.summary.empty()) std::printf("  %s\n", d.summary.c_str());
  const std::string urdf = ", " + std::to_string(p.model.num_geoms()) + " geoms";
  std::printf("  model  %s: %d bodies, %d joints, %d actuators%s; base %s\n", d.model_path.c_str(),
              p.model.num_bodies(), p.model.num_joints(), p.model.num_actuators(), urdf.c_str(),
              d.base.c_str());
  for (const robot::ChainDescription& c : d.chains) {
    const bool manip = c.name == d.manipulator;
    std::printf("  chain  %-12s %s -> %s, %zu joints, %s control%s\n", c.name.c_str(),
                c.base.c_str(), c.tip.c_str(), c.joints.size(), robot::ControlModeName(c.control),
                manip ? ("; manipulator, tool frame " + d.tool_frame).c_str() : "");
    std::printf("         joints %s\n", Joined(c.joints).c_str());
  }
  for (const robot::HandDescription& h : d.hands) {
    if (h.kind == robot::HandKind::kParallelJaw) {
      std::printf("  hand   %-12s parallel jaw on %s, %s control <= %.0f N, opening %.3f-%.3f m\n",
                  h.name.c_str(), h.mount.c_str(), robot::ControlModeName(h.control), h.max_force_N,
                  h.min_opening_m, h.max_opening_m);
    } else {
      std::printf("  hand   %-12s %zu fingers on %s, %s control <= %.0f N%s%s\n", h.name.c_str(),
                  h.fingers.size(), h.mount.c_str(), robot::ControlModeName(h.control),
                  h.max_force_N, h.breakaway ? ", breakaway" : "",
                  h.spread_joint.empty() ? "" : (", spread " + h.spread_joint).c_str());
    }
  }
  for (const robot::CameraDescription& c : d.cameras) {
    std::string roles;
    for (const auto& [role, name] : d.camera_roles) {
      if (name == c.name) roles += (roles.empty() ? "" : ", ") + role;
    }
    std::printf("  camera %-17s on %s, %dx%d%s%s%s\n", c.name.c_str(), c.mount.c_str(), c.width,
                c.height, c.depth ? " + depth" : "",
                c.optical_frame.empty() ? ", mount from calibration only" : "",
                roles.empty() ? "" : ("; " + roles).c_str());
  }
  for (const robot::ForceTorqueSensorDescription& f : d.ft_sensors) {
    std::printf("  F/T    %-12s at %s, %.0f N / %.0f N m\n", f.name.c_str(), f.frame.c_str(),
                f.max_force_N, f.max_torque_Nm);
  }
  for (const robot::TactileArrayDescription& t : d.tactile_arrays) {
    std::printf("  tactile %-11s at %s, %dx%d cells of %.1f mm\n", t.name.c_str(), t.frame.c_str(),
                t.rows, t.cols, t.cell_m * 1e3);
  }
  if (!d.neck.empty()) std::printf("  neck   chain %s\n", d.neck.c_str());
  for (const auto& [chain, named] : d.poses) {
    std::string list;
    for (const auto& [pose, q] : named) list += (list.empty() ? "" : ", ") + pose;
    std::printf("  poses  chain %s: %s\n", chain.c_str(), list.c_str());
  }
}

}  // namespace

Command AddRobotsCommand(CLI::App& app) {
  Command command;
  command.app = app.add_subcommand(
      "robots",
      "list the robot packages (models/robots/<name>/robot.json) with their chains, "
      "hands and sensors");
  auto dir = std::make_shared<std::string>("models/robots");
  command.app->add_option("--dir", *dir, "folder of robot packages (relative to --root)");
  command.run = [dir](const std::string& root) {
    const std::string path = (!dir->empty() && (*dir)[0] == '/') ? *dir : root + "/" + *dir;
    Result<std::vector<std::string>> found = robot::FindRobotPackages(path);
    if (!found.ok()) {
      std::fprintf(stderr, "autograsp: %s\n", found.status().ToString().c_str());
      return 1;
    }
    int failed = 0;
    for (size_t i = 0; i < found->size(); ++i) {
      if (i > 0) std::printf("\n");
      Result<robot::RobotPackage> p = robot::LoadRobotPackage((*found)[i]);
      if (!p.ok()) {
        std::printf("%s: does not load: %s\n", (*found)[i].c_str(), p.status().ToString().c_str());
        ++failed;
        continue;
      }
      PrintPackage(*p);
    }
    if (found->empty()) std::printf("no robot packages in %s\n", path.c_str());
    return failed > 0 ? 1 : 0;
  };
  return command;
}

}  // namespace autograsp::apps
