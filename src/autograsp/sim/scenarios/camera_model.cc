#include "autograsp/sim/scenarios/camera_model.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace autograsp::sim::scenarios {

void BlurImage(robot::CameraImage* img, double sigma_px) {
  if (sigma_px <= 0) return;
  cv::Mat m(img->height, img->width, CV_8UC3, img->rgb.data());
  cv::GaussianBlur(m, m, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REPLICATE);
}

void AddPixelNoise(robot::CameraImage* img, double sigma, Rng* rng) {
  if (sigma <= 0) return;
  for (auto& c : img->rgb) {
    const double v = c + rng->Normal(sigma);
    c = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
}

}  // namespace autograsp::sim::scenarios
