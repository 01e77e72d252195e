// autograsp plan-problems: MotionBenchMaker-like planning problems for a
// robot package's manipulator (eval/planning_problems.h), in the problem file
// format of planning/problem_file.h.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/planning_problems.h"

namespace autograsp::apps {

Command AddPlanProblemsCommand(CLI::App& app) {
  struct Settings {
    std::string robot = "panda_like", out;
    eval::PlanningProblemOptions options;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = app.add_subcommand(
      "plan-problems",
      "draw motion-planning problems (table_pick, table_under_pick, bookshelf_small, "
      "bookshelf_tall, bookshelf_thin, box, cage) for a robot's arm");
  CLI::App* cmd = command.app;
  cmd->add_option("--robot", s->robot, "robot package under models/robots/");
  cmd->add_option("--per-family", s->options.per_family, "problems per family");
  cmd->add_option("--seed", s->options.seed, "seed of the scenes and goals");
  cmd->add_option("--families", s->options.families, "families to draw (default: all)")
      ->delimiter(',');
  cmd->add_option("--out", s->out, "problem file to write")->required();
  command.run = [s](const std::string& root) {
    Result<robot::RobotPackage> package =
        robot::LoadRobotPackage(root + "/models/robots/" + s->robot);
    if (!package.ok()) return Fail(package.status());
    auto progress = MakeProgress("problems", 1);
    auto problems = eval::GeneratePlanningProblems(*package, s->options, [&](int done, int total) {
      progress->SetTotal(total);
      progress->Update(done);
    });
    progress->Finish();
    if (!problems.ok()) return Fail(problems.status());
    Result<std::string> text = planning::FormatPlanningProblems(*problems);
    if (!text.ok()) return Fail(text.status());
    const std::string header = "# autograsp plan-problems --robot " + s->robot + " --per-family " +
                               std::to_string(s->options.per_family) + " --seed " +
                               std::to_string(s->options.seed) + "\n";
    const Status w = WriteFileAtomic(s->out, header + *text);
    if (!w.ok()) return Fail(w);
    std::printf("wrote %zu problems to %s\n", problems->size(), s->out.c_str());
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
