// Scalar kernels of the contour rasterizer (mesh_contour_internal.h); the
// AVX2 versions in mesh_contour_simd.cc mirror them operation by operation.
#include <cmath>

#include "autograsp/perception/contour/mesh_contour_internal.h"

namespace autograsp::perception::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The contour rule (mesh_edge_lut.h) and the side of the reference face for
// one decision-table index (see ContourDecisionTable).
uint8_t ContourDecision(int index) {
  const bool boundary = index & EdgeRecord::kBoundary;
  const bool labels_differ = index & EdgeRecord::kLabelsDiffer;
  const bool label1_larger = index & EdgeRecord::kLabel1Larger;
  const bool fwd0 = index & EdgeRecord::kForward0, fwd1 = index & EdgeRecord::kForward1;
  const bool f0 = (index >> kFacing0Shift) & 1, f1 = (index >> kFacing1Shift) & 1;
  const bool label_edges = (index >> kLabelEdgesShift) & 1;
  const bool contour = boundary || f0 != f1 || (label_edges && f0 && labels_differ);
  // Reference face: the normal points away from it (silhouette: the
  // front-facing face; boundary: its only face) or towards it (label edge:
  // the face with the larger label).
  const bool label_edge = !boundary && f0 == f1;
  const bool ref1 = label_edge ? label1_larger : (!boundary && !f0);
  // The plane through the camera centre and the edge has normal m = a x b
  // (frame C). The reference face lies near the edge on the side sign(m . o),
  // o its opposite vertex: m . o = det[a - c, b - c, o - c] (frame O, c the
  // camera centre) = -2 area * winding * (n . c - offset), so the side is
  // -winding * facing, with winding +1 if the face runs v[0] -> v[1].
  const bool ref_front = ref1 ? f1 : f0, ref_fwd = ref1 ? fwd1 : fwd0;
  const bool ref_side_positive = ref_front != ref_fwd;  // sign(m . o) > 0
  const bool want_positive = label_edge ? ref_side_positive : !ref_side_positive;
  return static_cast<uint8_t>((contour ? 1 : 0) | (want_positive ? 2 : 0));
}

// OpenCV's distortion model (k1, k2, p1, p2, k3) of normalized (x, y).
inline void Distort(const ContourKernelParams& p, double* x, double* y) {
  const double* d = p.dist;
  const double xx = *x, yy = *y;
  const double r2 = xx * xx + yy * yy;
  const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  *x = (xx * radial + ((2 * d[2]) * xx) * yy) + d[3] * (r2 + (2 * xx) * xx);
  *y = (yy * radial + d[2] * (r2 + (2 * yy) * yy)) + ((2 * d[3]) * xx) * yy;
}

// Vertex q (frame O) in the camera: c = R q + t.
inline void Transform(const ContourKernelParams& p, const double* q, double c[3]) {
  for (int i = 0; i < 3; ++i) {
    c[i] = ((p.R[3 * i] * q[0] + p.R[3 * i + 1] * q[1]) + p.R[3 * i + 2] * q[2]) + p.t[i];
  }
}

// Projects edge (a, b); false if an endpoint is nearer than min_depth_m.
inline bool ProjectEdge(const ContourKernelParams& p, const double* vertices, int32_t ia,
                        int32_t ib, bool want_positive, ProjectedEdge* e) {
  double a[3], b[3];
  Transform(p, vertices + 3 * static_cast<size_t>(ia), a);
  Transform(p, vertices + 3 * static_cast<size_t>(ib), b);
  if (!(a[2] >= p.min_depth_m) || !(b[2] >= p.min_depth_m)) return false;
  e->iza = 1.0 / a[2];
  e->izb = 1.0 / b[2];
  double xa = a[0] * e->iza, ya = a[1] * e->iza, xb = b[0] * e->izb, yb = b[1] * e->izb;
  if (p.distort) {
    Distort(p, &xa, &ya);
    Distort(p, &xb, &yb);
  }
  e->ua = (p.fx * xa + p.skew * ya) + p.cx;
  e->va = p.fy * ya + p.cy;
  e->ub = (p.fx * xb + p.skew * yb) + p.cx;
  e->vb = p.fy * yb + p.cy;
  // Image normal: the edge direction turned +90 degrees (towards +v from
  // +u), flipped to the wanted side of the plane m = a x b: the side of a
  // pixel direction n is m . (K^-1 n), scaled by fx fy > 0.
  const double du = e->ub - e->ua, dv = e->vb - e->va;
  const double mx = a[1] * b[2] - a[2] * b[1], my = a[2] * b[0] - a[0] * b[2];
  double nx = -dv, ny = du;
  const double side = mx * (nx * p.fy - p.skew * ny) + (my * ny) * p.fx;
  if ((side > 0) != want_positive) {
    nx = -nx;
    ny = -ny;
  }
  e->angle = p.normal_angles ? FastAtan2(ny, nx) : 0.0;
  const double len2 = nx * nx + ny * ny;
  if (len2 > 0) {
    const double inv = 1.0 / std::sqrt(len2);
    e->nx = nx * inv;
    e->ny = ny * inv;
  } else {
    e->nx = 1;
    e->ny = 0;
  }
  return true;
}

}  // namespace

const std::array<uint8_t, 256>& ContourDecisionTable() {
  static const std::array<uint8_t, 256> table = [] {
    std::array<uint8_t, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = ContourDecision(i);
    return t;
  }();
  return table;
}

// Abramowitz & Stegun 4.4.49 (odd polynomial of degree 15 on [0, 1], |error|
// <= 2e-8) with octant reduction; about 4x faster than std::atan2.
double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = ax < ay ? ay : ax, mn = ay < ax ? ay : ax;
  const double t = mn / (mx > 0 ? mx : 1.0), t2 = t * t;
  // Estrin's scheme in t2 (shorter dependency chain than Horner).
  const double t4 = t2 * t2, t8 = t4 * t4;
  const double c01 = 0.9999993329 - 0.3332985605 * t2, c23 = 0.1994653599 - 0.1390853351 * t2;
  const double c45 = 0.0964200441 - 0.0559098861 * t2, c67 = 0.0218612288 - 0.0040540580 * t2;
  double a = (c01 + c23 * t4) + (c45 + c67 * t4) * t8;
  a *= t;
  // Selects rather than branches: the octant is unpredictable.
  const double s1 = ay > ax ? 1.0 : 0.0, s2 = x < 0 ? 1.0 : 0.0;
  a = s1 * (kPi / 2) + (1 - 2 * s1) * a;
  a = s2 * kPi + (1 - 2 * s2) * a;
  return std::copysign(a, y);
}

void FacingScalar(const FacePlanes& planes, const double p[3], uint8_t* out) {
  const size_t n = planes.offset.size();
  for (size_t t = 0; t < n; ++t) {
    out[t] = FacesCamera(planes.nx[t], planes.ny[t], planes.nz[t], planes.offset[t], p) ? 1 : 0;
  }
}

void EmitContourPointsScalar(const ContourKernelParams& params, const double* vertices,
                             const SelectedEdges& edges, std::vector<MeshContourPoint>* out) {
  for (size_t k = 0; k < edges.n; ++k) {
    ProjectedEdge e;
    if (ProjectEdge(params, vertices, edges.va[k], edges.vb[k], edges.want_positive[k] != 0, &e)) {
      EmitEdgePoints(params, e, out);
    }
  }
}

}  // namespace autograsp::perception::internal
