#include "autograsp/perception/color/color_blob.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace {

constexpr int kMaxKernelPx = 63;

bool InRange(int x, int lo, int hi) { return x >= lo && x <= hi; }

/// Binary mask (0/255) of the pixels inside `r`, from the H, S, V planes.
/// One branch-free pass that the compiler vectorizes (cv::inRange on three
/// channels ANDs them byte by byte and is several times slower). Hue wraps:
/// d = (h - h_lo) mod 180 is compared with the span (h_hi - h_lo) mod 180.
void Threshold(const cv::Mat planes[3], const HsvRange& r, cv::Mat* mask) {
  mask->create(planes[0].size(), CV_8UC1);
  const uint8_t lo = static_cast<uint8_t>(r.h_lo);
  const uint8_t span = static_cast<uint8_t>((r.h_hi - r.h_lo + 180) % 180);
  const uint8_t add = static_cast<uint8_t>(180 - r.h_lo);
  const uint8_t s_min = static_cast<uint8_t>(r.s_min), v_min = static_cast<uint8_t>(r.v_min);
  const int n = static_cast<int>(planes[0].total());
  const uint8_t* H = planes[0].ptr<uint8_t>();
  const uint8_t* S = planes[1].ptr<uint8_t>();
  const uint8_t* V = planes[2].ptr<uint8_t>();
  uint8_t* out = mask->ptr<uint8_t>();
  for (int i = 0; i < n; ++i) {
    const uint8_t h = H[i];
    const uint8_t d = h >= lo ? static_cast<uint8_t>(h - lo) : static_cast<uint8_t>(h + add);
    out[i] = ((d <= span) & (S[i] >= s_min) & (V[i] >= v_min)) ? 255 : 0;
  }
}

cv::Mat Kernel(int diameter_px) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(diameter_px, diameter_px));
}

/// Per-pixel weight of the blob: 1 inside, 0 outside and, where
/// `subpixel` is set, the estimated coverage on the one-pixel band around
/// the boundary. An anti-aliased edge pixel is a blend c*obj + (1-c)*bg of
/// the object's and the background's colours; with obj and bg taken as the
/// local (7x7) means of the surely-inside and surely-outside pixels,
/// c = <p - bg, obj - bg> / |obj - bg|^2, clamped to [0, 1]. Where the two
/// are too alike (or either is missing) the binary membership is kept.
/// `filled` is the filled contour (0/1) and `rgb` the image, both over the
/// same region.
cv::Mat BlobWeights(const cv::Mat& filled, const cv::Mat& rgb, bool subpixel) {
  cv::Mat weights;
  filled.convertTo(weights, CV_32F);
  if (!subpixel) return weights;
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat inside, grown;
  // Border values: erosion treats outside the region as inside and
  // dilation as outside, so a blob cut by the image border keeps full
  // weight there.
  cv::erode(filled, inside, k3);
  cv::dilate(filled, grown, k3);
  const cv::Mat outside = 1 - grown;
  cv::Mat rgb_f, in_f, out_f;
  rgb.convertTo(rgb_f, CV_32FC3);
  inside.convertTo(in_f, CV_32F);
  outside.convertTo(out_f, CV_32F);
  cv::Mat in3, out3, sum_in, sum_out, n_in, n_out;
  cv::merge(std::vector<cv::Mat>{in_f, in_f, in_f}, in3);
  cv::merge(std::vector<cv::Mat>{out_f, out_f, out_f}, out3);
  const cv::Size win(7, 7);
  const cv::Point anchor(-1, -1);
  cv::boxFilter(rgb_f.mul(in3), sum_in, -1, win, anchor, false, cv::BORDER_CONSTANT);
  cv::boxFilter(rgb_f.mul(out3), sum_out, -1, win, anchor, false, cv::BORDER_CONSTANT);
  cv::boxFilter(in_f, n_in, -1, win, anchor, false, cv::BORDER_CONSTANT);
  cv::boxFilter(out_f, n_out, -1, win, anchor, false, cv::BORDER_CONSTANT);
  constexpr float kMinContrastSq = 30.f * 30.f;  // 8-bit RGB levels squared
  for (int y = 0; y < filled.rows; ++y) {
    const uint8_t* in_row = inside.ptr<uint8_t>(y);
    const uint8_t* grown_row = grown.ptr<uint8_t>(y);
    const cv::Vec3f* p = rgb_f.ptr<cv::Vec3f>(y);
    const cv::Vec3f* si = sum_in.ptr<cv::Vec3f>(y);
    const cv::Vec3f* so = sum_out.ptr<cv::Vec3f>(y);
    const float* ni = n_in.ptr<float>(y);
    const float* no = n_out.ptr<float>(y);
    float* w = weights.ptr<float>(y);
    for (int x = 0; x < filled.cols; ++x) {
      if (in_row[x] || !grown_row[x]) continue;  // not on the boundary band
      if (ni[x] < 1 || no[x] < 1) continue;
      const cv::Vec3f obj = si[x] / ni[x], bg = so[x] / no[x];
      const cv::Vec3f d = obj - bg;
      const float dd = d.dot(d);
      if (dd < kMinContrastSq) continue;
      w[x] = std::clamp((p[x] - bg).dot(d) / dd, 0.f, 1.f);
    }
  }
  return weights;
}

