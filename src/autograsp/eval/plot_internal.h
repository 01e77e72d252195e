#pragma once
// Pieces the eval's pictures share (pr_curve.png, convergence.png, sweep.png,
// summary.png); not a public API.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "autograsp/common/files.h"
#include "autograsp/common/status.h"

namespace autograsp::eval::internal {

/// Black anti-aliased text with its baseline's left end at `at`.
inline void PutLabel(cv::Mat* img, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(*img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

/// The PNG bytes of `img`. Errors: Internal naming `what` if encoding fails.
inline Result<std::string> EncodePng(const cv::Mat& img, const std::string& what) {
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) return Internal(what + ": PNG encoding failed");
  return std::string(png.begin(), png.end());
}

/// `img` as a PNG file at `path` (through a temporary file and a rename).
inline Status WritePng(const std::string& path, const cv::Mat& img) {
  Result<std::string> png = EncodePng(img, path);
  if (!png.ok()) return png.status();
  return WriteFileAtomic(path, *png);
}

}  // namespace autograsp::eval::internal
