// autograsp calibrate stereo-head: the mug evals' camera head calibrated from
// rendered chessboards (eval/head_calibration.h); writes the file they read.
// With --robot: a robot's own head pair (nao_like) in its mug scene, the neck
// turned to its calibration pose; writes the package's calibrations.stereo.
#include <cstdio>

#include "apps/command_options.h"
#include "apps/commands.h"
#include "autograsp/common/files.h"
#include "autograsp/eval/head_calibration.h"
#include "autograsp/robot/robot_description.h"

namespace autograsp::apps {

Command AddCalibrateStereoHeadCommand(CLI::App& calibrate) {
  struct Settings {
    eval::HeadCalibrationOptions options;
    std::string out;
    std::string robot;
    std::string instance_errors = "on";
    eval::RobotHeadCalibrationOptions robot_options;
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
  cmd->add_option("--out", s->out,
                  "calibration file (OpenCV YAML; default data/calibration/stereo_mug_head.yml, "
                  "with --robot the package's calibrations.stereo)");
  cmd->add_option("--robot", s->robot,
                  "a robot package with a neck (nao_like): its own head pair in its mug scene "
                  "(--scene: a scene JSON), the neck in its 'calibration' pose; the world's seed "
                  "is --seed");
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  Command c;
  c.app = cmd;
  c.run = [s](const std::string& root) {
    s->options.root_dir = root;
    Result<eval::HeadCalibrationResult> r = InvalidInput("unset");
    if (s->robot.empty()) {
      if (s->out.empty()) s->out = "data/calibration/stereo_mug_head.yml";
      r = eval::CalibrateStereoHead(s->options);
    } else {
      eval::RobotHeadCalibrationOptions& o = s->robot_options;
      o.root_dir = root;
      o.robot = s->robot;
      o.seed = s->options.seed;
      o.num_views = s->options.num_views;
      o.pixel_noise_sigma = s->options.pixel_noise_sigma;
      o.optics_blur_sigma_px = s->options.optics_blur_sigma_px;
      o.instance_errors = InstanceErrors(s->instance_errors);
      if (s->options.scene != eval::HeadCalibrationOptions().scene) o.scene = s->options.scene;
      if (s->out.empty()) {
        const std::string json = ResolvePath(root, "models/robots/" + s->robot + "/robot.json");
        Result<robot::RobotDescription> d = robot::LoadRobotDescription(json);
        if (!d.ok()) return Fail(d.status());
        auto it = d->calibrations.find("stereo");
        if (it == d->calibrations.end()) {
          return Fail(InvalidInput("robot description " + json +
                                   ": field 'calibrations.stereo': missing; give --out"));
        }
        s->out = it->second;
      }
      r = eval::CalibrateRobotHead(o);
    }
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
