#include "autograsp/perception/contour/cns_response.h"

#include <cmath>
#include <string>

#include "autograsp/perception/contour/simd_internal.h"

#if AUTOGRASP_X86_SIMD
#include <immintrin.h>
#endif

namespace autograsp::perception {
namespace {

// floor((2d)^2 / 2^16) of d = qx kx + qy ky, as pmaddubsw/psubw/paddw/pmulhw do it.
inline int32_t PointSq(const CnsImage& cns, int64_t u, int64_t v, int kx, int ky) {
  if (u < 0 || v < 0 || u >= cns.width || v >= cns.height) return 0;
  const int8_t* p = cns.at(static_cast<int>(u), static_cast<int>(v));
  const int32_t d2 = 2 * (p[0] * kx + p[1] * ky);
  return (d2 * d2) >> 16;
}

enum class Footprint { kOutside, kLoadable, kPartial };

// Where the n x n footprint of shifts starting at (x, y) lies.
inline Footprint Classify(const CnsImage& cns, int64_t x, int64_t y, int n) {
  if (x + n <= 0 || y + n <= 0 || x >= cns.width || y >= cns.height) return Footprint::kOutside;
  if (x >= -CnsImage::kPad && y >= -CnsImage::kPad && x + n <= cns.width + CnsImage::kPad &&
      y + n <= cns.height + CnsImage::kPad) {
    return Footprint::kLoadable;
  }
  return Footprint::kPartial;
}

template <int N>
void AddPointScalar(const CnsImage& cns, const Contour& c, size_t i, int64_t x, int64_t y,
                    int32_t* acc) {
  const int kx = c.normal[2 * i], ky = c.normal[2 * i + 1];
  for (int dy = 0; dy < N; ++dy) {
    for (int dx = 0; dx < N; ++dx) acc[dy * N + dx] += PointSq(cns, x + dx, y + dy, kx, ky);
  }
}

template <int N>
void BlockScalar(const CnsImage& cns, const Contour& c, int x0, int y0, int32_t* acc) {
  for (size_t i = 0; i < c.size(); ++i) {
    const int64_t x = int64_t{c.u[i]} + x0, y = int64_t{c.v[i]} + y0;
    if (Classify(cns, x, y, N) == Footprint::kOutside) continue;
    AddPointScalar<N>(cns, c, i, x, y, acc);
  }
}

#if AUTOGRASP_X86_SIMD
struct PointSimd {
  __m256i coef, corr;
};

__attribute__((target("avx2"))) inline PointSimd Coefs(const Contour& c, size_t i) {
  const int kx = c.normal[2 * i], ky = c.normal[2 * i + 1];
  const int pair = (kx & 0xFF) | ((ky & 0xFF) << 8);
  return {_mm256_set1_epi16(static_cast<int16_t>(pair)),
          _mm256_set1_epi16(static_cast<int16_t>(128 * (kx + ky)))};
}

// Squared products of 16 cns bytes pairs in v (signed int8, as stored).
__attribute__((target("avx2"))) inline __m256i Sq(__m256i v, const PointSimd& k) {
  const __m256i u = _mm256_xor_si256(v, _mm256_set1_epi8(static_cast<char>(0x80)));  // q + 128
  __m256i d = _mm256_sub_epi16(_mm256_maddubs_epi16(u, k.coef), k.corr);
  d = _mm256_add_epi16(d, d);
  return _mm256_mulhi_epi16(d, d);
}

__attribute__((target("avx2"))) void Block8Avx2(const CnsImage& cns, const Contour& c, int x0,
                                                int y0, int32_t* out) {
  __m256i acc[4][2];
  for (auto& a : acc) a[0] = a[1] = _mm256_setzero_si256();
  const __m256i zero = _mm256_setzero_si256();
  for (size_t i = 0; i < c.size(); ++i) {
    const int64_t x = int64_t{c.u[i]} + x0, y = int64_t{c.v[i]} + y0;
    const Footprint f = Classify(cns, x, y, 8);
    if (f == Footprint::kOutside) continue;
    if (f == Footprint::kPartial) {
      AddPointScalar<8>(cns, c, i, x, y, out);
      continue;
    }
    const PointSimd k = Coefs(c, i);
    const int8_t* p = cns.at(static_cast<int>(x), static_cast<int>(y));
    for (int r = 0; r < 4; ++r) {
      const __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 2 * r * cns.stride));
      const __m128i hi =
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + (2 * r + 1) * cns.stride));
      const __m256i sq = Sq(_mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1), k);
      acc[r][0] = _mm256_add_epi32(acc[r][0], _mm256_unpacklo_epi16(sq, zero));
      acc[r][1] = _mm256_add_epi32(acc[r][1], _mm256_unpackhi_epi16(sq, zero));
    }
  }
  // acc[r][0]: row 2r shifts 0-3 | row 2r+1 shifts 0-3; acc[r][1]: shifts 4-7.
  for (int r = 0; r < 4; ++r) {
    alignas(32) int32_t a0[8], a1[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(a0), acc[r][0]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a1), acc[r][1]);
    for (int s = 0; s < 4; ++s) {
      out[2 * r * 8 + s] += a0[s];
      out[2 * r * 8 + 4 + s] += a1[s];
      out[(2 * r + 1) * 8 + s] += a0[4 + s];
      out[(2 * r + 1) * 8 + 4 + s] += a1[4 + s];
    }
  }
}

