#include "autograsp/perception/mesh_contour.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

namespace autograsp::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

// atan2(y, x) in (-pi, pi], |error| <= 1e-7 rad: Abramowitz & Stegun 4.4.49
// (odd polynomial of degree 15 on [0, 1], |error| <= 2e-8) with octant
// reduction. About 4x faster than std::atan2 here, which dominated the cost.
double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = std::max(ax, ay), mn = std::min(ax, ay);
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

// Pinhole (and optionally OpenCV-distortion) projection of p_C with 1/z = iz, px.
inline Eigen::Vector2d Project(const CameraIntrinsics& cam, const Eigen::Vector3d& p_C, double iz,
                               bool distort) {
  double x = p_C.x() * iz, y = p_C.y() * iz;
  if (distort) {
    const auto& d = cam.dist;
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
    const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    x = xd;
    y = yd;
  }
  const auto& K = cam.K;
  return {K(0, 0) * x + K(0, 1) * y + K(0, 2), K(1, 1) * y + K(1, 2)};
}

Status CheckInputs(const CameraIntrinsics& cam, const Pose& X_CO, const RasterOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!IsFinite(X_CO)) return InvalidInput("RasterizeContour: X_CO is not finite");
  if (!(cam.K(0, 0) > 0) || !(cam.K(1, 1) > 0) || !cam.K.allFinite() || !cam.dist.allFinite()) {
    return InvalidInput("RasterizeContour: intrinsics need finite K with fx, fy > 0");
  }
  if (options.skip_outside_image && (cam.width <= 0 || cam.height <= 0)) {
    return InvalidInput(
        "RasterizeContour: skip_outside_image needs the intrinsics' width and height > 0 "
        "(got " +
        std::to_string(cam.width) + "x" + std::to_string(cam.height) + ")");
  }
  return Status::Ok();
}

// A mesh vertex in the camera: p_C, its image and 1/z (0 if nearer than the
// minimum depth: then pixel is not set).
struct ProjectedVertex {
  Eigen::Vector3d p_C = Eigen::Vector3d::Zero();
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double iz = 0;
};

// Vertices projected once per call (contour edges form chains, so most
// vertices serve two edges): a per-thread cache stamped per call.
struct VertexCache {
  std::vector<uint32_t> stamp;
  std::vector<ProjectedVertex> v;
  uint32_t now = 0;
  void Begin(size_t n) {
    if (stamp.size() < n) {
      stamp.assign(n, 0);
      v.resize(n);
    }
    if (++now == 0) {  // wrapped: forget every stamp
      std::fill(stamp.begin(), stamp.end(), 0);
      now = 1;
    }
  }
  const ProjectedVertex& Get(int32_t i, const Eigen::Vector3d& p_O, const Eigen::Matrix3d& R_CO,
                             const Eigen::Vector3d& p_CO, const CameraIntrinsics& cam,
                             const RasterOptions& opt) {
    ProjectedVertex& pv = v[i];
    if (stamp[i] != now) {
      stamp[i] = now;
      pv.p_C = R_CO * p_O + p_CO;
      if (pv.p_C.z() < opt.min_depth_m) {
        pv.iz = 0;
      } else {
        pv.iz = 1.0 / pv.p_C.z();
        pv.px = Project(cam, pv.p_C, pv.iz, opt.apply_distortion);
      }
    }
    return pv;
  }
};

VertexCache& ThreadVertexCache() {
  thread_local VertexCache cache;
  return cache;
}

