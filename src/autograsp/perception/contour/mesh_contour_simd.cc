// AVX2 kernels of the contour rasterizer: four edges (or faces) per step in
// double precision, the same operations in the same order as the scalar
// kernels in mesh_contour_kernels.cc (mesh_contour_internal.h). Compiled
// with a target attribute (no global -mavx2); mesh_contour.cc calls them
// only after __builtin_cpu_supports("avx2").
#include "autograsp/perception/contour/simd_internal.h"

#if !AUTOGRASP_X86_SIMD
#error "x86-64 only: src/autograsp/perception/CMakeLists.txt leaves this file out elsewhere"
#endif

#include <immintrin.h>

#include <cstring>

#include "autograsp/perception/contour/mesh_contour_internal.h"

namespace autograsp::perception::internal {
namespace {

#define AG_AVX2 __attribute__((target("avx2")))

constexpr double kPi = 3.14159265358979323846;

AG_AVX2 inline __m256d Set(double x) { return _mm256_set1_pd(x); }
AG_AVX2 inline __m256d Mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
AG_AVX2 inline __m256d Add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
AG_AVX2 inline __m256d Sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
AG_AVX2 inline __m256d Select(__m256d mask, __m256d yes, __m256d no) {
  return _mm256_blendv_pd(no, yes, mask);
}

// FastAtan2 (mesh_contour_kernels.cc), lane by lane.
AG_AVX2 inline __m256d FastAtan2x4(__m256d y, __m256d x) {
  const __m256d sign = Set(-0.0), one = Set(1.0), zero = _mm256_setzero_pd();
  const __m256d ax = _mm256_andnot_pd(sign, x), ay = _mm256_andnot_pd(sign, y);
  const __m256d mx = _mm256_max_pd(ay, ax), mn = _mm256_min_pd(ay, ax);
  const __m256d t = _mm256_div_pd(mn, Select(_mm256_cmp_pd(mx, zero, _CMP_GT_OQ), mx, one));
  const __m256d t2 = Mul(t, t), t4 = Mul(t2, t2), t8 = Mul(t4, t4);
  const __m256d c01 = Sub(Set(0.9999993329), Mul(Set(0.3332985605), t2));
  const __m256d c23 = Sub(Set(0.1994653599), Mul(Set(0.1390853351), t2));
  const __m256d c45 = Sub(Set(0.0964200441), Mul(Set(0.0559098861), t2));
  const __m256d c67 = Sub(Set(0.0218612288), Mul(Set(0.0040540580), t2));
  __m256d a = Add(Add(c01, Mul(c23, t4)), Mul(Add(c45, Mul(c67, t4)), t8));
  a = Mul(a, t);
  const __m256d s1 = _mm256_and_pd(_mm256_cmp_pd(ay, ax, _CMP_GT_OQ), one);
  const __m256d s2 = _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_LT_OQ), one);
  const __m256d two = Set(2.0);
  a = Add(Mul(s1, Set(kPi / 2)), Mul(Sub(one, Mul(two, s1)), a));
  a = Add(Mul(s2, Set(kPi)), Mul(Sub(one, Mul(two, s2)), a));
  return _mm256_or_pd(_mm256_andnot_pd(sign, a), _mm256_and_pd(sign, y));
}

// Distort (mesh_contour_kernels.cc), lane by lane.
AG_AVX2 inline void Distort4(const ContourKernelParams& p, __m256d* x, __m256d* y) {
  const double* d = p.dist;
  const __m256d xx = *x, yy = *y, one = Set(1.0), two = Set(2.0);
  const __m256d r2 = Add(Mul(xx, xx), Mul(yy, yy));
  const __m256d radial =
      Add(one, Mul(r2, Add(Set(d[0]), Mul(r2, Add(Set(d[1]), Mul(r2, Set(d[4])))))));
  *x = Add(Add(Mul(xx, radial), Mul(Mul(Set(2 * d[2]), xx), yy)),
           Mul(Set(d[3]), Add(r2, Mul(Mul(two, xx), xx))));
  *y = Add(Add(Mul(yy, radial), Mul(Set(d[2]), Add(r2, Mul(Mul(two, yy), yy)))),
           Mul(Mul(Set(2 * d[3]), xx), yy));
}

// The camera-frame coordinates of four vertices (indices idx[0..3]).
struct Camera4 {
  __m256d x, y, z;
};