__attribute__((target("avx2"))) void Block16Avx2(const CnsImage& cns, const Contour& c, int x0,
                                                 int y0, int32_t* out) {
  alignas(32) __m256i acc[16][2];
  for (auto& a : acc) a[0] = a[1] = _mm256_setzero_si256();
  const __m256i zero = _mm256_setzero_si256();
  for (size_t i = 0; i < c.size(); ++i) {
    const int64_t x = int64_t{c.u[i]} + x0, y = int64_t{c.v[i]} + y0;
    const Footprint f = Classify(cns, x, y, 16);
    if (f == Footprint::kOutside) continue;
    if (f == Footprint::kPartial) {
      AddPointScalar<16>(cns, c, i, x, y, out);
      continue;
    }
    const PointSimd k = Coefs(c, i);
    const int8_t* p = cns.at(static_cast<int>(x), static_cast<int>(y));
    for (int r = 0; r < 16; ++r) {
      const __m256i sq =
          Sq(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + r * cns.stride)), k);
      acc[r][0] = _mm256_add_epi32(acc[r][0], _mm256_unpacklo_epi16(sq, zero));
      acc[r][1] = _mm256_add_epi32(acc[r][1], _mm256_unpackhi_epi16(sq, zero));
    }
  }
  // acc[r][0]: shifts 0-3 | 8-11; acc[r][1]: shifts 4-7 | 12-15.
  for (int r = 0; r < 16; ++r) {
    alignas(32) int32_t a0[8], a1[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(a0), acc[r][0]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a1), acc[r][1]);
    for (int s = 0; s < 4; ++s) {
      out[r * 16 + s] += a0[s];
      out[r * 16 + 4 + s] += a1[s];
      out[r * 16 + 8 + s] += a0[4 + s];
      out[r * 16 + 12 + s] += a1[4 + s];
    }
  }
}

#else
// No AVX2 kernels in this build (CnsHaveAvx2() is false): the dispatch below
// never takes these; they are the scalar blocks so that it compiles unchanged.
void Block8Avx2(const CnsImage& cns, const Contour& c, int x0, int y0, int32_t* out) {
  BlockScalar<8>(cns, c, x0, y0, out);
}
void Block16Avx2(const CnsImage& cns, const Contour& c, int x0, int y0, int32_t* out) {
  BlockScalar<16>(cns, c, x0, y0, out);
}
#endif  // AUTOGRASP_X86_SIMD

