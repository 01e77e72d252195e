// autograsp eval mug-convergence: paper 000 Fig. 9, the local search's
// convergence against its start offset; exit status 3 if a try did not converge.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "apps/mug_eval_options.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/mug_convergence.h"

namespace autograsp::apps {

Command AddEvalMugConvergenceCommand(CLI::App& eval) {
  struct Settings {
    uint64_t seed = 1;
    int per_cell = 20;
    std::string out;
    std::string calibration = eval::MugConvergenceOptions{}.calibration;
    eval::Shard shard;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = eval.add_subcommand("mug-convergence",
                                    "paper 000 Fig. 9: local search convergence vs start offset");
  CLI::App* cmd = command.app;
  cmd->add_option("--seed", s->seed, "seed of the true poses and perturbations");
  cmd->add_option("--out", s->out, "output directory")->required();
  cmd->add_option("--trials-per-cell", s->per_cell, "tries per (angle, offset) cell");
  cmd->add_option("--calibration", s->calibration, kHeadCalibrationHelp);
  AddShardOption(cmd, &s->shard);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::MugConvergenceOptions mo;
    mo.seed = s->seed;
    mo.root_dir = root;
    mo.trials_per_cell = s->per_cell;
    mo.calibration = s->calibration;
    mo.shard = s->shard;
    // The clock starts now; the run reports its total with its first report.
    auto progress = MakeProgress("tries", 1);
    auto r = eval::RunMugConvergence(mo, [&](int done, int total) {
      progress->SetTotal(total);
      progress->Update(done);
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    const Status w = eval::WriteMugConvergence(s->out, *r, mo.cup_diameter_m);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", eval::SummaryJson(r->report).c_str());
    std::printf("convergence at %.3f diameters (angles <= %.0f deg): %.3f\n",
                r->summary_offset_diameter, mo.summary_max_angle_deg,
                r->convergence_at_half_diameter);
    std::printf(
        "wrote %s/convergence.csv, convergence.png, summary.json, summary.png, trials.jsonl\n",
        s->out.c_str());
    return TrialsExitStatus(r->report.trials, "tries (not converged)");
  };
  return command;
}

}  // namespace autograsp::apps