// Emits a contour edge with projected endpoints A, B (its faces' facing f0,
// f1 and MeshEdge::forward fwd0, fwd1): appends its points.
inline void EmitEdge(const ProjectedVertex& A, const ProjectedVertex& B, bool f0, bool f1,
                     bool boundary, bool label1_larger, bool fwd0, bool fwd1,
                     const CameraIntrinsics& cam, const RasterOptions& opt,
                     std::vector<MeshContourPoint>* out) {
  if (A.iz == 0 || B.iz == 0) return;  // an endpoint nearer than min_depth_m
  const Eigen::Vector3d& a = A.p_C;
  const Eigen::Vector3d& b = B.p_C;
  const Eigen::Vector2d& pa = A.px;
  const Eigen::Vector2d& pb = B.px;
  const Eigen::Vector2d dir = pb - pa;
  // Reference face: the normal points away from it (silhouette: the
  // front-facing face; boundary: its face) or towards it (label edge: the
  // face with the larger label). Selects, not branches: facing is
  // unpredictable from edge to edge.
  const bool label_edge = !boundary && f0 == f1;
  const bool ref1 = label_edge ? label1_larger : (!boundary && !f0);
  // The plane through the camera centre and the edge has normal m = a x b
  // (frame C). The reference face lies near the edge on the side sign(m . o),
  // o its opposite vertex: m . o = det[a - c, b - c, o - c] (frame O, c the
  // camera centre) = -2 area * winding * (n . c - offset), so the side is
  // -winding * facing, with winding +1 if the face runs v[0] -> v[1]: no
  // need to transform o.
  const bool ref_front = ref1 ? f1 : f0, ref_fwd = ref1 ? fwd1 : fwd0;
  const bool ref_side_positive = ref_front != ref_fwd;  // sign(m . o) > 0
  const bool want_positive = label_edge ? ref_side_positive : !ref_side_positive;
  const double mx = a.y() * b.z() - a.z() * b.y(), my = a.z() * b.x() - a.x() * b.z();
  Eigen::Vector2d nrm(-dir.y(), dir.x());  // +90 degrees in the image (towards +v from +u)
  // Side of the pixel direction nrm: m . (K^-1 nrm as a direction), scaled
  // by fx * fy > 0 to avoid divisions.
  const double nrm_side =
      mx * (nrm.x() * cam.K(1, 1) - cam.K(0, 1) * nrm.y()) + my * nrm.y() * cam.K(0, 0);
  nrm *= ((nrm_side > 0) != want_positive) ? -1.0 : 1.0;
  const double angle = opt.normal_angles ? FastAtan2(nrm.y(), nrm.x()) : 0.0;
  const double nrm_len2 = nrm.squaredNorm();
  const Eigen::Vector2d unit =
      nrm_len2 > 0 ? Eigen::Vector2d(nrm * (1.0 / std::sqrt(nrm_len2))) : Eigen::Vector2d::UnitX();
  const auto inside = [&cam](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.y() >= 0 && p.x() < cam.width && p.y() < cam.height;
  };
  // Inverse depth at image fraction t: 1/z is linear in t (perspective-correct).
  const auto inv_depth_at = [&](double t) { return (1 - t) * A.iz + t * B.iz; };
  if (opt.point_spacing_px <= 0) {  // the paper: the midpoint only
    const Eigen::Vector2d p = 0.5 * (pa + pb);
    if (!opt.skip_outside_image || inside(p)) out->push_back({p, angle, unit, inv_depth_at(0.5)});
    return;
  }
  const int count = std::max(1, static_cast<int>(std::ceil(dir.norm() / opt.point_spacing_px)));
  for (int k = 0; k < count; ++k) {
    const double t = (k + 0.5) / count;
    const Eigen::Vector2d p = pa + dir * t;
    if (!opt.skip_outside_image || inside(p)) out->push_back({p, angle, unit, inv_depth_at(t)});
  }
}

constexpr int32_t kFront0 = 1 << 30, kFront1 = 1 << 29, kIndexMask = kFront1 - 1;

// Contour test (as IsContourEdge) from facing values, then EmitEdge.
inline bool IsContour(bool f0, bool f1, bool boundary, bool labels_differ, bool label_edges) {
  return boundary || f0 != f1 || (label_edges && f0 && labels_differ);
}