bool HaveAvx2() { return CnsHaveAvx2(); }

template <size_t M>
std::array<double, M> Normalize(const int32_t* acc, size_t n) {
  std::array<double, M> out{};
  if (n == 0) return out;
  const double scale = 1.0 / (static_cast<double>(n) * kContourFullScale);
  for (size_t i = 0; i < M; ++i) out[i] = acc[i] * scale;
  return out;
}

}  // namespace

Result<Contour> MakeContour(const std::vector<ContourPoint>& points) {
  if (points.empty()) return InvalidInput("MakeContour: no points");
  if (points.size() > static_cast<size_t>(Contour::kMaxPoints)) {
    return InvalidInput("MakeContour: " + std::to_string(points.size()) + " points, at most " +
                        std::to_string(Contour::kMaxPoints));
  }
  Contour c;
  c.u.reserve(points.size());
  c.v.reserve(points.size());
  c.normal.reserve(2 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const ContourPoint& p = points[i];
    if (!std::isfinite(p.normal_rad)) {
      return InvalidInput("MakeContour: point " + std::to_string(i) + " has a non-finite angle");
    }
    if (std::abs(p.u) > Contour::kMaxCoordinate || std::abs(p.v) > Contour::kMaxCoordinate) {
      return InvalidInput("MakeContour: point " + std::to_string(i) + " (" + std::to_string(p.u) +
                          ", " + std::to_string(p.v) + ") beyond +-2^20 px");
    }
    c.u.push_back(p.u);
    c.v.push_back(p.v);
    c.normal.push_back(
        static_cast<int8_t>(std::lround(Contour::kNormalScale * std::cos(p.normal_rad))));
    c.normal.push_back(
        static_cast<int8_t>(std::lround(Contour::kNormalScale * std::sin(p.normal_rad))));
  }
  return c;
}

double ContourResponse(const CnsImage& cns, const Contour& contour, int x0, int y0) {
  if (contour.size() == 0) return 0;
  int64_t sum = 0;
  for (size_t i = 0; i < contour.size(); ++i) {
    sum += PointSq(cns, int64_t{contour.u[i]} + x0, int64_t{contour.v[i]} + y0,
                   contour.normal[2 * i], contour.normal[2 * i + 1]);
  }
  return static_cast<int32_t>(sum) *
         (1.0 / (static_cast<double>(contour.size()) * kContourFullScale));
}

std::vector<double> ContourPointResponses(const CnsImage& cns, const Contour& contour, int x0,
                                          int y0) {
  std::vector<double> r(contour.size());
  for (size_t i = 0; i < contour.size(); ++i) {
    r[i] = PointSq(cns, int64_t{contour.u[i]} + x0, int64_t{contour.v[i]} + y0,
                   contour.normal[2 * i], contour.normal[2 * i + 1]) *
           (1.0 / kContourFullScale);
  }
  return r;
}

std::array<double, 64> ContourResponse8x8(const CnsImage& cns, const Contour& contour, int x0,
                                          int y0, bool use_simd) {
  int32_t acc[64] = {};
  if (use_simd && HaveAvx2()) {
    Block8Avx2(cns, contour, x0, y0, acc);
  } else {
    BlockScalar<8>(cns, contour, x0, y0, acc);
  }
  return Normalize<64>(acc, contour.size());
}

std::array<double, 256> ContourResponse16x16(const CnsImage& cns, const Contour& contour, int x0,
                                             int y0, bool use_simd) {
  int32_t acc[256] = {};
  if (use_simd && HaveAvx2()) {
    Block16Avx2(cns, contour, x0, y0, acc);
  } else {
    BlockScalar<16>(cns, contour, x0, y0, acc);
  }
  return Normalize<256>(acc, contour.size());
}

}  // namespace autograsp::perception
