#pragma once
/// The orientation CNN of paper 002 (Sec. 3.3): the red object's HSV mask,
/// cropped to the smallest square that holds it, resized to 48 x 48 x 1 with
/// its mean subtracted, into six alternating 3x3 convolution / 2x2 max-pool
/// layers (conv, pool, conv, pool, conv, pool), flattened, then six dense
/// layers of decreasing width, tanh after every layer but the last.
///
/// Two output heads (chosen when training, stored in the weights file):
///  - kAngleModulo180 (the paper's): one output y; angle = (180 y) mod 180 deg,
///    trained with the periodic loss of eq. 6. (The fixed factor 180 lets an
///    output of order 1 span the range; the paper does not say how it scales.)
///  - kDoubleAngleVector (a variant): two outputs read as (cos 2t, sin 2t);
///    angle = atan2(s, c) / 2, trained with the squared error of that vector.
///    The mask of t and t + 180 deg is the same, so the paper's single output
///    must jump by 180 deg somewhere on the circle of inputs; this one need not.
///
/// Angles here are in the image frame: 0 = +u (right), increasing towards +v
/// (down), periodic in 180 deg. The torch headers stay in the .cc files.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// Side of the network's square input, px (the paper's 48).
constexpr int kOrientationInputPx = 48;

/// Eq. 6/7's shortest periodic distance between two angles, deg, in [0, 90]:
/// min(|d|, 180 - |d|) with d = (a - b) mod 180. E.g. 179 vs 1 -> 2.
double PeriodicAngleErrorDeg(double a_deg, double b_deg);

/// The network's input from an object's outer contour (px, as
/// ColorBlob::contour_px): the filled contour, rotated by `rotation_rad`
/// about its bounding box's centre (image convention: a direction at angle t
/// goes to t + rotation_rad; 0 for inference, random for augmentation),
/// cropped to the smallest square holding it, area-resized to
/// kOrientationInputPx^2, scaled to [0, 1], minus its own mean.
/// Row-major, kOrientationInputPx^2 values.
/// Errors: InvalidInput for fewer than 3 contour points.
Result<std::vector<float>> OrientationInputFromContour(
    const std::vector<Eigen::Vector2i>& contour_px, double rotation_rad = 0);

/// The input from an image: FindLargestColorBlob(image, blob) then
/// OrientationInputFromContour. Errors as those.
Result<std::vector<float>> OrientationInputFromImage(const robot::CameraImage& image,
                                                     const ColorBlobOptions& blob);

/// The network's output head.
enum class OrientationCnnOutput {
  kAngleModulo180 = 0,     ///< paper: one output, taken modulo 180 deg
  kDoubleAngleVector = 1,  ///< variant: (cos 2t, sin 2t)
};

/// "modulo180" / "vector".
std::string OrientationCnnOutputName(OrientationCnnOutput output);
/// Parses OrientationCnnOutputName's strings. Errors: InvalidInput otherwise.
Result<OrientationCnnOutput> ParseOrientationCnnOutput(const std::string& name);

/// Layer widths. Defaults: conv 8, 16, 32 channels (48 -> 24 -> 12 -> 6 px),
/// dense 256, 128, 64, 32, 16 then the head (1 or 2).
struct OrientationCnnArchitecture {
  OrientationCnnOutput output = OrientationCnnOutput::kAngleModulo180;
  std::vector<int> conv_channels = {8, 16, 32};            ///< three 3x3 convolutions, each >= 1
  std::vector<int> dense_widths = {256, 128, 64, 32, 16};  ///< the five hidden dense layers, >= 1
  /// InvalidInput unless there are 3 conv and 5 dense widths, each in [1, 4096].
  Status Check() const;
};

/// Sets the number of threads libtorch uses in this process (>= 1): the eval
/// timings are one core's (as SetImageThreads for OpenCV).
void SetCnnThreads(int threads);

/// The segmentation the CNN uses by default: ColorBlobOptions{} (red) without
/// subpixel_edges (the network needs only the contour, not the weighted moments).
ColorBlobOptions CnnBlobOptions();

/// The CNN behind OrientationEstimator, loaded from a weights file written by
/// TrainOrientationCnn (orientation_cnn_training.h).
class CnnOrientationEstimator final : public OrientationEstimator {
 public:
  /// Loads `weights_path`. Errors: NotFound if the file does not exist;
  /// InvalidInput naming the file if it is not a weights file of this
  /// network (corrupt, another format, missing or mis-shaped tensors).
  /// `blob` selects the colour (checked: bad options are InvalidInput).
  static Result<std::unique_ptr<CnnOrientationEstimator>> Load(
      const std::string& weights_path, ColorBlobOptions blob = CnnBlobOptions());
  ~CnnOrientationEstimator() override;
  /// "cnn".
  std::string name() const override;
  /// Angle of the largest blob's major axis from the network, rad in [0, pi).
  /// Errors as FindLargestColorBlob.
  Result<double> EstimateAngle(const robot::CameraImage& image) override;
  /// The network's angle for a prepared input (OrientationInputFromContour),
  /// deg in [0, 180). Errors: InvalidInput for a wrong size.
  Result<double> PredictDeg(const std::vector<float>& input) const;
  /// The architecture read from the file.
  const OrientationCnnArchitecture& architecture() const;

 private:
  CnnOrientationEstimator();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autograsp::perception
