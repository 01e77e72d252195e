// autograsp eval ik: the manipulator's IK on random reachable targets
// (eval/ik_suite.h); exit status 3 if a target was not solved.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/ik_suite.h"

namespace autograsp::apps {

Command AddEvalIkCommand(CLI::App& eval) {
  struct Settings {
    std::string robot = "panda_like", out;
    eval::IkEvalOptions options;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = eval.add_subcommand("ik", "inverse kinematics on random reachable tool poses");
  CLI::App* cmd = command.app;
  cmd->add_option("--robot", s->robot, "robot package under models/robots/");
  cmd->add_option("--samples", s->options.samples, "number of targets");
  cmd->add_option("--seed", s->options.seed, "seed of the targets");
  cmd->add_option("--restarts", s->options.ik.restarts,
                  "random restarts after the home seed fails");
  cmd->add_option_function<std::string>(
      "--solver",
      [s](const std::string& name) {
        Result<robot::IkSolverKind> k = robot::ParseIkSolver(name);
        if (!k.ok()) throw CLI::ValidationError(k.status().message());
        s->options.ik.solver = *k;
        s->options.redundancy_options.ik.solver = *k;
      },
      "local solver: dls (damped least squares), sqp (NLopt SLSQP) or race (both, "
      "alternating; default)");
  cmd->add_flag("--redundancy", s->options.redundancy,
                "resolve the redundancy by sampling the third joint (200 values) and scoring "
                "each solution (seed distance, joint-limit distance, manipulability)");
  cmd->add_option("--redundancy-samples", s->options.redundancy_options.samples,
                  "values of the redundant joint with --redundancy");
  cmd->add_option("--out", s->out, "output directory")->required();
  command.run = [s](const std::string& root) {
    Result<robot::RobotPackage> package =
        robot::LoadRobotPackage(root + "/models/robots/" + s->robot);
    if (!package.ok()) return Fail(package.status());
    auto progress = MakeProgress("targets", s->options.samples);
    auto r = eval::RunIkEval(*package, s->options, [&](int done, int) { progress->Update(done); });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    return WriteReportAndExitStatus(s->out, *r, "targets (no IK solution)");
  };
  return command;
}

}  // namespace autograsp::apps