AG_AVX2 inline Camera4 Transform4(const ContourKernelParams& p, const double* vertices,
                                  const int32_t* idx) {
  // Scalar loads: about 25 % faster than vgatherdpd on the Zen 4 host.
  const double* v0 = vertices + 3 * static_cast<size_t>(idx[0]);
  const double* v1 = vertices + 3 * static_cast<size_t>(idx[1]);
  const double* v2 = vertices + 3 * static_cast<size_t>(idx[2]);
  const double* v3 = vertices + 3 * static_cast<size_t>(idx[3]);
  const __m256d qx = _mm256_setr_pd(v0[0], v1[0], v2[0], v3[0]);
  const __m256d qy = _mm256_setr_pd(v0[1], v1[1], v2[1], v3[1]);
  const __m256d qz = _mm256_setr_pd(v0[2], v1[2], v2[2], v3[2]);
  __m256d c[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = Add(Add(Add(Mul(Set(p.R[3 * i]), qx), Mul(Set(p.R[3 * i + 1]), qy)),
                   Mul(Set(p.R[3 * i + 2]), qz)),
               Set(p.t[i]));
  }
  return {c[0], c[1], c[2]};
}

}  // namespace

AG_AVX2 void FacingAvx2(const FacePlanes& planes, const double p[3], uint8_t* out) {
  const size_t n = planes.offset.size();
  const __m256d px = Set(p[0]), py = Set(p[1]), pz = Set(p[2]), zero = _mm256_setzero_pd();
  // 4-bit mask -> four 0/1 bytes.
  static const uint32_t kBytes[16] = {0x00000000, 0x00000001, 0x00000100, 0x00000101,
                                      0x00010000, 0x00010001, 0x00010100, 0x00010101,
                                      0x01000000, 0x01000001, 0x01000100, 0x01000101,
                                      0x01010000, 0x01010001, 0x01010100, 0x01010101};
  size_t t = 0;
  for (; t + 4 <= n; t += 4) {
    const __m256d v = Sub(
        Add(Add(Mul(_mm256_loadu_pd(&planes.nx[t]), px), Mul(_mm256_loadu_pd(&planes.ny[t]), py)),
            Mul(_mm256_loadu_pd(&planes.nz[t]), pz)),
        _mm256_loadu_pd(&planes.offset[t]));
    const int bits = _mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_GT_OQ));
    std::memcpy(out + t, &kBytes[bits], 4);
  }
  for (; t < n; ++t) {
    out[t] = FacesCamera(planes.nx[t], planes.ny[t], planes.nz[t], planes.offset[t], p) ? 1 : 0;
  }
}

