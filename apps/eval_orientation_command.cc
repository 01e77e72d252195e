// autograsp eval orientation: paper 002 Sec. 3.3, the orientation estimators
// (image moments, the CNN and optionally a second CNN) on fresh renders; exit
// status 3 if an estimator gave no angle for a sample.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/orientation_suite.h"

namespace autograsp::apps {

Command AddEvalOrientationCommand(CLI::App& eval) {
  struct Settings {
    int samples = 500;
    uint64_t seed = 5000;
    std::string out, weights = "data/orientation_cnn.pt", variant;
    eval::Shard shard;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app =
      eval.add_subcommand("orientation", "orientation estimators (moments, CNN) on fresh renders");
  CLI::App* cmd = command.app;
  cmd->add_option("--samples", s->samples, "number of images");
  cmd->add_option("--seed", s->seed, "image seed (use one no training set used)");
  cmd->add_option("--out", s->out, "output directory")->required();
  cmd->add_option("--weights", s->weights, "the CNN's weights (metrics cnn_*)");
  cmd->add_option("--variant", s->variant, "a second CNN's weights (metrics cnn_variant_*)");
  AddShardOption(cmd, &s->shard);
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::OrientationEvalOptions o;
    o.samples = s->samples;
    o.seed = s->seed;
    o.shard = s->shard;
    o.root_dir = root;
    o.scene.root_dir = root;
    o.cnns = {{"cnn", s->weights}};
    if (!s->variant.empty()) o.cnns.emplace_back("cnn_variant", s->variant);
    // The clock starts now; the run reports its total with its first report.
    auto progress = MakeProgress("samples", 1);
    auto r = eval::RunOrientationEval(o, [&](int done, int total) {
      progress->SetTotal(total);
      progress->Update(done);
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    return WriteReportAndExitStatus(s->out, *r, "samples (an estimator gave no angle)");
  };
  return command;
}

}  // namespace autograsp::apps
