#include "autograsp/perception/mesh_contour.h"

#include <algorithm>
#include <cmath>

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

// Projects a contour edge with endpoints a_O, b_O (its faces' facing f0, f1
// and MeshEdge::forward fwd0, fwd1) and appends its points.
inline void EmitEdge(const Eigen::Vector3d& a_O, const Eigen::Vector3d& b_O, bool f0, bool f1,
                     bool boundary, bool label1_larger, bool fwd0, bool fwd1,
                     const Eigen::Matrix3d& R_CO, const Eigen::Vector3d& p_CO,
                     const CameraIntrinsics& cam, const RasterOptions& opt,
                     std::vector<MeshContourPoint>* out) {
  const Eigen::Vector3d a = R_CO * a_O + p_CO;
  const Eigen::Vector3d b = R_CO * b_O + p_CO;
  if (a.z() < opt.min_depth_m || b.z() < opt.min_depth_m) return;
  const double inv = 1.0 / (a.z() * b.z());  // one division for both depths
  const Eigen::Vector2d pa = Project(cam, a, b.z() * inv, opt.apply_distortion);
  const Eigen::Vector2d pb = Project(cam, b, a.z() * inv, opt.apply_distortion);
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
  const double angle = FastAtan2(nrm.y(), nrm.x());
  const auto inside = [&cam](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.y() >= 0 && p.x() < cam.width && p.y() < cam.height;
  };
  if (opt.point_spacing_px <= 0) {  // the paper: the midpoint only
    const Eigen::Vector2d p = 0.5 * (pa + pb);
    if (!opt.skip_outside_image || inside(p)) out->push_back({p, angle});
    return;
  }
  const int count = std::max(1, static_cast<int>(std::ceil(dir.norm() / opt.point_spacing_px)));
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d p = pa + dir * ((k + 0.5) / count);
    if (!opt.skip_outside_image || inside(p)) out->push_back({p, angle});
  }
}

constexpr int32_t kFront0 = 1 << 30, kFront1 = 1 << 29, kIndexMask = kFront1 - 1;

// Contour test (as IsContourEdge) from facing values, then EmitEdge.
inline bool IsContour(bool f0, bool f1, bool boundary, bool labels_differ, bool label_edges) {
  return boundary || f0 != f1 || (label_edges && f0 && labels_differ);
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
  const int32_t *begin = nullptr, *end = nullptr;
  if (lut != nullptr && lut->Lookup(p_OC, &begin, &end)) {
    // Two passes: a branch-free selection of the contour edges (facing in
    // bits 30 and 29), then projection without unpredictable branches, so
    // that consecutive edges' arithmetic overlaps.
    const PackedEdge* packed = lut->packed_edges().data();
    std::vector<int32_t> selected(end - begin);
    size_t n = 0;
    for (const int32_t* i = begin; i != end; ++i) {
      const PackedEdge& e = packed[*i];
      const bool f0 = e.n0.dot(p_OC) - e.h0 > 0;
      const bool f1 = !e.boundary && e.n1.dot(p_OC) - e.h1 > 0;
      selected[n] = *i | (f0 ? kFront0 : 0) | (f1 ? kFront1 : 0);
      n += IsContour(f0, f1, e.boundary, e.labels_differ, options.label_edges) ? 1 : 0;
    }
    out.reserve(options.point_spacing_px > 0 ? 4 * n : n);
    for (size_t k = 0; k < n; ++k) {
      const int32_t s = selected[k];
      const PackedEdge& e = packed[s & kIndexMask];
      EmitEdge(e.a, e.b, (s & kFront0) != 0, (s & kFront1) != 0, e.boundary, e.label1_larger,
               e.forward0, e.forward1, R_CO, p_CO, cam, options, &out);
    }
  } else {
    for (const MeshEdge& e : mesh.edges) {
      const bool boundary = e.face[1] < 0;
      const bool f0 = IsFrontFacing(mesh, e.face[0], p_OC);
      const bool f1 = !boundary && IsFrontFacing(mesh, e.face[1], p_OC);
      const int32_t l0 = mesh.labels[e.face[0]], l1 = boundary ? l0 : mesh.labels[e.face[1]];
      if (IsContour(f0, f1, boundary, l0 != l1, options.label_edges)) {
        EmitEdge(mesh.vertices[e.v[0]], mesh.vertices[e.v[1]], f0, f1, boundary, l1 > l0,
                 e.forward[0], e.forward[1], R_CO, p_CO, cam, options, &out);
      }
    }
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
  return Status::Ok();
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
