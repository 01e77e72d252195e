// AVX2 row kernels of the fast CNS path. Each function is compiled for AVX2
// with a target attribute (no global -mavx2); cns_image.cc calls them only
// after __builtin_cpu_supports("avx2"). Tails fall back to the scalar kernels'
// per-pixel arithmetic, so results do not depend on the image width.
#include "autograsp/perception/contour/simd_internal.h"

#if !AUTOGRASP_X86_SIMD
#error "x86-64 only: src/autograsp/perception/CMakeLists.txt leaves this file out elsewhere"
#endif

#include <immintrin.h>

#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_image_internal.h"

namespace autograsp::perception::internal {
namespace {

constexpr float kSqrt2f = 1.41421356237309505f;

// Layout of the AVX2 horizontal pass: h and hd in natural order; hq per block
// of 16 pixels starting at x in the order of unpacklo/unpackhi_epi16:
// hq[x + 0..7] = pixels {0-3, 8-11}, hq[x + 8..15] = pixels {4-7, 12-15}.
// The AVX2 vertical pass reads the same blocks; the scalar tails
// The remainder after the last full block is covered by one more block
// starting at w - 17 (overlapping, recomputing identical values) whose hq goes
// to the extra slot hq[w .. w + 15] (row buffers hold w + 16 entries), so the
// previous block's permuted hq stays intact. Images narrower than 18 px use
// the scalar kernels for the remainder (natural order on both sides).

struct Block16 {
  __m256 gx[2], gy[2];  // [0]: pixels {0-3, 8-11}, [1]: {4-7, 12-15}
  __m256 inv[2];        // 1 / sqrt(d + reg), same order
};

// Block at x; its hq values are at hq_at[k] (r.hq[k] + x, or the extra slot
// of the last, overlapping block).
__attribute__((target("avx2"))) inline Block16 Vertical16(const CnsRows& r, int x,
                                                          const int32_t* const* hq_at, __m256 reg,
                                                          bool newton) {
#define ld16(p) _mm256_loadu_si256(reinterpret_cast<const __m256i*>((p) + x))
#define ld32(p, o) _mm256_loadu_si256(reinterpret_cast<const __m256i*>((p) + (o)))
  const __m256i zero = _mm256_setzero_si256();
  const __m256i hd1 = ld16(r.hd[1]), h0 = ld16(r.h[0]), h1 = ld16(r.h[1]), h2 = ld16(r.h[2]);
  const __m256i gx =
      _mm256_add_epi16(_mm256_add_epi16(ld16(r.hd[0]), ld16(r.hd[2])), _mm256_add_epi16(hd1, hd1));
  const __m256i gy = _mm256_sub_epi16(h2, h0);
  const __m256i s = _mm256_add_epi16(_mm256_add_epi16(h0, h2), _mm256_add_epi16(h1, h1));
  Block16 b;
  for (int k = 0; k < 2; ++k) {
    const __m256i hq1 = ld32(hq_at[1], 8 * k);
    const __m256i q = _mm256_add_epi32(
        _mm256_add_epi32(ld32(hq_at[0], 8 * k), ld32(hq_at[2], 8 * k)), _mm256_add_epi32(hq1, hq1));
    // s >= 0: (s, 0) int16 pairs, madd gives s^2.
    const __m256i s32 = k == 0 ? _mm256_unpacklo_epi16(s, zero) : _mm256_unpackhi_epi16(s, zero);
    const __m256i d = _mm256_sub_epi32(_mm256_slli_epi32(q, 4), _mm256_madd_epi16(s32, s32));
    const __m256 df = _mm256_add_ps(_mm256_cvtepi32_ps(d), reg);
    __m256 y = _mm256_rsqrt_ps(df);  // relative error <= 1.5 * 2^-12
    if (newton) {                    // one Newton step: relative error ~1e-7
      const __m256 hy = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), df), _mm256_mul_ps(y, y));
      y = _mm256_mul_ps(y, _mm256_sub_ps(_mm256_set1_ps(1.5f), hy));
    }
    b.inv[k] = y;
    // Sign-extend int16 -> int32: value in the high half, arithmetic shift down.
    const __m256i gx32 = _mm256_srai_epi32(
        k == 0 ? _mm256_unpacklo_epi16(zero, gx) : _mm256_unpackhi_epi16(zero, gx), 16);
    const __m256i gy32 = _mm256_srai_epi32(
        k == 0 ? _mm256_unpacklo_epi16(zero, gy) : _mm256_unpackhi_epi16(zero, gy), 16);
    b.gx[k] = _mm256_cvtepi32_ps(gx32);
    b.gy[k] = _mm256_cvtepi32_ps(gy32);
  }
#undef ld16
#undef ld32
  return b;
}

struct HqPtrs {
  const int32_t* p[3];
  operator const int32_t* const*() const { return p; }  // NOLINT: view as array
};
inline HqPtrs HqAt(const CnsRows& r, int x, int w, bool last) {
  const int o = last ? w : x;
  return {{r.hq[0] + o, r.hq[1] + o, r.hq[2] + o}};
}

void ScalarTail(const CnsRows& rows, int x, int w, float reg, float* cx, float* cy, int8_t* out) {
  if (x >= w - 1) return;
  // Rows shifted so that local pixel 1 is x; local width covers [x, w-2].
  CnsRows r1 = rows;
  for (int i = 0; i < 3; ++i) {
    r1.h[i] += x - 1;
    r1.hd[i] += x - 1;
    r1.hq[i] += x - 1;
  }
  if (out != nullptr) {
    CnsVerticalInt8Scalar(r1, w - x + 1, reg, out + 2 * (x - 1));
  } else {
    CnsVerticalFloatScalar(r1, w - x + 1, reg, cx + x - 1, cy + x - 1);
  }
}

}  // namespace

