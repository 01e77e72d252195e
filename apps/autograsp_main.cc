// The autograsp command line:
//   autograsp robots [--dir DIR]
//   autograsp calibrate stereo --seed S [--robot NAME] [--scene FILE] [--out FILE]
//   autograsp calibrate stereo-head [--seed S] [--views N] [--out FILE]
//   autograsp run pick-place --seed S [--robot NAME] [--scene FILE] [--record DIR]
//     [--calibration FILE]
//   autograsp eval pick-place --trials N --seed S --out DIR [--robot NAME] [--scene FILE]
//   autograsp eval mug-convergence --seed S --out DIR [--trials-per-cell N]
//   autograsp eval mug-detect --images N --seed S --out DIR [--save-images]
//   autograsp eval mug-track --sequences N --seed S --out DIR [--frames F] [--speed MM]
//   autograsp eval orientation --samples N --seed S --out DIR [--weights FILE] [--variant FILE]
//   autograsp dataset orientation --n N --seed S --out DIR
//   autograsp train orientation --data DIR --epochs E --seed S --out FILE [--output
//   modulo180|vector]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/common/log.h"
#include "autograsp/eval/mug_convergence.h"
#include "autograsp/eval/mug_detect.h"
#include "autograsp/eval/mug_track.h"
#include "autograsp/eval/orientation_suite.h"
#include "autograsp/eval/pick_place_suite.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/trial_recorder.h"
#include "autograsp/learning/orientation_cnn_training.h"
#include "autograsp/perception/camera/threads.h"
#include "autograsp/perception/learned/orientation_cnn.h"
#include "autograsp/scenes/orientation_dataset.h"

namespace ag = autograsp;

