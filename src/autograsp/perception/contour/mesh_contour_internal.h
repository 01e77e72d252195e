#pragma once
/// Kernels of the contour rasterizer (mesh_contour.cc drives them; the AVX2
/// versions live in mesh_contour_simd.cc, compiled with target("avx2") only
/// and only on x86-64 (simd_internal.h), and are called only when
/// CnsHaveAvx2()).
///
/// The scalar and AVX2 kernels evaluate the same expressions in the same
/// order, without fused multiply-adds in the default x86-64 build, so their
/// results are bit-identical there (a build with FMA contraction, e.g.
/// -march=native, may differ in the last bits).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "autograsp/perception/contour/mesh_contour.h"
#include "autograsp/perception/contour/simd_internal.h"

namespace autograsp::perception::internal {

/// Facing of face planes seen from camera centre p (m, frame O): out[t] = 1
/// if ((nx[t] p0 + ny[t] p1) + nz[t] p2) - offset[t] > 0, else 0, t < n.
void FacingScalar(const FacePlanes& planes, const double p[3], uint8_t* out);
#if AUTOGRASP_X86_SIMD
void FacingAvx2(const FacePlanes& planes, const double p[3], uint8_t* out);
#else
// No AVX2 kernels in this build (CnsHaveAvx2() is false): forwards to the
// scalar kernel so that the dispatch compiles unchanged.
inline void FacingAvx2(const FacePlanes& planes, const double p[3], uint8_t* out) {
  FacingScalar(planes, p, out);
}
#endif

/// The same test for one plane (the brute-force path's, which reads the mesh's arrays).
inline bool FacesCamera(double nx, double ny, double nz, double offset, const double p[3]) {
  return ((nx * p[0] + ny * p[1]) + nz * p[2]) - offset > 0;
}

/// Contour decision of one edge from the index
///   EdgeRecord::code | f0 << 5 | f1 << 6 | label_edges << 7
/// (f0, f1: its faces' facing). Bit 0: it is a contour edge (boundary, or the
/// facings differ, or both front with different labels and label_edges).
/// Bit 1: its image normal must point to the positive side of the plane
/// through the camera centre and the edge (normal m = a x b, frame C): see
/// ContourDecision in mesh_contour_kernels.cc.
const std::array<uint8_t, 256>& ContourDecisionTable();
constexpr int kFacing0Shift = 5, kFacing1Shift = 6, kLabelEdgesShift = 7;

/// What the emission kernels read of the camera, the pose and the options.
struct ContourKernelParams {
  double R[9] = {};                                 ///< R_CO, row-major
  double t[3] = {};                                 ///< p_CO, m
  double fx = 0, skew = 0, cx = 0, fy = 0, cy = 0;  ///< K, px
  double dist[5] = {};                              ///< k1, k2, p1, p2, k3 (used if distort)
  bool distort = false;
  double min_depth_m = 0;
  /// Points are emitted only inside [u_min, u_max) x [v_min, v_max) if
  /// `bounded` (the image with skip_outside_image; else the image widened by
  /// its larger side on every side; unbounded only for midpoints without an
  /// image size), px.
  bool bounded = false;
  double u_min = 0, v_min = 0, u_max = 0, v_max = 0;
  bool normal_angles = false;
  double spacing_px = 0;  ///< RasterOptions::point_spacing_px
};

/// The selected contour edges: endpoint vertex indices and the decision's
/// bit 1 (1: normal to the positive side), n of each.
struct SelectedEdges {
  const int32_t* va = nullptr;
  const int32_t* vb = nullptr;
  const uint8_t* want_positive = nullptr;
  size_t n = 0;
};

/// Projects each selected edge (vertices: x, y, z per vertex, m, frame O)
/// and appends its points to `out` as RasterOptions say (see mesh_contour.h).
void EmitContourPointsScalar(const ContourKernelParams& params, const double* vertices,
                             const SelectedEdges& edges, std::vector<MeshContourPoint>* out);
#if AUTOGRASP_X86_SIMD
void EmitContourPointsAvx2(const ContourKernelParams& params, const double* vertices,
                           const SelectedEdges& edges, std::vector<MeshContourPoint>* out);
#else
// As FacingAvx2 above: the scalar kernel, never reached through the dispatch.
inline void EmitContourPointsAvx2(const ContourKernelParams& params, const double* vertices,
                                  const SelectedEdges& edges, std::vector<MeshContourPoint>* out) {
  EmitContourPointsScalar(params, vertices, edges, out);
}
#endif

/// atan2(y, x) in (-pi, pi], |error| <= 1e-7 rad (the scalar form of the
/// kernels' vectorized one; see mesh_contour_kernels.cc).
double FastAtan2(double y, double x);

/// One projected edge, as both kernels compute it: endpoints (px), their
/// inverse depths (1/m), the unit image normal and its angle (rad).
struct ProjectedEdge {
  double ua, va, ub, vb, iza, izb, nx, ny, angle;
};

/// Appends the points of one valid projected edge (both endpoints deeper
/// than min_depth_m): its midpoint (spacing 0) or points spaced along it,
/// those inside the bounds. Spaced points are looked for only where the edge
/// crosses the bounds, so an edge that projects millions of pixels long (an
/// endpoint just beyond min_depth_m) costs what its visible part costs.
inline void EmitEdgePoints(const ContourKernelParams& p, const ProjectedEdge& e,
                           std::vector<MeshContourPoint>* out) {
  const auto inside = [&p](double u, double v) {
    return !p.bounded || (u >= p.u_min && v >= p.v_min && u < p.u_max && v < p.v_max);
  };
  if (p.spacing_px <= 0) {
    const double u = 0.5 * (e.ua + e.ub), v = 0.5 * (e.va + e.vb);
    if (inside(u, v)) {
      out->push_back({{u, v}, e.angle, {e.nx, e.ny}, 0.5 * e.iza + 0.5 * e.izb});
    }
    return;
  }
  const double du = e.ub - e.ua, dv = e.vb - e.va;
  const double length = std::sqrt(du * du + dv * dv);
  // Points at fractions s_k = (k + 1/2) / count; count may exceed int.
  const double count = std::max(1.0, std::ceil(length / p.spacing_px));
  // The fractions where the edge is within the bounds (Liang-Barsky; spacing
  // needs bounds: CheckInputs), widened by one point each way: the loop then
  // visits every point the bounds keep, and the test below decides.
  double k0 = 0, k1 = count - 1;
  if (!inside(e.ua, e.va) || !inside(e.ub, e.vb)) {  // (both inside: the whole edge is)
    double s0 = 0, s1 = 1;
    const auto clip = [&s0, &s1](double q, double r) {  // keep s with q s <= r
      if (q == 0) {
        if (r < 0) s1 = -1;
      } else if (q > 0) {
        s1 = std::min(s1, r / q);
      } else {
        s0 = std::max(s0, r / q);
      }
    };
    clip(-du, e.ua - p.u_min);
    clip(du, p.u_max - e.ua);
    clip(-dv, e.va - p.v_min);
    clip(dv, p.v_max - e.va);
    if (!(s0 <= s1)) return;
    k0 = std::max(0.0, std::floor(s0 * count - 0.5) - 1);
    k1 = std::min(count - 1, std::ceil(s1 * count - 0.5) + 1);
  }
  for (double k = k0; k <= k1; ++k) {
    const double s = (k + 0.5) / count;
    const double u = e.ua + du * s, v = e.va + dv * s;
    if (inside(u, v)) {
      out->push_back({{u, v}, e.angle, {e.nx, e.ny}, (1 - s) * e.iza + s * e.izb});
    }
  }
}

}  // namespace autograsp::perception::internal
