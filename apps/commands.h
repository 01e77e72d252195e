#pragma once
// The `autograsp` subcommands, one file each (<group>_<name>_command.cc). Each
// Add*Command registers its subcommand and its options on `app` (the command
// line itself or the subcommand group it belongs to: calibrate, run, eval,
// dataset, train); after parsing, main runs the one that was given.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace autograsp::apps {

/// A registered subcommand.
struct Command {
  CLI::App* app = nullptr;  ///< true (operator bool) once parsed
  /// Runs it; `root` is the project directory (models/, tasks/, data/).
  /// Returns the process exit status.
  std::function<int(const std::string& root)> run;
};

/// `autograsp robots [--dir DIR]`: lists the robot packages with their chains,
/// hands and sensors; exit status 1 if a package does not load.
Command AddRobotsCommand(CLI::App& app);

/// `autograsp view DIR`: the file:// URLs of the replay pages of a recording;
/// exit status 1 if there is none.
Command AddViewCommand(CLI::App& app);

/// `autograsp plan-problems --out FILE [--robot NAME] [--per-family N] [--seed S]
/// [--families A,B]`: motion-planning problems for the robot's arm.
Command AddPlanProblemsCommand(CLI::App& app);

/// `autograsp plan-bench --problems FILE --out DIR [--robot NAME] [--planner rrtc]
/// [--seed S]`: a planner on the problems; exit status 3 if one was not solved.
Command AddPlanBenchCommand(CLI::App& app);

/// `autograsp calibrate stereo --seed S [--robot NAME] [--scene FILE] [--out FILE]`:
/// chessboard stereo calibration and the table frame.
Command AddCalibrateStereoCommand(CLI::App& calibrate);

/// `autograsp calibrate hand-eye --seed S [--robot NAME] [--out FILE]`: the
/// stereo calibration, then the camera mounts and encoder zeros.
Command AddCalibrateHandEyeCommand(CLI::App& calibrate);

/// `autograsp calibrate stereo-head [--seed S] [--views N] [--out FILE]`: the
/// mug scenes' camera head calibrated from rendered chessboards.
Command AddCalibrateStereoHeadCommand(CLI::App& calibrate);

/// `autograsp run pick-place --seed S [--robot NAME] [--scene FILE] [--record DIR [--video]]
/// [--calibration FILE]`: one trial; exit status 3 if it failed.
Command AddRunPickPlaceCommand(CLI::App& run);

/// `autograsp eval pick-place --trials N --seed S --out DIR [--robot NAME] [--scene FILE]`:
/// the suite; exit status 3 if a trial failed.
Command AddEvalPickPlaceCommand(CLI::App& eval);

/// `autograsp eval ik --out DIR [--robot NAME] [--samples N] [--seed S]`: IK on
/// random reachable targets; exit status 3 if one was not solved.
Command AddEvalIkCommand(CLI::App& eval);

/// `autograsp eval reach-plan --out DIR [--robot NAME] [--map FILE] [--grasps N]
/// [--seed S]`: paper 000's Table I rerun; exit status 3 if a grasp failed.
Command AddEvalReachPlanCommand(CLI::App& eval);

/// `autograsp eval mug-convergence --seed S --out DIR [--trials-per-cell N]`.
Command AddEvalMugConvergenceCommand(CLI::App& eval);

/// `autograsp eval mug-detect --images N --seed S --out DIR [--save-images]`.
Command AddEvalMugDetectCommand(CLI::App& eval);

/// `autograsp eval mug-track --sequences N --seed S --out DIR [--frames F] [--speed MM]`.
Command AddEvalMugTrackCommand(CLI::App& eval);

/// `autograsp eval nao-detect --trials N --seed S --out DIR [--instance-errors off]`.
Command AddEvalNaoDetectCommand(CLI::App& eval);

/// `autograsp eval orientation --samples N --seed S --out DIR [--weights FILE]
/// [--variant FILE]`.
Command AddEvalOrientationCommand(CLI::App& eval);

/// `autograsp sweep pick-place --param NAME --values A,B,C --trials N --seed S
/// --out DIR`: the suite at each value of one fault; exit status 3 if a trial failed.
Command AddSweepPickPlaceCommand(CLI::App& sweep);

/// `autograsp report merge --out DIR SHARD_DIR...`: joins the reports of an
/// eval's shards (`--shard I/N`) into the unsharded run's report; exit
/// status 1 if they do not form one whole run, 3 if a trial failed.
Command AddReportMergeCommand(CLI::App& report);

/// `autograsp reach build --out FILE [--robot NAME] [--chain NAME] [--cell M]
/// [--joint-step DEG] ...`: an arm's reachability map (paper 000, IV-B).
Command AddReachBuildCommand(CLI::App& reach);

/// `autograsp reach show --map FILE --out PNG [--robot NAME]`: a picture of a
/// map like paper 000's Fig. 4 (cells by how well they are reached).
Command AddReachShowCommand(CLI::App& reach);

/// `autograsp dataset orientation --n N --seed S --out DIR`.
Command AddDatasetOrientationCommand(CLI::App& dataset);

/// `autograsp train orientation --data DIR --epochs E --seed S --out FILE
/// [--output modulo180|vector]`.
Command AddTrainOrientationCommand(CLI::App& train);

}  // namespace autograsp::apps
