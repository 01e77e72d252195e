#pragma once
/// Row kernels of the fast CNS path (cns_image.cc drives them; the AVX2
/// versions live in cns_image_simd.cc, compiled with target("avx2") only, and
/// only on x86-64: see simd_internal.h).
///
/// Horizontal pass of one input row X, for x in [1, w-2]:
///   h[x]  = X[x-1] + 2 X[x] + X[x+1]            (int16, <= 1020)
///   hd[x] = X[x+1] - X[x-1]                     (int16, |.| <= 255)
///   hq[x] = X[x-1]^2 + 2 X[x]^2 + X[x+1]^2      (int32, <= 260100)
/// Vertical pass over the three rows above, middle and below (index 0, 1, 2):
///   gx = hd0 + 2 hd1 + hd2,  gy = h2 - h0,  s = h0 + 2 h1 + h2,
///   q = hq0 + 2 hq1 + hq2,   d = 16 q - s^2 (exact in float: < 2^24),
///   c = sqrt(2) (gx, gy) / sqrt(d + r).
#include <cstdint>

#include "autograsp/perception/contour/simd_internal.h"

namespace autograsp::perception::internal {

/// Three rows of horizontal-pass results (hq rows hold w + 16 entries).
struct CnsRows {
  const int16_t* h[3];
  const int16_t* hd[3];
  const int32_t* hq[3];
};

/// round(127 c) clamped to [-127, 127].
int8_t CnsQuantize(float c);

void CnsHorizontalScalar(const uint8_t* src, int w, int16_t* h, int16_t* hd, int32_t* hq);
void CnsVerticalFloatScalar(const CnsRows& rows, int w, float reg, float* cx, float* cy);
/// Writes interleaved (x, y) int8 for pixels [1, w-2] to out (pixel 0 of the row).
void CnsVerticalInt8Scalar(const CnsRows& rows, int w, float reg, int8_t* out);

#if AUTOGRASP_X86_SIMD
void CnsHorizontalAvx2(const uint8_t* src, int w, int16_t* h, int16_t* hd, int32_t* hq);
void CnsVerticalFloatAvx2(const CnsRows& rows, int w, float reg, float* cx, float* cy);
void CnsVerticalInt8Avx2(const CnsRows& rows, int w, float reg, int8_t* out);
#else
// No AVX2 kernels in this build: CnsHaveAvx2() is false, so the dispatch never
// takes these; they forward to the scalar kernels so that it compiles unchanged.
inline void CnsHorizontalAvx2(const uint8_t* src, int w, int16_t* h, int16_t* hd, int32_t* hq) {
  CnsHorizontalScalar(src, w, h, hd, hq);
}
inline void CnsVerticalFloatAvx2(const CnsRows& rows, int w, float reg, float* cx, float* cy) {
  CnsVerticalFloatScalar(rows, w, reg, cx, cy);
}
inline void CnsVerticalInt8Avx2(const CnsRows& rows, int w, float reg, int8_t* out) {
  CnsVerticalInt8Scalar(rows, w, reg, out);
}
#endif

}  // namespace autograsp::perception::internal
