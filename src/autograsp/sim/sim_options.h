#pragma once
/// Options of a simulated world (docs/design.md convention 4: FooOptions with Check()).
#include <cstdint>
#include <string>

#include "autograsp/common/status.h"

namespace autograsp::sim {

/// Sensor noise of the rendered cameras. Zero means off. Noise is drawn from a
/// stream seeded by SimOptions::seed, so the same seed gives the same images.
struct CameraNoiseOptions {
  double pixel_sigma = 0;    ///< Gaussian noise on each RGB channel, intensity units (0..255)
  double depth_sigma_m = 0;  ///< Gaussian noise on each depth pixel, m
};

/// How to build a SimWorld.
struct SimOptions {
  std::string scene_path;           ///< scene JSON, e.g. models/scenes/pick_place.json
  uint64_t seed = 0;                ///< item placement, lighting and noise all derive from it
  double control_period_s = 0.002;  ///< one Advance(); a whole multiple of the MJCF timestep
  CameraNoiseOptions noise;
  bool randomize_lighting = false;      ///< jitter every light's intensity once, at creation
  double light_intensity_jitter = 0.3;  ///< relative: intensity *= 1 + U(-j, j); in [0, 1)
  /// Fault injection: each Capture() fails with kSensorFailure (a lost frame)
  /// with this probability, drawn from a stream seeded by `seed`; in [0, 1].
  double frame_drop_probability = 0;

  /// Ok, or kInvalidInput naming the bad field.
  Status Check() const;
};

}  // namespace autograsp::sim