/// Moments-based description of contour `contour` (image coordinates).
ColorBlob Describe(const std::vector<cv::Point>& contour, const cv::Mat& rgb, bool subpixel) {
  const cv::Rect tight = cv::boundingRect(contour);
  // Four pixels of margin hold the outer band and the 7x7 background samples.
  const cv::Rect box = cv::Rect(tight.x - 4, tight.y - 4, tight.width + 8, tight.height + 8) &
                       cv::Rect(0, 0, rgb.cols, rgb.rows);
  cv::Mat filled = cv::Mat::zeros(box.size(), CV_8UC1);
  const std::vector<std::vector<cv::Point>> one{contour};
  cv::drawContours(filled, one, 0, cv::Scalar(1), cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX,
                   -box.tl());
  const cv::Mat weights = BlobWeights(filled, rgb(box), subpixel);
  const cv::Moments m = cv::moments(weights, /*binaryImage=*/false);

  ColorBlob blob;
  blob.area_px = m.m00;
  blob.centroid_px = Eigen::Vector2d(m.m10 / m.m00 + box.x, m.m01 / m.m00 + box.y);
  blob.bbox_px = Eigen::Vector4i(tight.x, tight.y, tight.width, tight.height);
  // Covariance of the pixel positions; a pixel's own extent adds 1/12 px^2.
  const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
  double angle = 0.5 * std::atan2(2 * b, a - c);  // (-pi/2, pi/2]
  if (angle < 0) angle += M_PI;
  if (angle >= M_PI) angle -= M_PI;
  blob.major_axis_angle_rad = angle;
  const double mean = 0.5 * (a + c);
  const double half_diff = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double lmax = mean + half_diff + 1.0 / 12,
               lmin = std::max(mean - half_diff, 0.0) + 1.0 / 12;
  blob.elongation = std::sqrt(lmax / lmin);
  blob.contour_px.reserve(contour.size());
  for (const cv::Point& p : contour) blob.contour_px.emplace_back(p.x, p.y);
  return blob;
}

/// Full-image buffers reused from call to call on the same thread, so the
/// hot path does not fault in fresh pages for every frame (about 2 MB per
/// thread at 640x480).
struct Workspace {
  cv::Mat hsv, planes[3], mask, eroded;
};

Workspace& ThreadWorkspace() {
  thread_local Workspace ws;
  return ws;
}

