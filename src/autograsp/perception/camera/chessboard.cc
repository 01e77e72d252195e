#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {

Status ChessboardSpec::Check() const {
  std::ostringstream os;
  if (cols < 3 || rows < 3) {
    os << "ChessboardSpec: " << cols << "x" << rows
       << " inner corners; expected at least 3 in each direction";
  } else if (cols == rows) {
    os << "ChessboardSpec: " << cols << "x" << rows
       << " inner corners is square; use a board with cols != rows so its corner order is "
          "unambiguous";
  } else if (!(square_m > 0) || !std::isfinite(square_m)) {
    os << "ChessboardSpec: square_m " << square_m << " must be a positive number of metres";
  } else {
    return Status::Ok();
  }
  return InvalidInput(os.str());
}

std::vector<Eigen::Vector3d> ChessboardObjectPoints(const ChessboardSpec& spec) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(std::max(spec.cols * spec.rows, 0)));
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c) out.emplace_back(c * spec.square_m, r * spec.square_m, 0);
  return out;
}

Result<std::vector<Eigen::Vector2d>> FindChessboardCorners(const robot::CameraImage& image,
                                                           const ChessboardSpec& spec) {
  AG_RETURN_IF_ERROR(spec.Check());
  AG_RETURN_IF_ERROR(internal::ValidateImage(image, "FindChessboardCorners"));
  Result<std::vector<cv::Point2f>> corners = internal::DetectCorners(image, spec);
  if (!corners.ok()) return corners.status();
  std::vector<Eigen::Vector2d> out;
  out.reserve(corners->size());
  for (const cv::Point2f& p : *corners) out.emplace_back(p.x, p.y);
  return out;
}

namespace internal {

void CanonicalizeCornerOrder(int cols, int rows, std::vector<cv::Point2f>* corners) {
  std::vector<cv::Point2f>& p = *corners;
  CV_Assert(static_cast<int>(p.size()) == cols * rows);
  auto at = [&](int r, int c) -> cv::Point2f& { return p[r * cols + c]; };
  // Handedness: the row direction (first row, first to last corner) crossed
  // with the column direction (first column, first to last row).
  const cv::Point2f a = at(0, cols - 1) - at(0, 0);
  const cv::Point2f b = at(rows - 1, 0) - at(0, 0);
  if (a.x * b.y - a.y * b.x < 0) {
    // Mirror the columns: a left-handed detection of the same grid.
    for (int r = 0; r < rows; ++r) std::reverse(p.begin() + r * cols, p.begin() + (r + 1) * cols);
  }
  const cv::Point2f& first = p.front();
  const cv::Point2f& last = p.back();
  if (last.x + last.y < first.x + first.y) std::reverse(p.begin(), p.end());  // 180-degree turn
}

Result<std::vector<cv::Point2f>> DetectCorners(const robot::CameraImage& image,
                                               const ChessboardSpec& spec) {
  cv::Mat gray;
  cv::cvtColor(WrapRgb(image), gray, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(spec.cols, spec.rows);
  const bool found = cv::findChessboardCorners(
      gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found || static_cast<int>(corners.size()) != spec.cols * spec.rows) {
    std::ostringstream os;
    os << "chessboard with " << spec.cols << "x" << spec.rows
       << " inner corners not found in image of camera '" << image.camera << "'";
    return NotFound(os.str());
  }
  // Sub-pixel window: about a third of the smallest corner spacing, so the
  // window never reaches a neighbouring corner.
  double min_spacing = 1e9;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c + 1 < spec.cols; ++c)
      min_spacing = std::min<double>(
          min_spacing, cv::norm(corners[r * spec.cols + c + 1] - corners[r * spec.cols + c]));
  for (int r = 0; r + 1 < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c)
      min_spacing = std::min<double>(
          min_spacing, cv::norm(corners[(r + 1) * spec.cols + c] - corners[r * spec.cols + c]));
  const int half = std::clamp(static_cast<int>(min_spacing / 3), 2, 11);
  cv::cornerSubPix(gray, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  CanonicalizeCornerOrder(spec.cols, spec.rows, &corners);
  return corners;
}

std::vector<cv::Point3f> ObjectPointsCv(const ChessboardSpec& spec) {
  std::vector<cv::Point3f> out;
  for (const Eigen::Vector3d& p : ChessboardObjectPoints(spec))
    out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                     static_cast<float>(p.z()));
  return out;
}

cv::Mat KToCv(const CameraIntrinsics& in) { return ToCvMat(in.K); }
cv::Mat DistToCv(const CameraIntrinsics& in) { return ToCvMat(in.dist.transpose()); }

}  // namespace internal
}  // namespace autograsp::perception
