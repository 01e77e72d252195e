// autograsp dataset orientation: paper 002 Sec. 3.3, rendered hand-camera
// images of the red object with their orientation labels (images/, labels.csv).
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/progress.h"
#include "autograsp/sim/scenarios/orientation_dataset.h"

namespace autograsp::apps {

Command AddDatasetOrientationCommand(CLI::App& dataset) {
  struct Settings {
    int n = 1000;
    uint64_t seed = 1;
    std::string out;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app =
      dataset.add_subcommand("orientation", "hand-camera images of the red object, labelled");
  CLI::App* cmd = command.app;
  cmd->add_option("--n", s->n, "number of images");
  cmd->add_option("--seed", s->seed, "seed (sample i uses OrientationSampleSeed(seed, i))");
  cmd->add_option("--out", s->out, "output directory (images/, labels.csv)")->required();
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    sim::scenarios::OrientationDatasetOptions o;
    o.num_samples = s->n;
    o.seed = s->seed;
    o.out_dir = s->out;
    o.scene.root_dir = root;
    auto progress = MakeProgress("images", o.num_samples);
    const Status g = sim::scenarios::GenerateOrientationDataset(
        o, [&](int done, int /*total*/) { progress->Update(done); });
    progress->Finish();
    if (!g.ok()) return Fail(g);
    std::printf("wrote %d images and %s/labels.csv\n", s->n, s->out.c_str());
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