namespace {
__attribute__((target("avx2"))) inline void Horizontal16(const uint8_t* src, int x, int16_t* h,
                                                         int16_t* hd, int32_t* hq_out) {
#define ld(o) _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + x + (o))))
  const __m256i a = ld(-1), b = ld(0), c = ld(1);
#undef ld
  const __m256i hh = _mm256_add_epi16(_mm256_add_epi16(a, c), _mm256_add_epi16(b, b));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(h + x), hh);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(hd + x), _mm256_sub_epi16(c, a));
  // int16 pairs (a, c) and (b, b): madd gives a^2 + c^2 and 2 b^2 (all >= 0, < 2^31).
  const __m256i ac_lo = _mm256_unpacklo_epi16(a, c), ac_hi = _mm256_unpackhi_epi16(a, c);
  const __m256i bb_lo = _mm256_unpacklo_epi16(b, b), bb_hi = _mm256_unpackhi_epi16(b, b);
  _mm256_storeu_si256(
      reinterpret_cast<__m256i*>(hq_out),
      _mm256_add_epi32(_mm256_madd_epi16(ac_lo, ac_lo), _mm256_madd_epi16(bb_lo, bb_lo)));
  _mm256_storeu_si256(
      reinterpret_cast<__m256i*>(hq_out + 8),
      _mm256_add_epi32(_mm256_madd_epi16(ac_hi, ac_hi), _mm256_madd_epi16(bb_hi, bb_hi)));
}
}  // namespace

__attribute__((target("avx2"))) void CnsHorizontalAvx2(const uint8_t* src, int w, int16_t* h,
                                                       int16_t* hd, int32_t* hq) {
  int x = 1;
  for (; x + 16 <= w - 1; x += 16) Horizontal16(src, x, h, hd, hq + x);
  if (x >= w - 1) return;
  if (w >= 18) {
    Horizontal16(src, w - 17, h, hd, hq + w);
  } else {
    CnsHorizontalScalar(src + x - 1, w - x + 1, h + x - 1, hd + x - 1, hq + x - 1);
  }
}

__attribute__((target("avx2"))) void CnsVerticalFloatAvx2(const CnsRows& rows, int w, float reg,
                                                          float* cx, float* cy) {
  const __m256 vreg = _mm256_set1_ps(reg);
  const __m256 k = _mm256_set1_ps(kSqrt2f);
  int x = 1;
  for (bool last = false; x + 16 <= w - 1 || (!last && x < w - 1 && w >= 18);) {
    if (x + 16 > w - 1) {  // the overlapping last block
      x = w - 17;
      last = true;
    }
    const Block16 b = Vertical16(rows, x, HqAt(rows, x, w, last), vreg, /*newton=*/true);
    __m256 ox[2], oy[2];
    for (int i = 0; i < 2; ++i) {
      const __m256 inv = _mm256_mul_ps(b.inv[i], k);
      ox[i] = _mm256_mul_ps(b.gx[i], inv);
      oy[i] = _mm256_mul_ps(b.gy[i], inv);
    }
    // Back to natural order: lanes 0 of both halves, then lanes 1.
    _mm256_storeu_ps(cx + x, _mm256_permute2f128_ps(ox[0], ox[1], 0x20));
    _mm256_storeu_ps(cx + x + 8, _mm256_permute2f128_ps(ox[0], ox[1], 0x31));
    _mm256_storeu_ps(cy + x, _mm256_permute2f128_ps(oy[0], oy[1], 0x20));
    _mm256_storeu_ps(cy + x + 8, _mm256_permute2f128_ps(oy[0], oy[1], 0x31));
    x += 16;
  }
  ScalarTail(rows, x, w, reg, cx, cy, nullptr);
}

__attribute__((target("avx2"))) void CnsVerticalInt8Avx2(const CnsRows& rows, int w, float reg,
                                                         int8_t* out) {
  const __m256 vreg = _mm256_set1_ps(reg);
  const __m256 k = _mm256_set1_ps(kSqrt2f * static_cast<float>(CnsImage::kCnsScale));
  // Per lane [x0..x7, y0..y7] -> x0 y0 x1 y1 ... x7 y7.
  const __m256i interleave = _mm256_setr_epi8(0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15,
                                              0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15);
  int x = 1;
  for (bool last = false; x + 16 <= w - 1 || (!last && x < w - 1 && w >= 18);) {
    if (x + 16 > w - 1) {  // the overlapping last block
      x = w - 17;
      last = true;
    }
    // No Newton step: rsqrt's 3.7e-4 relative error is 0.05 int8 levels.
    const Block16 b = Vertical16(rows, x, HqAt(rows, x, w, last), vreg, /*newton=*/false);
    __m256i xi[2], yi[2];
    for (int i = 0; i < 2; ++i) {
      const __m256 inv = _mm256_mul_ps(b.inv[i], k);
      xi[i] = _mm256_cvtps_epi32(_mm256_mul_ps(b.gx[i], inv));  // |.| <= 127 (|cns| <= 1)
      yi[i] = _mm256_cvtps_epi32(_mm256_mul_ps(b.gy[i], inv));
    }
    // packs_epi32 undoes the unpacklo/hi order: natural int16 per lane.
    const __m256i x16 = _mm256_packs_epi32(xi[0], xi[1]);
    const __m256i y16 = _mm256_packs_epi32(yi[0], yi[1]);
    const __m256i xy8 = _mm256_shuffle_epi8(_mm256_packs_epi16(x16, y16), interleave);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 2 * x), xy8);
    x += 16;
  }
  ScalarTail(rows, x, w, reg, nullptr, nullptr, out);
}

}  // namespace autograsp::perception::internal