// The z-buffer fill (inputs checked by the callers).
void FillDepthBuffer(const TriangleMesh& mesh, const CameraIntrinsics& cam, const Pose& X_CO,
                     double min_depth_m, DepthBuffer* buf) {
  const int u0 = buf->u0, v0 = buf->v0, u1 = buf->u0 + buf->width - 1,
            v1 = buf->v0 + buf->height - 1;
  buf->depth_m.assign(static_cast<size_t>(buf->width) * buf->height,
                      std::numeric_limits<float>::infinity());
  const Eigen::Matrix3d R_CO = X_CO.linear();
  const Eigen::Vector3d p_CO = X_CO.translation();
  const Eigen::Vector3d p_OC = -(R_CO.transpose() * p_CO);
  const double fx = cam.K(0, 0), fy = cam.K(1, 1), cx = cam.K(0, 2), cy = cam.K(1, 2);
  const size_t nv = mesh.vertices.size();
  std::vector<Eigen::Vector3d> q(nv);  // (u, v, 1/z) per vertex; too near: 1/z = 0
  for (size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3d c = R_CO * mesh.vertices[i] + p_CO;
    if (c.z() < min_depth_m) {
      q[i] = Eigen::Vector3d::Zero();
      continue;
    }
    const double iz = 1.0 / c.z();
    q[i] = Eigen::Vector3d(fx * c.x() * iz + cx, fy * c.y() * iz + cy, iz);
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!IsFrontFacing(mesh, static_cast<int32_t>(t), p_OC)) continue;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d &A = q[tri[0]], &B = q[tri[1]], &C = q[tri[2]];
    if (A.z() == 0 || B.z() == 0 || C.z() == 0) continue;
    const double area = (B.x() - A.x()) * (C.y() - A.y()) - (B.y() - A.y()) * (C.x() - A.x());
    if (std::abs(area) < 1e-12) continue;
    const int bu0 = std::max(u0, static_cast<int>(std::ceil(std::min({A.x(), B.x(), C.x()}))));
    const int bu1 = std::min(u1, static_cast<int>(std::floor(std::max({A.x(), B.x(), C.x()}))));
    const int bv0 = std::max(v0, static_cast<int>(std::ceil(std::min({A.y(), B.y(), C.y()}))));
    const int bv1 = std::min(v1, static_cast<int>(std::floor(std::max({A.y(), B.y(), C.y()}))));
    const double inv_area = 1.0 / area;
    for (int v = bv0; v <= bv1; ++v) {
      for (int u = bu0; u <= bu1; ++u) {
        // Barycentric weights of pixel centre (u, v); 1/z is linear in the image.
        const double wa = ((B.x() - u) * (C.y() - v) - (B.y() - v) * (C.x() - u)) * inv_area;
        const double wb = ((C.x() - u) * (A.y() - v) - (C.y() - v) * (A.x() - u)) * inv_area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const float z = static_cast<float>(1.0 / (wa * A.z() + wb * B.z() + wc * C.z()));
        float& cell = buf->depth_m[static_cast<size_t>(v - v0) * buf->width + (u - u0)];
        cell = std::min(cell, z);
      }
    }
  }
}

