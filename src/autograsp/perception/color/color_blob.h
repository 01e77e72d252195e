#pragma once
/// HSV colour segmentation (paper 002, Sec. 3.1): threshold an RGB image in
/// HSV, clean the binary mask with a morphological opening then closing, and
/// describe the largest remaining blob by its filled contour's moments.
///
/// Image frame: pixel (u, v) = (column, row), u right, v down, origin at the
/// centre of the top-left pixel (OpenCV convention). All quantities in pixels.
#include <Eigen/Core>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// A box in HSV space in OpenCV's 8-bit scale: hue in [0, 180) (degrees / 2),
/// saturation and value in [0, 255]. A pixel passes if its hue is in
/// [h_lo, h_hi] (or, when h_lo > h_hi, in [h_lo, 179] U [0, h_hi]: the
/// wrap-around used for red), saturation >= s_min and value >= v_min.
struct HsvRange {
  int h_lo = 0;   ///< lowest hue, [0, 179]
  int h_hi = 0;   ///< highest hue, [0, 179]; < h_lo means wrap through 0
  int s_min = 0;  ///< lowest saturation, [0, 255]
  int v_min = 0;  ///< lowest value (brightness), [0, 255]
};

/// Saturated red (MuJoCo rgba 1 0 0 under its default headlight and lights):
/// hue 170..8 (wrapping), S >= 120, V >= 40.
HsvRange DefaultRedRange();
/// Saturated green (rgba 0 1 0): hue 45..80, S >= 120, V >= 40.
HsvRange DefaultGreenRange();
/// Saturated blue (rgba 0 0 1): hue 105..130, S >= 120, V >= 40.
HsvRange DefaultBlueRange();
/// Saturated yellow (rgba 1 1 0, hue 30): hue 20..38, S >= 120, V >= 40.
HsvRange DefaultYellowRange();
/// Saturated magenta (rgba 1 0 1, hue 150): hue 140..162, S >= 120, V >= 40
/// (clear of red's 170..8).
HsvRange DefaultMagentaRange();

/// Options of FindLargestColorBlob.
struct ColorBlobOptions {
  HsvRange range = DefaultRedRange();  ///< which pixels belong to the colour
  int open_kernel_px = 5;   ///< elliptical opening (removes specks) diameter, px; 0 or 1 = off
  int close_kernel_px = 5;  ///< elliptical closing (fills gaps) diameter, px; 0 or 1 = off
  double min_area_px = 30;  ///< smallest accepted blob (its area_px), px^2
  /// Weight the one-pixel band around the blob's boundary by the estimated
  /// coverage of anti-aliased edge pixels (see ColorBlob::centroid_px);
  /// false = the paper's plain binary mask moments.
  bool subpixel_edges = true;
  /// InvalidInput if a hue is outside [0, 179], s_min/v_min outside [0, 255],
  /// a kernel is negative or larger than 63 px, or min_area_px is negative/NaN.
  Status Check() const;
};

/// The largest blob of one colour.
struct ColorBlob {
  /// Centroid (first moments / area) of the filled largest contour, px. With
  /// subpixel_edges each pixel on the boundary band weighs its estimated
  /// coverage, c = <p - bg, obj - bg> / |obj - bg|^2 from the local mean
  /// colours just inside (obj) and just outside (bg), so anti-aliased edges
  /// give a sub-pixel centroid; otherwise every pixel of the filled contour
  /// weighs 1 (accurate to the pixel grid's quantization, ~0.1-0.4 px).
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  /// Area of the filled contour (holes inside it count), the sum of the
  /// weights above, px^2.
  double area_px = 0;
  /// Axis-aligned bounding box (x, y, width, height) of the contour, px.
  Eigen::Vector4i bbox_px = Eigen::Vector4i::Zero();
  /// Image-frame angle of the major inertia axis, from the (weighted) second
  /// central moments: rad in [0, pi), 0 = +u (right), increasing towards +v (down).
  /// Undefined (0) for a blob with equal principal moments (a disc).
  double major_axis_angle_rad = 0;
  /// sqrt(major / minor principal second moment), each with the 1/12 px^2 of
  /// a pixel's own extent added; >= 1 (1 = no preferred axis). For a w x h
  /// rectangle it is about w / h.
  double elongation = 1;
  /// Outer contour, every boundary pixel in order (OpenCV CHAIN_APPROX_NONE), px.
  std::vector<Eigen::Vector2i> contour_px;
};

/// Finds the largest blob of `options.range` in `image`.
/// Errors: InvalidInput for a bad image (size <= 0, rgb.size() !=
/// width*height*3) or bad options; NotFound if no blob of at least
/// min_area_px survives the morphology.
Result<ColorBlob> FindLargestColorBlob(const robot::CameraImage& image,
                                       const ColorBlobOptions& options);

/// The same for several colours at once: the image is converted to HSV once.
/// Returns one Result per entry of `options`, in order. A bad image makes
/// every entry InvalidInput; bad options make that entry InvalidInput.
/// Morphology and contours run only on the region around pixels that
/// survive the opening's erosion, so cost is dominated by the HSV conversion
/// (about 0.4 ms per 640x480 image and 0.1 ms per colour on one core).
/// Full-image buffers are kept per calling thread (thread_local, about 2 MB
/// at 640x480) so that frames do not fault in fresh pages; thread-safe.
std::vector<Result<ColorBlob>> FindLargestColorBlobs(const robot::CameraImage& image,
                                                     const std::vector<ColorBlobOptions>& options);

}  // namespace autograsp::perception

namespace autograsp::perception {

/// True if the outlines of `a` and `b` come within `max_gap_px` of each other
/// (the blobs touch in the image: one may hide part of the other).
bool BlobsTouch(const ColorBlob& a, const ColorBlob& b, double max_gap_px = 2.0);

}  // namespace autograsp::perception
