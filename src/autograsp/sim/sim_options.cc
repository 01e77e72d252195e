#include "autograsp/sim/sim_options.h"

#include <cmath>

namespace autograsp::sim {

Status SimOptions::Check() const {
  if (scene_path.empty()) return InvalidInput("SimOptions.scene_path: empty");
  if (!std::isfinite(control_period_s) || control_period_s <= 0) {
    return InvalidInput("SimOptions.control_period_s: expected > 0, got " +
                        std::to_string(control_period_s));
  }
  if (!std::isfinite(noise.pixel_sigma) || noise.pixel_sigma < 0) {
    return InvalidInput("SimOptions.noise.pixel_sigma: expected >= 0, got " +
                        std::to_string(noise.pixel_sigma));
  }
  if (!std::isfinite(noise.depth_sigma_m) || noise.depth_sigma_m < 0) {
    return InvalidInput("SimOptions.noise.depth_sigma_m: expected >= 0, got " +
                        std::to_string(noise.depth_sigma_m));
  }
  if (!(light_intensity_jitter >= 0 && light_intensity_jitter < 1)) {
    return InvalidInput("SimOptions.light_intensity_jitter: expected in [0, 1), got " +
                        std::to_string(light_intensity_jitter));
  }
  if (!(frame_drop_probability >= 0 && frame_drop_probability <= 1)) {
    return InvalidInput("SimOptions.frame_drop_probability: expected in [0, 1], got " +
                        std::to_string(frame_drop_probability));
  }
  return Status::Ok();
}

}  // namespace autograsp::sim
