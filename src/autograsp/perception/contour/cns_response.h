#pragma once
/// Contour response on a CNS image (paper 000 "Grab a Mug", Sec. II.B-II.D,
/// eq. 1, 4, 5): how much the image looks like an intensity edge along a
/// contour. For contour points p_i with unit normals n_i = (cos t_i, sin t_i),
///
///   cresp = (1/N) sum_i (n_i . cns(p_i))^2 = (1/N) sum_i cos^2(t_i - angle cns) |cns|^2,
///
/// the discrete mean form of eq. 1 with resp of eq. 4. Normalization: 1.0 is
/// a perfect edge, i.e. every point lies on a linear intensity ramp across its
/// 3x3 window (|cns| = 1) whose gradient is parallel (or anti-parallel: the
/// square ignores the sign) to the normal; an ideal one-pixel-sharp step gives
/// 2/3 on the pixels beside it, a flat region or a normal perpendicular to the
/// gradient 0. Points outside the image contribute 0 but still count in N.
///
/// Fixed-point evaluation (exactly the same in the scalar and SIMD paths):
/// cns components are int8 q = round(127 c) (CnsImage), normals int8
/// k = round(90 cos t), round(90 sin t) (Contour; 90 keeps the unsigned x
/// signed byte products of pmaddubsw, with the cns shifted by 128, from
/// saturating int16). Per point d = qx kx + qy ky (pmaddubsw minus the
/// correction 128 (kx + ky)), s = floor((2d)^2 / 2^16) (pmulhw), summed in
/// int32; cresp = sum s / (N kFullScale) with kFullScale = (2*127*90)^2 / 2^16.
/// Quantization error is about +-2% of the value (normals rounded to 1/90,
/// small terms below ~1e-4 truncated to 0).
///
/// Image frame: u right, v down (pixels); a normal angle t is measured from
/// +u towards +v, radians.
#include <array>
#include <cstdint>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/perception/contour/cns_image.h"

namespace autograsp::perception {

/// One contour point: integer pixel position and the contour normal's angle.
struct ContourPoint {
  int u = 0, v = 0;       ///< pixel column and row, px
  double normal_rad = 0;  ///< normal direction, rad from +u towards +v
};

/// A contour prepared for response evaluation: positions and int8 normals.
struct Contour {
  static constexpr int kNormalScale = 90;  ///< int8 units per 1.0 of cos/sin
  static constexpr int kMaxPoints = 100000;
  static constexpr int kMaxCoordinate = 1 << 20;  ///< largest |u|, |v|, px
  std::vector<int32_t> u, v;                      ///< positions, px
  std::vector<int8_t> normal;                     ///< interleaved round(90 cos t), round(90 sin t)
  size_t size() const { return u.size(); }
};

/// Full-scale value of one point's fixed-point squared product, (2*127*90)^2 / 2^16.
constexpr double kContourFullScale = (2.0 * 127 * 90) * (2.0 * 127 * 90) / 65536.0;

/// Builds a Contour. Errors: InvalidInput if `points` is empty or has more
/// than kMaxPoints points, an angle is not finite, or |u| or |v| > kMaxCoordinate.
Result<Contour> MakeContour(const std::vector<ContourPoint>& points);

/// Response in [0, ~1] of `contour` shifted by (x0, y0) px (see the file
/// comment for the normalization). An empty contour gives 0.
/// Shifts must keep |u + x0|, |v + y0| below 2^30.
double ContourResponse(const CnsImage& cns, const Contour& contour, int x0, int y0);

/// Each point's term of ContourResponse (same shift, same fixed point): the
/// values whose mean ContourResponse is, in [0, ~1] (0 outside the image).
std::vector<double> ContourPointResponses(const CnsImage& cns, const Contour& contour, int x0,
                                          int y0);

/// The 64 responses of `contour` shifted by (x0 + dx, y0 + dy), dx, dy in
/// [0, 7], at index dy * 8 + dx; equal exactly to 64 ContourResponse calls.
/// use_simd: AVX2 (pmaddubsw) when the CPU has it, else a scalar loop.
std::array<double, 64> ContourResponse8x8(const CnsImage& cns, const Contour& contour, int x0,
                                          int y0, bool use_simd = true);

/// As ContourResponse8x8 for dx, dy in [0, 15], index dy * 16 + dx.
std::array<double, 256> ContourResponse16x16(const CnsImage& cns, const Contour& contour, int x0,
                                             int y0, bool use_simd = true);

}  // namespace autograsp::perception
