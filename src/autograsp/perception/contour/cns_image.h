#pragma once
/// Contrast-normalized Sobel (CNS) image (paper 000 "Grab a Mug", Sec. II.C,
/// eq. 3): per pixel the Sobel vector divided by the local 3x3-weighted
/// intensity standard deviation,
///
///   cns = sqrt(2) (X * Sx, X * Sy) / sqrt(X^2 * 16 W - (X * W)^2 + r),
///
/// with W = (1 2 1; 2 4 2; 1 2 1), Sx = (1 0 -1; 2 0 -2; 1 0 -1), Sy = Sx^T and
/// `*` a true convolution, so cns points towards increasing intensity. The
/// denominator is 256 times the W-weighted local variance; r (the regularizer,
/// 256 = a variance of one intensity unit^2) avoids 0/0 in flat regions.
/// |cns| <= 1 (Cauchy-Schwarz): 1 for a linear intensity ramp across the 3x3
/// window, sqrt(2/3) = 0.816 at the two pixels beside an ideal one-pixel step.
/// The CNS is invariant to X -> a X + b (a > 0) up to the regularizer.
///
/// Image frame: pixel (u, v) = (column, row), u right, v down; cns x is along
/// +u, y along +v. Border pixels (first/last row and column) are zero.
/// Dimensionless throughout (intensities are 8-bit levels).
#include <cstdint>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// An 8-bit grayscale image, row-major, width*height bytes.
struct GrayImage {
  int width = 0, height = 0;    ///< pixels
  std::vector<uint8_t> pixels;  ///< width*height intensities, row-major
};

/// Converts RGB to gray with the BT.601 luma (77 R + 150 G + 29 B + 128) >> 8.
/// Errors: InvalidInput if width/height <= 0 or rgb.size() != width*height*3.
Result<GrayImage> GrayFromRgb(const robot::CameraImage& image);

/// Options of ComputeCnsImage.
struct CnsOptions {
  /// r in eq. 3, added under the square root, in units of 256 x variance
  /// (intensity levels^2): 256 = a local variance of 1 level^2 (the paper's value).
  double regularizer = 256;
  /// Use the AVX2 path when the CPU has it (checked at run time); false = the
  /// portable scalar implementation of the same 16-bit/float algorithm.
  bool use_simd = true;
  /// InvalidInput if regularizer is not finite or not > 0, or > 1e9.
  Status Check() const;
};

/// The CNS image quantized to int8: cns component c is stored as
/// round(kCnsScale * c) in [-127, 127], interleaved (x, y) per pixel. Rows are
/// padded by kPad zero pixels on every side so that SIMD response evaluation
/// may read past the image border (outside pixels read as zero).
struct CnsImage {
  static constexpr int kCnsScale = 127;  ///< int8 units per 1.0 of cns
  static constexpr int kPad = 16;        ///< zero pixels around the image, each side
  int width = 0, height = 0;             ///< pixels (without padding)
  int stride = 0;                        ///< bytes per padded row = 2 * (width + 2 kPad)
  std::vector<int8_t> data;              ///< (height + 2 kPad) * stride bytes

  /// Pointer to the x component of pixel (u, v); valid for u in
  /// [-kPad, width + kPad), v in [-kPad, height + kPad).
  const int8_t* at(int u, int v) const {
    return data.data() + static_cast<size_t>(v + kPad) * stride + 2 * (u + kPad);
  }
  int8_t* at(int u, int v) {
    return data.data() + static_cast<size_t>(v + kPad) * stride + 2 * (u + kPad);
  }
  /// cns x / y of pixel (u, v) in int8 units; 0 outside the image.
  int x(int u, int v) const { return Inside(u, v) ? at(u, v)[0] : 0; }
  int y(int u, int v) const { return Inside(u, v) ? at(u, v)[1] : 0; }
  bool Inside(int u, int v) const { return u >= 0 && v >= 0 && u < width && v < height; }
};

/// The CNS image in float (dimensionless, |c| <= 1), two planes, row-major.
struct CnsFloatImage {
  int width = 0, height = 0;  ///< pixels
  std::vector<float> cx, cy;  ///< width*height components along +u and +v
};

/// The CNS image of `image`, fast path: separated filters X*(1 2 1)*(-1 0 1)^T,
/// X*(-1 0 1)*(1 2 1)^T, X*(1 2 1)*(1 2 1)^T (and the same for X^2) with
/// 16-bit intermediates (32-bit for the X^2 sums), float only for the
/// reciprocal square root; AVX2 when available and options.use_simd. The
/// AVX2 int8 output uses rsqrt without a Newton step (relative error <=
/// 3.7e-4, about 0.05 int8 levels); the int8 image equals QuantizeCns of the
/// reference within one level.
/// Errors: InvalidInput if width or height < 3, pixels.size() != width*height,
/// or options fail Check().
Result<CnsImage> ComputeCnsImage(const GrayImage& image, const CnsOptions& options = {});

/// As ComputeCnsImage, writing into *out (not null) and reusing its buffer
/// when its width, height and data size already match (no allocation per
/// frame); the border and padding are re-zeroed. On error *out is unchanged.
Status ComputeCnsImageInto(const GrayImage& image, const CnsOptions& options, CnsImage* out);

/// ComputeCnsImage of GrayFromRgb(image). Errors: as both.
Result<CnsImage> ComputeCnsImageFromRgb(const robot::CameraImage& image,
                                        const CnsOptions& options = {});

/// A CNS image at half resolution for coarse search: each pixel (u, v) is the
/// mean (rounded) of the 2x2 block (2u..2u+1, 2v..2v+1) of `cns`; width and
/// height are halved (rounded down). Borders stay zero. An empty image gives
/// an empty image.
CnsImage HalveCnsImage(const CnsImage& cns);

/// The fast path of ComputeCnsImage before int8 quantization (for checking it
/// against the reference; within 1e-3 of it). Errors: as ComputeCnsImage.
Result<CnsFloatImage> ComputeCnsImageFloat(const GrayImage& image, const CnsOptions& options = {});

/// Eq. 3 evaluated literally per pixel with the 3x3 masks in double precision
/// (slow; the ground truth for tests). options.use_simd is ignored.
/// Errors: as ComputeCnsImage.
Result<CnsFloatImage> ComputeCnsImageReference(const GrayImage& image,
                                               const CnsOptions& options = {});

/// Quantizes a float CNS image to int8 (round(127 c), clamped to +-127), with
/// the padding of CnsImage. Border pixels are copied as they are (zero for the
/// outputs above).
CnsImage QuantizeCns(const CnsFloatImage& image);

/// True if the AVX2 paths can run on this CPU.
bool CnsHaveAvx2();

}  // namespace autograsp::perception
