// autograsp calibrate stereo-head: the mug evals' camera head calibrated from
// rendered chessboards (eval/head_calibration.h); writes the file they read.
#include <cstdio>

#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/eval/head_calibration.h"

namespace autograsp::apps {

Command AddCalibrateStereoHeadCommand(CLI::App& calibrate) {
  struct Settings {
    eval::HeadCalibrationOptions options;
    std::string out = "data/calibration/stereo_mug_head.yml";
  };
  auto s = std::make_shared<Settings>();
  CLI::App* cmd = calibrate.add_subcommand(
      "stereo-head",
      "the mug scenes' stereo head: chessboard views rendered with the evals' camera model "
      "(blur, noise); writes the rig file eval mug-detect, mug-track and mug-convergence read");
  cmd->add_option("--seed", s->options.seed, "seed of the board poses and pixel noise");
  cmd->add_option("--views", s->options.num_views, "board poses");
  cmd->add_option("--scene", s->options.scene, "MJCF scene with the head and a free chessboard");
  cmd->add_option("--noise", s->options.pixel_noise_sigma, "pixel noise sigma, intensity levels");
  cmd->add_option("--blur", s->options.optics_blur_sigma_px, "lens blur sigma, px");
  cmd->add_option("--out", s->out, "calibration file (OpenCV YAML)");
  Command c;
  c.app = cmd;
  c.run = [s](const std::string& root) {
    s->options.root_dir = root;
    Result<eval::HeadCalibrationResult> r = eval::CalibrateStereoHead(s->options);
    if (!r.ok()) {
      std::fprintf(stderr, "autograsp: %s\n", r.status().ToString().c_str());
      return 1;
    }
    const std::string out = ResolvePath(root, s->out);
    const Status saved = perception::SaveStereoCalibration(out, r->calibration);
    if (!saved.ok()) {
      std::fprintf(stderr, "autograsp: %s\n", saved.ToString().c_str());
      return 1;
    }
    const perception::StereoCalibration& cal = r->calibration;
    std::printf("stereo head: %d views (%zu skipped), rms %.3f px (left %.3f, right %.3f)\n",
                cal.num_views, cal.skipped_views.size(), cal.rms_px, cal.rms1_px, cal.rms2_px);
    std::printf("  against the renderer: baseline %.3f mm, t_LR %.3f mm, R_LR %.4f deg, "
                "focal %.2f px, principal point %.2f px\n",
                r->baseline_error_mm, r->translation_error_mm, r->rotation_error_deg,
                r->focal_error_px, r->principal_point_error_px);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  };
  return c;
}

}  // namespace autograsp::apps
