// autograsp train orientation: paper 002 Sec. 3.3, the orientation CNN trained
// on a data set of `autograsp dataset orientation`; writes its weights file.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/progress.h"
#include "autograsp/learning/orientation_cnn_training.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::apps {

Command AddTrainOrientationCommand(CLI::App& train) {
  struct Settings {
    std::string data, out = "data/orientation_cnn.pt", output = "modulo180";
    int epochs = 40, batch = 64, threads = 1, steps = 0;
    uint64_t seed = 1;
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = train.add_subcommand("orientation", "the orientation CNN on a data set");
  CLI::App* cmd = command.app;
  cmd->add_option("--data", s->data, "data set directory (labels.csv, images/)")->required();
  cmd->add_option("--epochs", s->epochs, "passes over the train split");
  cmd->add_option("--seed", s->seed, "seed of the weights, shuffling and augmentation");
  cmd->add_option("--out", s->out, "weights file");
  cmd->add_option("--output", s->output, "head: modulo180 (paper) or vector (cos 2t, sin 2t)");
  cmd->add_option("--batch", s->batch, "batch size");
  cmd->add_option("--threads", s->threads, "libtorch threads (1 = reproducible)");
  cmd->add_option("--max-steps", s->steps, "steps per epoch at most (0 = all)");
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    perception::SetCnnThreads(s->threads);
    learning::OrientationTrainingOptions o;
    auto head = perception::ParseOrientationCnnOutput(s->output);
    if (!head.ok()) return Fail(head.status());
    o.architecture.output = *head;
    o.epochs = s->epochs;
    o.seed = s->seed;
    o.batch_size = s->batch;
    o.max_steps_per_epoch = s->steps;
    auto set = learning::LoadOrientationTrainingSet(ResolvePath(root, s->data));
    if (!set.ok()) return Fail(set.status());
    std::fprintf(stderr, "data: %zu train, %zu val, %zu test (%d skipped: no red blob)\n",
                 set->train.size(), set->val.size(), set->test.size(), set->skipped);
    const std::string out = ResolvePath(root, s->out);
    // Every epoch's line stays (the learning curve); the bar below it shows
    // the rate and the time left on a terminal.
    auto progress = MakeProgress("epochs", s->epochs);
    auto r =
        learning::TrainOrientationCnn(*set, o, out, [&](const learning::OrientationEpochReport& e) {
          char line[200];
          std::snprintf(line, sizeof line,
                        "epoch %4d  loss %10.4f  train ME %7.3f deg  val ME %7.3f deg  val p95 "
                        "%7.3f deg  (%.1f s)",
                        e.epoch, e.train_loss, e.train_mean_error_deg, e.val_mean_error_deg,
                        e.val_p95_error_deg, e.seconds);
          progress->Note(line);
          progress->Update(e.epoch, "val ME " + FormatFixed(e.val_mean_error_deg, 2) + " deg");
        });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    std::printf(
        "trained %s head: best epoch %d, train loss %.4f -> %.4f, test ME %.3f deg, p95 %.3f deg, "
        "%.1f s\n",
        s->output.c_str(), r->best_epoch, r->initial_train_loss, r->final_train_loss,
        r->test_mean_error_deg, r->test_p95_error_deg, r->seconds);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
