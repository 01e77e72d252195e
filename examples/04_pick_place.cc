// Example 4: one pick-and-place trial (paper 002) in the simulated world: the
// autonomy stack runs tasks/pick_place.xml against a seeded MuJoCo world
// through the robot interface, and the trial is scored from the world's truth
// afterwards. The robot is the default scene's, without instance errors, so
// that its package's stereo calibration file fits it (no start-up
// calibration). Prints each action and the outcome; exits 1 if the trial
// fails or cannot be set up.
//   04_pick_place [SEED]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/eval/pick_place_trial.h"

namespace ag = autograsp;
namespace ev = autograsp::eval;

namespace {

int Fail(const ag::Status& s) {
  std::fprintf(stderr, "04_pick_place: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 7;
  const std::string root = ag::DataRoot();

  // The robot of the default pick-and-place scene, and its calibration file.
  ag::Result<ev::PickPlaceRobotDefaults> defaults = ev::PickPlaceDefaultsForRobot(root, "");
  if (!defaults.ok()) return Fail(defaults.status());
  ev::PickPlaceTrialOptions options;
  options.root_dir = root;
  options.scene = defaults->scene;
  options.calibration_file = defaults->calibration_file;
  options.instance_errors.enabled = false;

  std::printf("pick-place seed %llu in %s\n", static_cast<unsigned long long>(seed),
              options.scene.c_str());
  auto progress = [](const ag::task::ActionRecord& a) {
    std::printf("  %-16s %-6s sim %6.2f-%6.2f s\n", a.name.c_str(), a.status.ok() ? "ok" : "FAILED",
                a.start_time_s, a.end_time_s);
    std::fflush(stdout);
  };
  ag::Result<ev::PickPlaceTrialResult> trial = ev::RunPickPlaceTrial(0, seed, options, progress);
  if (!trial.ok()) return Fail(trial.status());
  const ev::TrialRecord& record = trial->record;
  for (const char* metric : {"position_error_mm", "orientation_error_deg", "place_error_mm"}) {
    auto m = record.metrics.find(metric);
    if (m != record.metrics.end() && !m->second.empty()) {
      std::printf("  %-22s %.2f\n", metric, m->second.front());
    }
  }
  std::printf("%.1f s simulated in %.1f s: %s%s\n", record.sim_time_s, record.wall_time_s,
              record.success ? "success" : "FAILED: ", record.failure_reason.c_str());
  return record.success ? 0 : 1;
}