AG_AVX2 void EmitContourPointsAvx2(const ContourKernelParams& p, const double* vertices,
                                   const SelectedEdges& edges, std::vector<MeshContourPoint>* out) {
  const __m256d sign = Set(-0.0), zero = _mm256_setzero_pd(), one = Set(1.0);
  const __m256d fx = Set(p.fx), fy = Set(p.fy), skew = Set(p.skew), cx = Set(p.cx), cy = Set(p.cy),
                min_depth = Set(p.min_depth_m), u_min = Set(p.u_min), v_min = Set(p.v_min),
                u_max = Set(p.u_max), v_max = Set(p.v_max);
  // Midpoints are written in place: at most one per edge.
  const size_t first = out->size();
  if (p.spacing_px <= 0) out->resize(first + edges.n);
  MeshContourPoint* dst = out->data() + first;
  size_t written = 0;
  size_t k = 0;
  for (; k + 4 <= edges.n; k += 4) {
    const Camera4 a = Transform4(p, vertices, edges.va + k);
    const Camera4 b = Transform4(p, vertices, edges.vb + k);
    const int valid = _mm256_movemask_pd(_mm256_and_pd(_mm256_cmp_pd(a.z, min_depth, _CMP_GE_OQ),
                                                       _mm256_cmp_pd(b.z, min_depth, _CMP_GE_OQ)));
    if (valid == 0) continue;
    const __m256d iza = _mm256_div_pd(one, a.z), izb = _mm256_div_pd(one, b.z);
    __m256d xa = Mul(a.x, iza), ya = Mul(a.y, iza), xb = Mul(b.x, izb), yb = Mul(b.y, izb);
    if (p.distort) {
      Distort4(p, &xa, &ya);
      Distort4(p, &xb, &yb);
    }
    const __m256d ua = Add(Add(Mul(fx, xa), Mul(skew, ya)), cx), va = Add(Mul(fy, ya), cy);
    const __m256d ub = Add(Add(Mul(fx, xb), Mul(skew, yb)), cx), vb = Add(Mul(fy, yb), cy);
    const __m256d du = Sub(ub, ua), dv = Sub(vb, va);
    const __m256d mx = Sub(Mul(a.y, b.z), Mul(a.z, b.y)), my = Sub(Mul(a.z, b.x), Mul(a.x, b.z));
    __m256d nx = _mm256_xor_pd(dv, sign), ny = du;
    const __m256d side = Add(Mul(mx, Sub(Mul(nx, fy), Mul(skew, ny))), Mul(Mul(my, ny), fx));
    // want_positive bytes -> all-ones lanes.
    uint32_t want_bytes;
    std::memcpy(&want_bytes, edges.want_positive + k, 4);
    const __m256d want = _mm256_castsi256_pd(
        _mm256_cmpgt_epi64(_mm256_cvtepu8_epi64(_mm_cvtsi32_si128(static_cast<int>(want_bytes))),
                           _mm256_setzero_si256()));
    const __m256d flip =
        _mm256_and_pd(_mm256_xor_pd(_mm256_cmp_pd(side, zero, _CMP_GT_OQ), want), sign);
    nx = _mm256_xor_pd(nx, flip);
    ny = _mm256_xor_pd(ny, flip);
    const __m256d angle = p.normal_angles ? FastAtan2x4(ny, nx) : zero;
    const __m256d len2 = Add(Mul(nx, nx), Mul(ny, ny));
    const __m256d nonzero = _mm256_cmp_pd(len2, zero, _CMP_GT_OQ);
    const __m256d inv = _mm256_div_pd(one, _mm256_sqrt_pd(len2));
    nx = Select(nonzero, Mul(nx, inv), one);
    ny = Select(nonzero, Mul(ny, inv), zero);
    // Midpoints: EmitEdgePoints' first branch, in the lanes (same operations,
    // bit-identical; about 10 % of BM_RasterizeUnitNormals over calling it per lane).
    if (p.spacing_px <= 0) {
      const __m256d half = Set(0.5);
      const __m256d u = Mul(half, Add(ua, ub)), v = Mul(half, Add(va, vb));
      const __m256d iz = Add(Mul(half, iza), Mul(half, izb));
      int keep = valid;
      if (p.bounded) {
        const __m256d inside = _mm256_and_pd(
            _mm256_and_pd(_mm256_cmp_pd(u, u_min, _CMP_GE_OQ), _mm256_cmp_pd(v, v_min, _CMP_GE_OQ)),
            _mm256_and_pd(_mm256_cmp_pd(u, u_max, _CMP_LT_OQ),
                          _mm256_cmp_pd(v, v_max, _CMP_LT_OQ)));
        keep &= _mm256_movemask_pd(inside);
      }
      alignas(32) double lane[6][4];
      _mm256_store_pd(lane[0], u);
      _mm256_store_pd(lane[1], v);
      _mm256_store_pd(lane[2], angle);
      _mm256_store_pd(lane[3], nx);
      _mm256_store_pd(lane[4], ny);
      _mm256_store_pd(lane[5], iz);
      for (; keep != 0; keep &= keep - 1) {
        const int j = __builtin_ctz(static_cast<unsigned>(keep));
        MeshContourPoint& q = dst[written++];
        q.px = {lane[0][j], lane[1][j]};
        q.normal_angle_rad = lane[2][j];
        q.normal = {lane[3][j], lane[4][j]};
        q.inv_depth_per_m = lane[5][j];
      }
      continue;
    }
    alignas(32) double lane[9][4];
    _mm256_store_pd(lane[0], ua);
    _mm256_store_pd(lane[1], va);
    _mm256_store_pd(lane[2], ub);
    _mm256_store_pd(lane[3], vb);
    _mm256_store_pd(lane[4], iza);
    _mm256_store_pd(lane[5], izb);
    _mm256_store_pd(lane[6], nx);
    _mm256_store_pd(lane[7], ny);
    _mm256_store_pd(lane[8], angle);
    for (int j = 0; j < 4; ++j) {
      if (!((valid >> j) & 1)) continue;
      const ProjectedEdge e{lane[0][j], lane[1][j], lane[2][j], lane[3][j], lane[4][j],
                            lane[5][j], lane[6][j], lane[7][j], lane[8][j]};
      EmitEdgePoints(p, e, out);
    }
  }
  if (p.spacing_px <= 0) out->resize(first + written);
  SelectedEdges tail = edges;
  tail.va += k;
  tail.vb += k;
  tail.want_positive += k;
  tail.n -= k;
  EmitContourPointsScalar(p, vertices, tail, out);
}

}  // namespace autograsp::perception::internal