/// Mask -> opening -> closing -> largest contour, with the morphology after
/// the first erosion confined to the region around the surviving pixels. The
/// result is identical to full-image morphologyEx(OPEN) then (CLOSE): outside
/// the bounding box of the eroded mask grown by r_open + 2 r_close + 1 every
/// intermediate image is zero, and both use OpenCV's default morphology
/// border (erode: outside = 255, dilate: outside = 0).
Result<ColorBlob> BlobFromPlanes(const cv::Mat planes[3], const cv::Mat& rgb,
                                 const ColorBlobOptions& o, Workspace* ws) {
  cv::Mat& mask = ws->mask;
  Threshold(planes, o.range, &mask);
  const bool do_open = o.open_kernel_px > 1, do_close = o.close_kernel_px > 1;
  const cv::Mat open_k = do_open ? Kernel(o.open_kernel_px) : cv::Mat();
  const cv::Mat close_k = do_close ? Kernel(o.close_kernel_px) : cv::Mat();
  cv::Mat& eroded = ws->eroded;
  if (do_open) {
    cv::erode(mask, eroded, open_k);
  } else {
    mask.copyTo(eroded);
  }
  const cv::Rect seeds = cv::boundingRect(eroded);
  if (seeds.area() == 0) return NotFound("no pixel of the colour survives the opening");
  const int margin =
      (do_open ? o.open_kernel_px / 2 : 0) + 2 * (do_close ? o.close_kernel_px / 2 : 0) + 1;
  const cv::Rect roi = cv::Rect(seeds.x - margin, seeds.y - margin, seeds.width + 2 * margin,
                                seeds.height + 2 * margin) &
                       cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat work = eroded(roi).clone();
  if (do_open) cv::dilate(work, work, open_k);
  if (do_close) {
    cv::dilate(work, work, close_k);
    cv::erode(work, work, close_k);
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(work, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
  int best = -1;
  double best_area = -1;
  for (size_t i = 0; i < contours.size(); ++i) {
    // Polygon area ranks blobs; a one-pixel-wide blob has polygon area 0 but
    // still ranks by its point count.
    const double area = cv::contourArea(contours[i]) + 1e-6 * contours[i].size();
    if (area > best_area) {
      best_area = area;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return NotFound("no blob of the colour survives the morphology");
  ColorBlob blob = Describe(contours[best], rgb, o.subpixel_edges);
  if (blob.area_px < o.min_area_px) {
    std::ostringstream os;
    os << "largest blob of the colour has " << blob.area_px << " px^2 < min_area_px "
       << o.min_area_px;
    return NotFound(os.str());
  }
  return blob;
}

}  // namespace

HsvRange DefaultRedRange() { return {170, 8, 120, 40}; }
HsvRange DefaultGreenRange() { return {45, 80, 120, 40}; }
HsvRange DefaultBlueRange() { return {105, 130, 120, 40}; }
HsvRange DefaultYellowRange() { return {20, 38, 120, 40}; }
HsvRange DefaultMagentaRange() { return {140, 162, 120, 40}; }

Status ColorBlobOptions::Check() const {
  std::ostringstream os;
  if (!InRange(range.h_lo, 0, 179) || !InRange(range.h_hi, 0, 179)) {
    os << "ColorBlobOptions: hue range [" << range.h_lo << ", " << range.h_hi
       << "] must lie in [0, 179] (OpenCV 8-bit hue = degrees / 2)";
  } else if (!InRange(range.s_min, 0, 255) || !InRange(range.v_min, 0, 255)) {
    os << "ColorBlobOptions: s_min " << range.s_min << " and v_min " << range.v_min
       << " must lie in [0, 255]";
  } else if (!InRange(open_kernel_px, 0, kMaxKernelPx) ||
             !InRange(close_kernel_px, 0, kMaxKernelPx)) {
    os << "ColorBlobOptions: open_kernel_px " << open_kernel_px << " and close_kernel_px "
       << close_kernel_px << " must lie in [0, " << kMaxKernelPx << "]";
  } else if (!(min_area_px >= 0) || !std::isfinite(min_area_px)) {
    os << "ColorBlobOptions: min_area_px " << min_area_px << " must be finite and >= 0";
  } else {
    return Status::Ok();
  }
  return InvalidInput(os.str());
}

std::vector<Result<ColorBlob>> FindLargestColorBlobs(const robot::CameraImage& image,
                                                     const std::vector<ColorBlobOptions>& options) {
  const Status valid = internal::ValidateImage(image, "FindLargestColorBlobs");
  if (!valid.ok()) return std::vector<Result<ColorBlob>>(options.size(), Result<ColorBlob>(valid));
  const cv::Mat rgb = internal::WrapRgb(image);
  Workspace& ws = ThreadWorkspace();
  cv::cvtColor(rgb, ws.hsv, cv::COLOR_RGB2HSV);
  cv::split(ws.hsv, ws.planes);
  std::vector<Result<ColorBlob>> out;
  out.reserve(options.size());
  for (const ColorBlobOptions& o : options) {
    const Status ok = o.Check();
    out.push_back(ok.ok() ? BlobFromPlanes(ws.planes, rgb, o, &ws) : Result<ColorBlob>(ok));
  }
  return out;
}

Result<ColorBlob> FindLargestColorBlob(const robot::CameraImage& image,
                                       const ColorBlobOptions& options) {
  return std::move(FindLargestColorBlobs(image, {options}).front());
}

}  // namespace autograsp::perception

namespace autograsp::perception {

bool BlobsTouch(const ColorBlob& a, const ColorBlob& b, double max_gap_px) {
  const int g = static_cast<int>(std::ceil(max_gap_px));
  const Eigen::Vector4i& p = a.bbox_px;
  const Eigen::Vector4i& q = b.bbox_px;
  if (p[0] - g > q[0] + q[2] || q[0] - g > p[0] + p[2] || p[1] - g > q[1] + q[3] ||
      q[1] - g > p[1] + p[3]) {
    return false;
  }
  const double g2 = max_gap_px * max_gap_px;
  for (const auto& u : a.contour_px) {
    if (u.x() < q[0] - g || u.x() > q[0] + q[2] + g || u.y() < q[1] - g || u.y() > q[1] + q[3] + g)
      continue;
    for (const auto& v : b.contour_px) {
      if ((u - v).cast<double>().squaredNorm() <= g2) return true;
    }
  }
  return false;
}

}  // namespace autograsp::perception
