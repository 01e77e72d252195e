#pragma once
/// The simulated camera's optics and sensor, applied to a rendered image:
/// MuJoCo renders aliased, noiseless pixels that no real camera gives.
#include "autograsp/common/rng.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::sim::scenarios {

/// The lens' point spread as a Gaussian of sigma_px (px; <= 0: none).
void BlurImage(robot::CameraImage* image, double sigma_px);
/// Gaussian noise of `sigma` levels per RGB channel (<= 0: none), rounded
/// and clamped to [0, 255], drawn from `rng`.
void AddPixelNoise(robot::CameraImage* image, double sigma, Rng* rng);

}  // namespace autograsp::sim::scenarios
