#pragma once
/// Estimators of an object's in-image orientation (paper 002 uses a CNN,
/// Sec. 3.3; the moments estimator is the model-free baseline). Implementations
/// are chosen by name() from a task or config file (docs/design.md convention 10).
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// Estimates the image-frame angle of the target object's major axis.
class OrientationEstimator {
 public:
  virtual ~OrientationEstimator() = default;
  /// Stable name used to select the implementation, e.g. "moments".
  virtual std::string name() const = 0;
  /// Image-frame angle of the object's major axis: rad in [0, pi), 0 = +u
  /// (right), increasing towards +v (down); the axis has no head, so the
  /// angle is periodic in pi. Errors: InvalidInput for a bad image, NotFound
  /// if the object is not visible; implementations may add others.
  virtual Result<double> EstimateAngle(const robot::CameraImage& image) = 0;
};

/// Angle of the major inertia axis of the largest blob of one colour (by
/// default red), from its second central moments (ColorBlob).
class MomentsOrientationEstimator final : public OrientationEstimator {
 public:
  /// `options` selects the colour and the mask clean-up; they are checked
  /// here: invalid options throw UsageError (a caller's bug).
  explicit MomentsOrientationEstimator(ColorBlobOptions options = {});
  /// "moments".
  std::string name() const override;
  /// The blob's major_axis_angle_rad. Errors as FindLargestColorBlob.
  Result<double> EstimateAngle(const robot::CameraImage& image) override;
  /// The colour options in use.
  const ColorBlobOptions& options() const { return options_; }

 private:
  ColorBlobOptions options_;
};

}  // namespace autograsp::perception
