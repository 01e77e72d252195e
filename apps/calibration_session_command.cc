#include "apps/calibration_session_command.h"

#include <cstdio>
#include <memory>

#include "apps/command_options.h"
#include "autograsp/common/files.h"
#include "autograsp/eval/pick_place_suite.h"

namespace autograsp::apps {

Command AddCalibrationSessionCommand(CLI::App& calibrate, const std::string& name,
                                     const std::string& description, bool calibrate_mounts) {
  struct Settings {
    uint64_t seed = 1;
    int views = 24;
    double noise = 0;
    std::string out;
    RobotOptions robot;
    std::string instance_errors = "on";
  };
  auto s = std::make_shared<Settings>();
  Command command;
  command.app = calibrate.add_subcommand(name, description);
  CLI::App* cmd = command.app;
  cmd->add_option("--seed", s->seed, "seed of the world (robot instance) and the board poses");
  cmd->add_option("--views", s->views, "board poses");
  cmd->add_option("--out", s->out, "calibration file (OpenCV YAML; default: the robot package's)");
  cmd->add_option("--noise", s->noise, "camera pixel noise sigma, intensity units");
  AddRobotOptions(cmd, &s->robot);
  AddInstanceErrorsOption(cmd, &s->instance_errors);
  command.run = [s, calibrate_mounts](const std::string& root) {
    UseOneThreadForTimings();
    const sim::InstanceErrorOptions instance = InstanceErrors(s->instance_errors);
    if (const Status d = ApplyRobotDefaults(root, &s->robot, &s->out); !d.ok()) return Fail(d);
    eval::CalibrationSessionOptions co;
    co.num_views = s->views;
    co.root_dir = root;
    co.calibrate_mounts = calibrate_mounts;
    const std::string out = ResolvePath(root, s->out);
    auto r = eval::CalibrateAndSave(ResolvePath(root, s->robot.scene), s->seed, co, out, s->noise,
                                    instance);
    if (!r.ok()) return Fail(r.status());
    std::printf(
        "calibration: %d views used (%zu skipped), stereo RMS %.3f px (cam1 %.3f, cam2 %.3f)\n",
        r->calibration.num_views, r->calibration.skipped_views.size(), r->calibration.rms_px,
        r->calibration.rms1_px, r->calibration.rms2_px);
    std::printf("baseline: %.2f mm estimated, %.2f mm true, error %.3f mm; table PnP RMS %.3f px\n",
                r->baseline_estimated_m * 1e3, r->baseline_true_m * 1e3, r->baseline_error_mm,
                r->calibration.table_rms_px);
    for (const eval::MountError& e : r->mount_errors) {
      std::printf("mount of %s: error %.3f mm, %.3f deg against the truth\n", e.camera.c_str(),
                  e.position_mm, e.rotation_deg);
    }
    for (const std::string& e : r->events) std::printf("  %s\n", e.c_str());
    std::printf("wrote %s\n", out.c_str());
    return 0;
  };
  return command;
}

}  // namespace autograsp::apps
