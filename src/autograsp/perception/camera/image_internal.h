#pragma once
/// Private helpers shared by the perception sources: CameraImage validation,
/// zero-copy OpenCV views, and Eigen <-> OpenCV matrix conversion. Includes
/// OpenCV, so it must never be included from a public header.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception::internal {

/// Ok if `image` has positive size and width*height*3 RGB bytes, else
/// InvalidInput naming the camera, `what` it was for and the sizes seen.
Status ValidateImage(const robot::CameraImage& image, const std::string& what);

/// A CV_8UC3 header over image.rgb (RGB order), no copy. The caller must
/// have validated the image and must not write through the returned Mat.
cv::Mat WrapRgb(const robot::CameraImage& image);

/// Copies a fixed-size Eigen matrix into a CV_64F Mat.
template <typename Derived>
cv::Mat ToCvMat(const Eigen::MatrixBase<Derived>& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

/// Copies a CV Mat (any float type, exactly R x C, or R*C elements in one
/// row/column when R or C is 1) into a fixed-size Eigen matrix.
template <int R, int C>
Eigen::Matrix<double, R, C> FromCvMat(const cv::Mat& m) {
  cv::Mat d;
  m.convertTo(d, CV_64F);
  Eigen::Matrix<double, R, C> out;
  if (d.rows == R && d.cols == C) {
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < C; ++c) out(r, c) = d.at<double>(r, c);
  } else {
    CV_Assert(static_cast<int>(d.total()) == R * C && d.isContinuous());
    const double* p = d.ptr<double>();
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < C; ++c) out(r, c) = p[r * C + c];
  }
  return out;
}

}  // namespace autograsp::perception::internal