// The z-buffer over the points' bounding box, then RemoveHiddenPoints.
void RemoveSelfHidden(const TriangleMesh& mesh, const CameraIntrinsics& cam, const Pose& X_CO,
                      double tolerance_m, double min_depth_m,
                      std::vector<MeshContourPoint>* points) {
  if (points->empty()) return;
  int u0 = INT32_MAX, v0 = INT32_MAX, u1 = INT32_MIN, v1 = INT32_MIN;
  for (const auto& p : *points) {
    const int u = static_cast<int>(std::lround(p.px.x()));
    const int v = static_cast<int>(std::lround(p.px.y()));
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  DepthBuffer buf;
  buf.u0 = u0;
  buf.v0 = v0;
  buf.width = u1 - u0 + 1;
  buf.height = v1 - v0 + 1;
  if (static_cast<int64_t>(buf.width) * buf.height > (int64_t{1} << 24)) return;
  FillDepthBuffer(mesh, cam, X_CO, min_depth_m, &buf);
  RemoveHiddenPoints(buf, tolerance_m, points);
}

Result<std::vector<MeshContourPoint>> Rasterize(const TriangleMesh& mesh, const EdgeLut* lut,
                                                const CameraIntrinsics& cam, const Pose& X_CO,
                                                const RasterOptions& options) {
  AG_RETURN_IF_ERROR(CheckInputs(cam, X_CO, options));
  if (lut != nullptr && !lut->Matches(mesh)) {
    return InvalidInput("RasterizeContour: the EdgeLut was built for another mesh (" +
                        std::to_string(mesh.edges.size()) + " edges here)");
  }
  const Eigen::Matrix3d R_CO = X_CO.linear();
  const Eigen::Vector3d p_CO = X_CO.translation();
  const Eigen::Vector3d p_OC = -(R_CO.transpose() * p_CO);
  std::vector<MeshContourPoint> out;
  VertexCache& cache = ThreadVertexCache();
  cache.Begin(mesh.vertices.size());
  const int32_t *begin = nullptr, *end = nullptr;
  if (lut != nullptr && lut->Lookup(p_OC, &begin, &end)) {
    // Two passes: a branch-free selection of the contour edges (facing in
    // bits 30 and 29), then projection without unpredictable branches, so
    // that consecutive edges' arithmetic overlaps.
    const PackedEdge* packed = lut->packed_edges().data();
    // Scratch kept per thread: no allocation (and no zero-fill) per call.
    thread_local std::vector<int32_t> selected;
    if (selected.size() < static_cast<size_t>(end - begin)) selected.resize(end - begin);
    size_t n = 0;
    const EdgePlanes* planes = lut->edge_planes().data();
    const uint8_t* labels_differ = lut->labels_differ().data();
    const bool label_edges = options.label_edges;
    for (const int32_t* i = begin; i != end; ++i) {
      const EdgePlanes& e = planes[*i];
      const bool f0 = e.n0.dot(p_OC) - e.h0 > 0;
      const bool f1 = e.n1.dot(p_OC) - e.h1 > 0;  // boundary edges: !f0 (EdgePlanes)
      selected[n] = *i | (f0 ? kFront0 : 0) | (f1 ? kFront1 : 0);
      // Silhouette or boundary (the facings differ), or a label edge (both
      // front, labels differ), without branches: facing is unpredictable.
      const bool contour = (f0 != f1) | (f0 & label_edges & (labels_differ[*i] != 0));
      n += contour ? 1 : 0;
    }
    out.reserve(options.point_spacing_px > 0 ? 2 * n : n);
    for (size_t k = 0; k < n; ++k) {
      const int32_t s = selected[k];
      const PackedEdge& e = packed[s & kIndexMask];
      EmitEdge(cache.Get(e.va, e.a, R_CO, p_CO, cam, options),
               cache.Get(e.vb, e.b, R_CO, p_CO, cam, options), (s & kFront0) != 0,
               (s & kFront1) != 0, e.boundary, e.label1_larger, e.forward0, e.forward1, cam,
               options, &out);
    }
  } else {
    for (const MeshEdge& e : mesh.edges) {
      const bool boundary = e.face[1] < 0;
      const bool f0 = IsFrontFacing(mesh, e.face[0], p_OC);
      const bool f1 = !boundary && IsFrontFacing(mesh, e.face[1], p_OC);
      const int32_t l0 = mesh.labels[e.face[0]], l1 = boundary ? l0 : mesh.labels[e.face[1]];
      if (IsContour(f0, f1, boundary, l0 != l1, options.label_edges)) {
        EmitEdge(cache.Get(e.v[0], mesh.vertices[e.v[0]], R_CO, p_CO, cam, options),
                 cache.Get(e.v[1], mesh.vertices[e.v[1]], R_CO, p_CO, cam, options), f0, f1,
                 boundary, l1 > l0, e.forward[0], e.forward[1], cam, options, &out);
      }
    }
  }
  if (options.remove_hidden) {
    RemoveSelfHidden(mesh, cam, X_CO, options.hidden_tolerance_m, options.min_depth_m, &out);
  }
  return out;
}

}  // namespace

