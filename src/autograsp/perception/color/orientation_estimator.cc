#include "autograsp/perception/color/orientation_estimator.h"

#include "autograsp/common/check.h"

namespace autograsp::perception {

MomentsOrientationEstimator::MomentsOrientationEstimator(ColorBlobOptions options)
    : options_(options) {
  const Status s = options_.Check();
  if (!s.ok())
    throw UsageError("MomentsOrientationEstimator: expected valid ColorBlobOptions, got " +
                     s.message() + "; hint: start from ColorBlobOptions{} and edit the range");
}

std::string MomentsOrientationEstimator::name() const { return "moments"; }

Result<double> MomentsOrientationEstimator::EstimateAngle(const robot::CameraImage& image) {
  Result<ColorBlob> blob = FindLargestColorBlob(image, options_);
  if (!blob.ok()) return blob.status();
  return blob->major_axis_angle_rad;
}

}  // namespace autograsp::perception
