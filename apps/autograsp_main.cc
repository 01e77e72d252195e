// The autograsp command line: main registers the subcommands (apps/commands.h,
// one file each) and runs the one given.
//   autograsp robots [--dir DIR]
//   autograsp calibrate stereo --seed S [--robot NAME] [--scene FILE] [--out FILE]
//   autograsp calibrate hand-eye --seed S [--robot NAME] [--scene FILE] [--out FILE]
//   autograsp calibrate stereo-head [--seed S] [--views N] [--out FILE]
//   autograsp run pick-place --seed S [--robot NAME] [--scene FILE] [--record DIR [--video]]
//     [--calibration FILE]
//   autograsp eval pick-place --trials N --seed S --out DIR [--robot NAME] [--scene FILE]
//     [--record DIR [--record-trials I,J] [--video]]
//   autograsp view DIR
//   autograsp eval mug-convergence --seed S --out DIR [--trials-per-cell N]
//   autograsp eval mug-detect --images N --seed S --out DIR [--save-images]
//   autograsp eval mug-track --sequences N --seed S --out DIR [--frames F] [--speed MM]
//   autograsp eval orientation --samples N --seed S --out DIR [--weights FILE] [--variant FILE]
//   (every eval suite also takes --shard I/N)
//   autograsp sweep pick-place --param NAME --values A,B,C --trials N --seed S --out DIR
//   autograsp report merge --out DIR SHARD_DIR...
//   autograsp dataset orientation --n N --seed S --out DIR
//   autograsp train orientation --data DIR --epochs E --seed S --out FILE [--output
//   modulo180|vector]
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "autograsp/common/data_root.h"

namespace apps = autograsp::apps;

int main(int argc, char** argv) {
  CLI::App app{"autograsp: autonomous vision-guided grasping (MuJoCo world, C++ stack)"};
  app.require_subcommand(1);
  std::string root = autograsp::DataRoot();
  app.add_option("--root", root,
                 "data directory (models/, tasks/, data/); default: $AUTOGRASP_DATA_DIR, else the "
                 "source tree, else the installed share/autograsp");
  std::vector<apps::Command> commands;
  commands.push_back(apps::AddRobotsCommand(app));
  commands.push_back(apps::AddViewCommand(app));
  commands.push_back(apps::AddPlanProblemsCommand(app));
  commands.push_back(apps::AddPlanBenchCommand(app));

  CLI::App* calibrate = app.add_subcommand("calibrate", "calibrate sensors");
  calibrate->require_subcommand(1);
  commands.push_back(apps::AddCalibrateStereoCommand(*calibrate));
  commands.push_back(apps::AddCalibrateHandEyeCommand(*calibrate));
  commands.push_back(apps::AddCalibrateStereoHeadCommand(*calibrate));

  CLI::App* run = app.add_subcommand("run", "run one trial");
  run->require_subcommand(1);
  commands.push_back(apps::AddRunPickPlaceCommand(*run));

  CLI::App* eval = app.add_subcommand("eval", "run a scored suite of trials");
  eval->require_subcommand(1);
  commands.push_back(apps::AddEvalPickPlaceCommand(*eval));
  commands.push_back(apps::AddEvalMugConvergenceCommand(*eval));
  commands.push_back(apps::AddEvalMugDetectCommand(*eval));
  commands.push_back(apps::AddEvalMugTrackCommand(*eval));
  commands.push_back(apps::AddEvalNaoDetectCommand(*eval));
  commands.push_back(apps::AddEvalOrientationCommand(*eval));
  commands.push_back(apps::AddEvalIkCommand(*eval));
  commands.push_back(apps::AddEvalReachPlanCommand(*eval));

  CLI::App* sweep = app.add_subcommand("sweep", "run a suite at each value of one fault");
  sweep->require_subcommand(1);
  commands.push_back(apps::AddSweepPickPlaceCommand(*sweep));

  CLI::App* report = app.add_subcommand("report", "work with eval reports");
  report->require_subcommand(1);
  commands.push_back(apps::AddReportMergeCommand(*report));

  CLI::App* reach = app.add_subcommand("reach", "reachability maps of an arm (paper 000)");
  reach->require_subcommand(1);
  commands.push_back(apps::AddReachBuildCommand(*reach));
  commands.push_back(apps::AddReachShowCommand(*reach));

  CLI::App* dataset = app.add_subcommand("dataset", "render a training data set");
  dataset->require_subcommand(1);
  commands.push_back(apps::AddDatasetOrientationCommand(*dataset));

  CLI::App* train = app.add_subcommand("train", "train a learned model");
  train->require_subcommand(1);
  commands.push_back(apps::AddTrainOrientationCommand(*train));

  CLI11_PARSE(app, argc, argv);
  for (const apps::Command& command : commands) {
    if (*command.app) return command.run(root);
  }
  return 0;
}