Status RasterOptions::Check() const {
  if (!(point_spacing_px >= 0) || !std::isfinite(point_spacing_px)) {
    return InvalidInput("RasterOptions.point_spacing_px must be finite and >= 0");
  }
  if (!(min_depth_m > 0) || !std::isfinite(min_depth_m)) {
    return InvalidInput("RasterOptions.min_depth_m must be a positive finite depth, m");
  }
  if (!(hidden_tolerance_m > 0) || !std::isfinite(hidden_tolerance_m)) {
    return InvalidInput("RasterOptions.hidden_tolerance_m must be a positive finite distance, m");
  }
  return Status::Ok();
}

float DepthBuffer::At(int u, int v) const {
  if (u < u0 || v < v0 || u >= u0 + width || v >= v0 + height) {
    return std::numeric_limits<float>::infinity();
  }
  return depth_m[static_cast<size_t>(v - v0) * width + (u - u0)];
}

Result<DepthBuffer> RenderDepthBuffer(const TriangleMesh& mesh, const CameraIntrinsics& intrinsics,
                                      const Pose& X_CO, int u0, int v0, int width, int height,
                                      double min_depth_m) {
  if (width <= 0 || height <= 0 || static_cast<int64_t>(width) * height > (int64_t{1} << 24)) {
    return InvalidInput("RenderDepthBuffer: the rectangle must have 1 to 2^24 pixels, got " +
                        std::to_string(width) + "x" + std::to_string(height));
  }
  if (!IsFinite(X_CO)) return InvalidInput("RenderDepthBuffer: X_CO is not finite");
  if (!(intrinsics.K(0, 0) > 0) || !(intrinsics.K(1, 1) > 0) || !intrinsics.K.allFinite()) {
    return InvalidInput("RenderDepthBuffer: intrinsics need finite K with fx, fy > 0");
  }
  if (!(min_depth_m > 0)) return InvalidInput("RenderDepthBuffer: min_depth_m must be > 0");
  DepthBuffer buf;
  buf.u0 = u0;
  buf.v0 = v0;
  buf.width = width;
  buf.height = height;
  FillDepthBuffer(mesh, intrinsics, X_CO, min_depth_m, &buf);
  return buf;
}

void RemoveHiddenPoints(const DepthBuffer& buffer, double tolerance_m,
                        std::vector<MeshContourPoint>* points) {
  auto keep = points->begin();
  for (const auto& p : *points) {
    const float z =
        buffer.At(static_cast<int>(std::lround(p.px.x())), static_cast<int>(std::lround(p.px.y())));
    if (!(z < p.depth_m() - tolerance_m)) *keep++ = p;
  }
  points->erase(keep, points->end());
}

Result<std::vector<MeshContourPoint>> RasterizeContour(const TriangleMesh& mesh, const EdgeLut& lut,
                                                       const CameraIntrinsics& intrinsics,
                                                       const Pose& X_CO,
                                                       const RasterOptions& options) {
  return Rasterize(mesh, &lut, intrinsics, X_CO, options);
}

Result<std::vector<MeshContourPoint>> RasterizeContourBruteForce(const TriangleMesh& mesh,
                                                                 const CameraIntrinsics& intrinsics,
                                                                 const Pose& X_CO,
                                                                 const RasterOptions& options) {
  return Rasterize(mesh, nullptr, intrinsics, X_CO, options);
}

}  // namespace autograsp::perception