namespace {

int Fail(const ag::Status& s) {
  std::fprintf(stderr, "autograsp: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"autograsp: autonomous vision-guided grasping (MuJoCo world, C++ stack)"};
  app.require_subcommand(1);
  std::string root = AUTOGRASP_SOURCE_DIR;
  app.add_option("--root", root, "project directory (models/, tasks/, data/)");
  const ag::apps::Command robots = ag::apps::AddRobotsCommand(app);

  // calibrate stereo
  CLI::App* calibrate = app.add_subcommand("calibrate", "calibrate sensors");
  CLI::App* cal_stereo =
      calibrate->add_subcommand("stereo", "chessboard stereo calibration + table PnP");
  CLI::App* cal_hand_eye = calibrate->add_subcommand(
      "hand-eye",
      "stereo calibration, then the robot measures its camera mounts itself (hand camera over "
      "a board on the table, robot-world-hand-eye; the fixed camera from the same board)");
  const ag::apps::Command cal_head = ag::apps::AddCalibrateStereoHeadCommand(*calibrate);
  calibrate->require_subcommand(1);
  uint64_t cal_seed = 1;
  int cal_views = 24;
  double cal_noise = 0;
  // The robot package names its default pick-place scene and calibration file
  // (robot.json fields scenes.pick_place and calibrations.stereo); without
  // --robot, the robot of the default pick-place scene.
  std::string robot, scene, calibration;
  std::string cal_out;
  auto add_robot_options = [&](CLI::App* cmd) {
    cmd->add_option("--robot", robot, "robot package under models/robots/ (default: the one models/scenes/pick_place.json names)");
    cmd->add_option("--scene", scene, "scene description (default: the robot package's)");
  };
  // Robot-instance errors (camera mounts, encoder offsets, object mass and
  // friction), drawn from the world's seed; on by default.
  std::string instance_errors = "on";
  const auto add_instance_option = [&](CLI::App* cmd) {
    cmd->add_option("--instance-errors", instance_errors,
                    "robot-instance errors drawn from the seed (camera mounts, encoder offsets, "
                    "object mass and friction): on, or off for the ideal robot")
        ->check(CLI::IsMember({"on", "off"}));
  };
  for (CLI::App* cmd : {cal_stereo, cal_hand_eye}) {
    cmd->add_option("--seed", cal_seed, "seed of the world (robot instance) and the board poses");
    cmd->add_option("--views", cal_views, "board poses");
    cmd->add_option("--out", cal_out,
                    "calibration file (OpenCV YAML; default: the robot package's)");
    cmd->add_option("--noise", cal_noise, "camera pixel noise sigma, intensity units");
    add_robot_options(cmd);
    add_instance_option(cmd);
  }

  // run pick-place
  CLI::App* run = app.add_subcommand("run", "run one trial");
  CLI::App* run_pp = run->add_subcommand("pick-place", "paper 002 pick-and-place");
  run->require_subcommand(1);
  uint64_t run_seed = 7;
  std::string record_dir;
  // World conditions shared by run and eval (all seeded).
  double noise = 0;
  bool lighting = false;
  double drop = 0;
  std::string orientation = "cnn", orientation_weights = "data/orientation_cnn.pt";
  auto add_world_options = [&](CLI::App* cmd) {
    cmd->add_option("--orientation", orientation,
                    "orientation estimator: cnn (falls back to moments if the weights do not load) "
                    "or moments")
        ->check(CLI::IsMember({"cnn", "moments"}));
    cmd->add_option("--orientation-weights", orientation_weights, "the CNN's weights file");
    cmd->add_option("--noise", noise, "camera pixel noise sigma, intensity units");
    cmd->add_flag("--lighting", lighting, "randomize the lights' intensity from the trial seed");
    cmd->add_option("--drop-frames", drop,
                    "probability that a camera frame is lost (fault injection)");
  };
  run_pp->add_option("--seed", run_seed, "trial seed (item placement, noise)");
  run_pp->add_option("--record", record_dir, "save pictures and the trial's JSON here");
  CLI::Option* calibration_option = run_pp->add_option(
      "--calibration", calibration,
      "calibration file to use instead of calibrating at start-up (the default with "
      "--instance-errors on; with off the default is the robot package's file)");
  add_robot_options(run_pp);
  add_world_options(run_pp);
  add_instance_option(run_pp);

  // eval pick-place
  CLI::App* ev = app.add_subcommand("eval", "run a scored suite of trials");
  CLI::App* ev_pp = ev->add_subcommand("pick-place", "paper 002 pick-and-place suite");
  ev->require_subcommand(1);
  int trials = 20;
  uint64_t ev_seed = 1;
  std::string out_dir;
  ev_pp->add_option("--trials", trials, "number of trials");
  ev_pp->add_option("--seed", ev_seed, "suite seed (trial i uses seed + 1 + i)");
  ev_pp->add_option("--out", out_dir, "output directory")->required();
  add_world_options(ev_pp);
  add_instance_option(ev_pp);
  add_robot_options(ev_pp);

  // eval mug-convergence (paper 000, Fig. 9)
  CLI::App* ev_mc = ev->add_subcommand(
      "mug-convergence", "paper 000 Fig. 9: local search convergence vs start offset");
  uint64_t mc_seed = 1;
  int mc_per_cell = 20;
  std::string mc_out;
  ev_mc->add_option("--seed", mc_seed, "seed of the true poses and perturbations");
  ev_mc->add_option("--out", mc_out, "output directory")->required();
  ev_mc->add_option("--trials-per-cell", mc_per_cell, "tries per (angle, offset) cell");
  const char* kHeadCalibrationHelp =
      "the head's stereo calibration (autograsp calibrate stereo-head)";
  std::string mc_calibration = ag::eval::MugConvergenceOptions{}.calibration;
  ev_mc->add_option("--calibration", mc_calibration, kHeadCalibrationHelp);

  // eval mug-detect (paper 000, Sec. V-A)
  CLI::App* ev_md = ev->add_subcommand(
      "mug-detect", "paper 000 Sec. V-A: stereo contour mug detection on cluttered tables");
  ag::eval::MugDetectOptions md;
  std::string md_out;
  bool md_images = false;
  ev_md->add_option("--images", md.images, "rendered stereo pairs");
  ev_md->add_option("--seed", md.seed, "seed of the scenes, lighting and noise");
  ev_md->add_option("--out", md_out, "output directory")->required();
  ev_md->add_option("--noise", md.scene.pixel_noise_sigma,
                    "camera pixel noise sigma, intensity levels");
  ev_md->add_option("--blur", md.scene.optics_blur_sigma_px, "lens blur sigma, px");
  ev_md->add_option("--occlusion", md.scene.occlusion_probability, "probability of an occluder");
  ev_md->add_option("--calibration", md.calibration, kHeadCalibrationHelp);
  add_instance_option(ev_md);
  ev_md->add_option("--threshold", md.threshold, "detection threshold (response)");
  ev_md->add_flag("--save-images", md_images, "write annotated left images to OUT/images");
  ev_md->add_option("--coarse-scale", md.search.coarse_scale,
                    "global search resolution: 1, 2 or 4");
  ev_md->add_option("--distance-steps", md.search.distance_steps, "hypotheses along each ray");
  ev_md->add_option("--coarse-spacing", md.search.coarse_raster.point_spacing_px,
                    "coarse contour point spacing, coarse px");
  ev_md->add_option("--right-checks", md.search.right_checks,
                    "coarse: right-image checks (0: all)");
  ev_md->add_option("--drop-sectors", md.search.verify_drop_sectors,
                    "verification: worst sectors (of 8) left out");
  ev_md->add_option("--sym-spacing", md.search.symmetric_refine.raster.point_spacing_px,
                    "symmetric refinement: contour point spacing, px");
  ev_md->add_option("--sym-restarts", md.search.symmetric_refine.max_restarts,
                    "symmetric refinement: restarts");
  ev_md->add_option("--sym-min-step", md.search.symmetric_refine.min_step_fraction,
                    "symmetric refinement: converged below this fraction of the first steps");
  ev_md->add_option("--full-spacing", md.search.full_refine.raster.point_spacing_px,
                    "full refinement: contour point spacing, px");
  ev_md->add_option("--full-restarts", md.search.full_refine.max_restarts,
                    "full refinement: restarts");
  ev_md->add_option("--candidates", md.search.max_candidates, "peaks refined (symmetric model)");
  ev_md->add_option("--full-candidates", md.search.max_full_candidates,
                    "of those, refined with the full model");
  // eval mug-track (paper 000, Sec. III-C: detection -> tracking -> giving up)
  CLI::App* ev_mt = ev->add_subcommand(
      "mug-track", "paper 000 Sec. III-C: tracking the mug through rendered stereo sequences");
  ag::eval::MugTrackOptions mt;
  std::string mt_out;
  ev_mt->add_option("--sequences", mt.sequences, "rendered sequences (trials)");
  ev_mt->add_option("--seed", mt.seed, "seed of the scenes, motions and noise");
  ev_mt->add_option("--out", mt_out, "output directory")->required();
  ev_mt->add_option("--frames", mt.frames, "frames with the mug per sequence");
  ev_mt->add_option("--absent-frames", mt.absent_frames, "frames after the mug is taken away");
  ev_mt->add_option("--speed", mt.peak_speed_mm_per_frame, "peak sliding speed, mm per frame");
  ev_mt->add_option("--turn", mt.max_turn_deg_per_frame, "largest turn rate, deg per frame");
  ev_mt->add_option("--patches-per-frame", mt.tracker.patches_per_frame,
                    "global-search patches per detection frame (0: all)");
  ev_mt->add_option("--calibration", mt.calibration, kHeadCalibrationHelp);
  add_instance_option(ev_mt);
  ev_mt->add_option("--occlusion", mt.scene.occlusion_probability, "probability of an occluder");

  // eval orientation (paper 002, Sec. 3.3)
  CLI::App* ev_or =
      ev->add_subcommand("orientation", "orientation estimators (moments, CNN) on fresh renders");
  int or_samples = 500;
  uint64_t or_seed = 5000;
  std::string or_out, or_weights = "data/orientation_cnn.pt", or_variant;
  ev_or->add_option("--samples", or_samples, "number of images");
  ev_or->add_option("--seed", or_seed, "image seed (use one no training set used)");
  ev_or->add_option("--out", or_out, "output directory")->required();
  ev_or->add_option("--weights", or_weights, "the CNN's weights (metrics cnn_*)");
  ev_or->add_option("--variant", or_variant, "a second CNN's weights (metrics cnn_variant_*)");

  // dataset orientation (paper 002, Sec. 3.3)
  CLI::App* ds = app.add_subcommand("dataset", "render a training data set");
  CLI::App* ds_or =
      ds->add_subcommand("orientation", "hand-camera images of the red object, labelled");
  ds->require_subcommand(1);
  int ds_n = 1000;
  uint64_t ds_seed = 1;
  std::string ds_out;
  ds_or->add_option("--n", ds_n, "number of images");
  ds_or->add_option("--seed", ds_seed, "seed (sample i uses OrientationSampleSeed(seed, i))");
  ds_or->add_option("--out", ds_out, "output directory (images/, labels.csv)")->required();

  // train orientation (paper 002, Sec. 3.3)
  CLI::App* tr = app.add_subcommand("train", "train a learned model");
  CLI::App* tr_or = tr->add_subcommand("orientation", "the orientation CNN on a data set");
  tr->require_subcommand(1);
  std::string tr_data, tr_out = "data/orientation_cnn.pt", tr_output = "modulo180";
  int tr_epochs = 40, tr_batch = 64, tr_threads = 1, tr_steps = 0;
  uint64_t tr_seed = 1;
  tr_or->add_option("--data", tr_data, "data set directory (labels.csv, images/)")->required();
  tr_or->add_option("--epochs", tr_epochs, "passes over the train split");
  tr_or->add_option("--seed", tr_seed, "seed of the weights, shuffling and augmentation");
  tr_or->add_option("--out", tr_out, "weights file");
  tr_or->add_option("--output", tr_output, "head: modulo180 (paper) or vector (cos 2t, sin 2t)");
  tr_or->add_option("--batch", tr_batch, "batch size");
  tr_or->add_option("--threads", tr_threads, "libtorch threads (1 = reproducible)");
  tr_or->add_option("--max-steps", tr_steps, "steps per epoch at most (0 = all)");

  CLI11_PARSE(app, argc, argv);
  if (*robots.app) return robots.run(root);
  if (*cal_head.app) return cal_head.run(root);
  // Stage timings are one core's CPU time: keep OpenCV on this thread.
  ag::perception::SetImageThreads(1);
  ag::perception::SetCnnThreads(1);

  ag::sim::InstanceErrorOptions instance;
  instance.enabled = instance_errors == "on";
  if (*cal_stereo || *cal_hand_eye || *run_pp || *ev_pp) {
    auto defaults = ag::eval::PickPlaceDefaultsForRobot(root, robot);
    if (!defaults.ok()) return Fail(defaults.status());
    if (scene.empty()) scene = defaults->scene;
    if (calibration.empty()) calibration = defaults->calibration_file;
    if (cal_out.empty()) cal_out = defaults->calibration_file;
  }

  if (*cal_stereo || *cal_hand_eye) {
    ag::eval::CalibrationSessionOptions co;
    co.num_views = cal_views;
    co.root_dir = root;
    co.calibrate_mounts = cal_hand_eye->parsed();
    const std::string out = ag::ResolvePath(root, cal_out);
    auto r = ag::eval::CalibrateAndSave(ag::ResolvePath(root, scene), cal_seed, co, out,
                                        cal_noise, instance);
    if (!r.ok()) return Fail(r.status());
    std::printf(
        "calibration: %d views used (%zu skipped), stereo RMS %.3f px (cam1 %.3f, cam2 %.3f)\n",
        r->calibration.num_views, r->calibration.skipped_views.size(), r->calibration.rms_px,
        r->calibration.rms1_px, r->calibration.rms2_px);
    std::printf("baseline: %.2f mm estimated, %.2f mm true, error %.3f mm; table PnP RMS %.3f px\n",
                r->baseline_estimated_m * 1e3, r->baseline_true_m * 1e3, r->baseline_error_mm,
                r->calibration.table_rms_px);
    for (const ag::eval::MountError& e : r->mount_errors) {
      std::printf("mount of %s: error %.3f mm, %.3f deg against the truth\n", e.camera.c_str(),
                  e.position_mm, e.rotation_deg);
    }
    for (const std::string& e : r->events) std::printf("  %s\n", e.c_str());
    std::printf("wrote %s\n", out.c_str());
    return 0;
  }

  if (*run_pp) {
    ag::eval::PickPlaceTrialOptions to;
    to.root_dir = root;
    to.scene = scene;
    to.calibration_file = calibration;
    to.instance_errors = instance;
    to.calibration.root_dir = root;
    if (instance.enabled && calibration_option->count() == 0) {
      // This robot instance calibrates itself at start-up.
      to.calibrate_to = record_dir.empty()
                            ? (std::filesystem::temp_directory_path() /
                               ("autograsp_run_" + std::to_string(::getpid()) + "_calibration.yml"))
                                  .string()
                            : (std::filesystem::path(record_dir) / "calibration.yml").string();
      if (!record_dir.empty()) {
        ag::Status made = ag::CreateDirectories(record_dir, "record directory");
        if (!made.ok()) return Fail(made);
      }
      std::printf("calibrating this robot instance (stereo, then camera mounts) into %s\n",
                  to.calibrate_to.c_str());
    }
    to.pixel_noise_sigma = noise;
    to.randomize_lighting = lighting;
    to.frame_drop_probability = drop;
    to.orientation_estimator = orientation;
    to.orientation_weights = orientation_weights;
    to.keep_diagnostics = !record_dir.empty();
    auto progress = [](const ag::task::ActionRecord& a) {
      std::printf("  %-16s %-8s compute %8.2f ms  sim %6.2f-%6.2f s  %s\n", a.name.c_str(),
                  a.status.ok() ? "ok" : "FAILED", a.compute_ms, a.start_time_s, a.end_time_s,
                  a.status.ok() ? "" : a.status.ToString().c_str());
      std::fflush(stdout);
    };
    std::printf("pick-place seed %llu\n", static_cast<unsigned long long>(run_seed));
    auto r = ag::eval::RunPickPlaceTrial(0, run_seed, to, progress);
    if (!r.ok()) return Fail(r.status());
    const auto& rec = r->record;
    for (const auto& [k, v] : rec.metrics) {
      std::printf("  metric %-26s", k.c_str());
      for (double x : v) std::printf(" %.3f", x);
      std::printf("\n");
    }
    for (const auto& [k, v] : rec.timings_ms) {
      if (k.rfind("action_", 0) == 0) continue;
      std::printf("  timing %-26s", (k + " ms").c_str());
      for (double x : v) std::printf(" %.3f", x);
      std::printf("\n");
    }
    std::printf("outcome: %s%s%s (sim %.1f s, wall %.1f s)\n", rec.success ? "SUCCESS" : "FAILURE",
                rec.success ? "" : ": ", rec.failure_reason.c_str(), rec.sim_time_s,
                rec.wall_time_s);
    if (!record_dir.empty()) {
      auto files = ag::eval::RecordTrial(record_dir, *r);
      if (!files.ok()) return Fail(files.status());
      std::printf("recorded:\n%s", files->c_str());
    }
    return rec.success ? 0 : 3;
  }

  if (*ev_pp) {
    ag::eval::PickPlaceSuiteOptions so;
    so.trials = trials;
    so.seed = ev_seed;
    so.out_dir = out_dir;
    so.trial.root_dir = root;
    so.trial.instance_errors = instance;
    so.calibration.root_dir = root;
    so.trial.scene = scene;
    so.trial.pixel_noise_sigma = noise;
    so.trial.randomize_lighting = lighting;
    so.trial.frame_drop_probability = drop;
    so.trial.orientation_estimator = orientation;
    so.trial.orientation_weights = orientation_weights;
    const bool tty = isatty(fileno(stderr));
    int done = 0, ok = 0;
    auto r = ag::eval::RunPickPlaceSuite(so, [&](const ag::eval::TrialRecord& t) {
      ++done;
      ok += t.success ? 1 : 0;
      if (tty) {
        std::fprintf(stderr, "[%d/%d] seed %llu %s %s (%d ok)\n", done, trials,
                     static_cast<unsigned long long>(t.seed), t.success ? "ok" : "FAIL",
                     t.failure_reason.c_str(), ok);
      }
    });
    if (!r.ok()) return Fail(r.status());
    std::printf("%s\n", ag::eval::SummaryJson(*r).c_str());
    std::printf("wrote %s/summary.json and %s/trials.jsonl\n", out_dir.c_str(), out_dir.c_str());
    return ok == done ? 0 : 3;
  }

  if (*ev_or) {
    ag::eval::OrientationEvalOptions o;
    o.samples = or_samples;
    o.seed = or_seed;
    o.root_dir = root;
    o.scene.root_dir = root;
    o.cnns = {{"cnn", or_weights}};
    if (!or_variant.empty()) o.cnns.emplace_back("cnn_variant", or_variant);
    const bool tty = isatty(fileno(stderr));
    auto r = ag::eval::RunOrientationEval(o, [&](int done, int total) {
      if (tty && (done % 50 == 0 || done == total)) std::fprintf(stderr, "[%d/%d]\n", done, total);
    });
    if (!r.ok()) return Fail(r.status());
    const ag::Status w = ag::eval::WriteSuiteReport(or_out, *r);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", ag::eval::SummaryJson(*r).c_str());
    std::printf("wrote %s/summary.json and %s/trials.jsonl\n", or_out.c_str(), or_out.c_str());
    return 0;
  }

  if (*ds_or) {
    ag::scenes::OrientationDatasetOptions o;
    o.num_samples = ds_n;
    o.seed = ds_seed;
    o.out_dir = ds_out;
    o.scene.root_dir = root;
    const bool tty = isatty(fileno(stderr));
    const ag::Status s = ag::scenes::GenerateOrientationDataset(o, [&](int done, int total) {
      if (tty && (done % 100 == 0 || done == total)) std::fprintf(stderr, "[%d/%d]\n", done, total);
    });
    if (!s.ok()) return Fail(s);
    std::printf("wrote %d images and %s/labels.csv\n", ds_n, ds_out.c_str());
    return 0;
  }

  if (*tr_or) {
    ag::perception::SetCnnThreads(tr_threads);
    ag::learning::OrientationTrainingOptions o;
    auto head = ag::perception::ParseOrientationCnnOutput(tr_output);
    if (!head.ok()) return Fail(head.status());
    o.architecture.output = *head;
    o.epochs = tr_epochs;
    o.seed = tr_seed;
    o.batch_size = tr_batch;
    o.max_steps_per_epoch = tr_steps;
    auto set = ag::learning::LoadOrientationTrainingSet(ag::ResolvePath(root, tr_data));
    if (!set.ok()) return Fail(set.status());
    std::fprintf(stderr, "data: %zu train, %zu val, %zu test (%d skipped: no red blob)\n",
                 set->train.size(), set->val.size(), set->test.size(), set->skipped);
    const std::string out = ag::ResolvePath(root, tr_out);
    auto r = ag::learning::TrainOrientationCnn(
        *set, o, out, [&](const ag::learning::OrientationEpochReport& e) {
          std::fprintf(stderr,
                       "epoch %4d/%d  loss %10.4f  train ME %7.3f deg  val ME %7.3f deg  val p95 "
                       "%7.3f deg  (%.1f s)\n",
                       e.epoch, tr_epochs, e.train_loss, e.train_mean_error_deg,
                       e.val_mean_error_deg, e.val_p95_error_deg, e.seconds);
        });
    if (!r.ok()) return Fail(r.status());
    std::printf(
        "trained %s head: best epoch %d, train loss %.4f -> %.4f, test ME %.3f deg, p95 %.3f deg, "
        "%.1f s\n",
        tr_output.c_str(), r->best_epoch, r->initial_train_loss, r->final_train_loss,
        r->test_mean_error_deg, r->test_p95_error_deg, r->seconds);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  }

  if (*ev_mc) {
    ag::eval::MugConvergenceOptions mo;
    mo.seed = mc_seed;
    mo.root_dir = root;
    mo.trials_per_cell = mc_per_cell;
    mo.calibration = mc_calibration;
    const bool tty = isatty(fileno(stderr));
    auto r = ag::eval::RunMugConvergence(mo, [&](int done, int total) {
      if (tty && (done % 50 == 0 || done == total)) std::fprintf(stderr, "[%d/%d]\n", done, total);
    });
    if (!r.ok()) return Fail(r.status());
    const ag::Status w = ag::eval::WriteMugConvergence(mc_out, *r, mo.cup_diameter_m);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", ag::eval::SummaryJson(r->report).c_str());
    std::printf("convergence at %.3f diameters (angles <= %.0f deg): %.3f\n",
                r->summary_offset_diameter, mo.summary_max_angle_deg,
                r->convergence_at_half_diameter);
    std::printf("wrote %s/convergence.csv, convergence.png, summary.json, trials.jsonl\n",
                mc_out.c_str());
    return 0;
  }

  // The mug scenes' robot instance is the head's mount (ClutterSceneOptions).
  const auto ideal_head = [](ag::scenes::ClutterSceneOptions* scene) {
    scene->head_mount_position_sigma_m = 0;
    scene->head_mount_rotation_sigma_rad = 0;
  };
  if (*ev_mt) {
    mt.root_dir = root;
    if (!instance.enabled) ideal_head(&mt.scene);
    // Fail before the run, not after it, if the output cannot be written.
    if (const ag::Status s = ag::CreateDirectories(mt_out); !s.ok()) return Fail(s);
    const bool tty = isatty(fileno(stderr));
    auto r = ag::eval::RunMugTrack(mt, [&](int done, int total) {
      if (tty) std::fprintf(stderr, "[%d/%d]\n", done, total);
    });
    if (!r.ok()) return Fail(r.status());
    const ag::Status w = ag::eval::WriteSuiteReport(mt_out, *r);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", ag::eval::SummaryJson(*r).c_str());
    int ok = 0;
    for (const auto& t : r->trials) ok += t.success ? 1 : 0;
    std::printf("%d of %zu sequences tracked\nwrote %s/summary.json, trials.jsonl\n", ok,
                r->trials.size(), mt_out.c_str());
    return 0;
  }

  if (*ev_md) {
    md.root_dir = root;
    if (!instance.enabled) ideal_head(&md.scene);
    // Fail before the run, not after it, if the output cannot be written.
    if (const ag::Status s = ag::CreateDirectories(md_out); !s.ok()) return Fail(s);
    if (md_images) md.image_dir = md_out + "/images";
    const bool tty = isatty(fileno(stderr));
    auto r = ag::eval::RunMugDetect(md, [&](int done, int total) {
      if (tty && (done % 10 == 0 || done == total)) std::fprintf(stderr, "[%d/%d]\n", done, total);
    });
    if (!r.ok()) return Fail(r.status());
    const ag::Status w = ag::eval::WriteMugDetect(md_out, *r);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", ag::eval::SummaryJson(r->report).c_str());
    std::printf(
        "threshold %.2f: precision %.3f, recall %.3f; average precision %.3f (%d of %d "
        "images with the mug)\n",
        md.threshold, r->precision_at_threshold, r->recall_at_threshold, r->average_precision,
        r->images_with_mug, md.images);
    std::printf("wrote %s/pr_curve.csv, pr_curve.png, summary.json, trials.jsonl\n",
                md_out.c_str());
    return 0;
  }
  return 0;
}
