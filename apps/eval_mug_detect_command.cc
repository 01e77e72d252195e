// autograsp eval mug-detect: paper 000 Sec. V-A, the stereo contour mug
// detector on rendered cluttered tables (precision, recall, PR curve); exit
// status 3 if an image failed.
#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "apps/mug_eval_options.h"
#include "autograsp/common/files.h"
#include "autograsp/common/progress.h"
#include "autograsp/eval/mug_detect.h"

namespace autograsp::apps {

Command AddEvalMugDetectCommand(CLI::App& eval) {
  struct Settings {
    eval::MugDetectOptions md;
    std::string out;
    bool save_images = false;
    std::string instance_errors = "on";
  };
  auto s = std::make_shared<Settings>();
  eval::MugDetectOptions& md = s->md;
  Command command;
  command.app = eval.add_subcommand(
      "mug-detect", "paper 000 Sec. V-A: stereo contour mug detection on cluttered tables");
  CLI::App* cmd = command.app;
  cmd->add_option("--images", md.images, "rendered stereo pairs");
  cmd->add_option("--seed", md.seed, "seed of the scenes, lighting and noise");
  cmd->add_option("--out", s->out, "output directory")->required();
  cmd->add_option("--noise", md.scene.pixel_noise_sigma,
                  "camera pixel noise sigma, intensity levels");
  cmd->add_option("--blur", md.scene.optics_blur_sigma_px, "lens blur sigma, px");
  cmd->add_option("--occlusion", md.scene.occlusion_probability, "probability of an occluder");
  cmd->add_option("--calibration", md.calibration, kHeadCalibrationHelp);
  AddShardOption(cmd, &md.shard);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  cmd->add_option("--threshold", md.threshold, "detection threshold (response)");
  cmd->add_flag("--save-images", s->save_images, "write annotated left images to OUT/images");
  cmd->add_option("--coarse-scale", md.search.coarse_scale, "global search resolution: 1, 2 or 4");
  cmd->add_option("--distance-steps", md.search.distance_steps, "hypotheses along each ray");
  cmd->add_option("--distance-bisections", md.search.distance_bisections,
                  "coarse: bisections of each ray's best distances");
  cmd->add_option("--coarse-spacing", md.search.coarse_raster.point_spacing_px,
                  "coarse contour point spacing, coarse px");
  cmd->add_option("--right-checks", md.search.right_checks, "coarse: right-image checks (0: all)");
  cmd->add_option("--drop-sectors", md.search.verify_score.drop_sectors,
                  "verification: worst sectors (of 8) left out");
  cmd->add_option("--hidden-below", md.search.verify_score.max_hidden_below,
                  "verification: largest share of contour points an object in front may hide "
                  "from below (0: off)");
  cmd->add_option("--hidden-below-penalty", md.search.verify_score.hidden_below_penalty,
                  "verification: score lost per share hidden from below");
  cmd->add_option("--sym-spacing", md.search.symmetric_refine.raster.point_spacing_px,
                  "symmetric refinement: contour point spacing, px");
  cmd->add_option("--sym-restarts", md.search.symmetric_refine.max_restarts,
                  "symmetric refinement: restarts");
  cmd->add_option("--sym-min-step", md.search.symmetric_refine.min_step_fraction,
                  "symmetric refinement: converged below this fraction of the first steps");
  cmd->add_option("--full-spacing", md.search.full_refine.raster.point_spacing_px,
                  "full refinement: contour point spacing, px");
  cmd->add_option("--full-restarts", md.search.full_refine.max_restarts,
                  "full refinement: restarts");
  cmd->add_option("--verify-refine-evals", md.search.verify_refine.max_evaluations,
                  "verification refinement: most scores evaluated (0: off)");
  cmd->add_option("--verify-refine-step", md.search.verify_refine.initial_step_px,
                  "verification refinement: first step, px");
  cmd->add_option("--verify-refine-min-step", md.search.verify_refine.min_step_px,
                  "verification refinement: last step, px");
  cmd->add_option("--yaw-verify", md.search.yaw_verify_hypotheses,
                  "handle rotations verified per candidate (1: step 3's best only)");
  cmd->add_option("--yaw-verify-separation", md.search.yaw_verify_separation_deg,
                  "least angle between verified handle rotations, deg");
  cmd->add_option("--candidates", md.search.max_candidates, "peaks refined (symmetric model)");
  cmd->add_option("--full-candidates", md.search.max_full_candidates,
                  "of those, refined with the full model");
  command.run = [s](const std::string& root) {
    UseOneThreadForTimings();
    eval::MugDetectOptions& md = s->md;
    const std::string& out = s->out;
    md.root_dir = root;
    if (!InstanceErrors(s->instance_errors).enabled) UseIdealHead(&md.scene);
    // Fail before the run, not after it, if the output cannot be written.
    if (const Status c = CreateDirectories(out); !c.ok()) return Fail(c);
    if (s->save_images) md.image_dir = out + "/images";
    // The clock starts now; the run reports its total with its first image.
    auto progress = MakeProgress("images", 1);
    auto r = eval::RunMugDetect(md, [&](int done, int total) {
      progress->SetTotal(total);
      progress->Update(done);
    });
    progress->Finish();
    if (!r.ok()) return Fail(r.status());
    const Status w = eval::WriteMugDetect(out, *r);
    if (!w.ok()) return Fail(w);
    std::printf("%s\n", eval::SummaryJson(r->report).c_str());
    std::printf(
        "threshold %.2f: precision %.3f, recall %.3f; average precision %.3f (%d of %d "
        "images with the mug)\n",
        md.threshold, r->precision_at_threshold, r->recall_at_threshold, r->average_precision,
        r->images_with_mug, md.shard.Size(md.images));
    std::printf("wrote %s/pr_curve.csv, pr_curve.png, summary.json, summary.png, trials.jsonl\n",
                out.c_str());
    return TrialsExitStatus(r->report.trials, "images (misses or false detections)");
  };
  return command;
}

}  // namespace autograsp::apps
