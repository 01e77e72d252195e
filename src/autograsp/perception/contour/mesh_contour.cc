#include "autograsp/perception/contour/mesh_contour.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_contour_internal.h"

namespace autograsp::perception {
namespace {

constexpr double kFar = 1 << 30;  // px: beyond any depth buffer (and int)

Status CheckInputs(const CameraIntrinsics& cam, const Pose& X_CO, const RasterOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!IsFinite(X_CO)) return InvalidInput("RasterizeContour: X_CO is not finite");
  if (!(cam.K(0, 0) > 0) || !(cam.K(1, 1) > 0) || !cam.K.allFinite() || !cam.dist.allFinite()) {
    return InvalidInput("RasterizeContour: intrinsics need finite K with fx, fy > 0");
  }
  const bool needs_size =
      options.skip_outside_image || options.point_spacing_px > 0 || options.remove_hidden;
  if (needs_size && (cam.width <= 0 || cam.height <= 0)) {
    return InvalidInput(
        "RasterizeContour: skip_outside_image, point_spacing_px > 0 and remove_hidden need the "
        "intrinsics' width and height > 0 (got " +
        std::to_string(cam.width) + "x" + std::to_string(cam.height) + ")");
  }
  return Status::Ok();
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
    // The triangle's pixel box within the buffer, clamped before the casts
    // (a vertex near the camera projects far beyond int).
    const auto lo = [](double a, double b, double c, int limit) {
      return static_cast<int>(std::max<double>(limit, std::ceil(std::min({a, b, c}))));
    };
    const auto hi = [](double a, double b, double c, int limit) {
      return static_cast<int>(std::min<double>(limit, std::floor(std::max({a, b, c}))));
    };
    const int bu0 = lo(A.x(), B.x(), C.x(), u0), bu1 = hi(A.x(), B.x(), C.x(), u1);
    const int bv0 = lo(A.y(), B.y(), C.y(), v0), bv1 = hi(A.y(), B.y(), C.y(), v1);
    if (bu0 > bu1 || bv0 > bv1) continue;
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
  // The points' pixel box (points are within the emission bounds, but the
  // arithmetic stays in 64 bits and in range whatever the image size).
  int64_t u0 = INT64_MAX, v0 = INT64_MAX, u1 = INT64_MIN, v1 = INT64_MIN;
  for (const auto& p : *points) {
    if (!(std::abs(p.px.x()) < kFar) || !(std::abs(p.px.y()) < kFar)) continue;
    const int64_t u = std::llround(p.px.x()), v = std::llround(p.px.y());
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  if (u0 > u1 || (u1 - u0 + 1) * (v1 - v0 + 1) > (int64_t{1} << 24)) return;
  DepthBuffer buf;
  buf.u0 = static_cast<int>(u0);
  buf.v0 = static_cast<int>(v0);
  buf.width = static_cast<int>(u1 - u0 + 1);
  buf.height = static_cast<int>(v1 - v0 + 1);
  FillDepthBuffer(mesh, cam, X_CO, min_depth_m, &buf);
  RemoveHiddenPoints(buf, tolerance_m, points);
}

internal::ContourKernelParams KernelParams(const CameraIntrinsics& cam, const Pose& X_CO,
                                           const RasterOptions& options) {
  internal::ContourKernelParams p;
  const Eigen::Matrix3d R_CO = X_CO.linear();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.R[3 * i + j] = R_CO(i, j);
    p.t[i] = X_CO.translation()[i];
  }
  p.fx = cam.K(0, 0);
  p.skew = cam.K(0, 1);
  p.cx = cam.K(0, 2);
  p.fy = cam.K(1, 1);
  p.cy = cam.K(1, 2);
  for (int i = 0; i < 5; ++i) p.dist[i] = cam.dist[i];
  p.distort = options.apply_distortion;
  p.min_depth_m = options.min_depth_m;
  // Bounds (CheckInputs: an image size whenever spacing or skipping needs it).
  const double w = cam.width, h = cam.height;
  p.bounded = cam.width > 0 && cam.height > 0;
  const double margin = options.skip_outside_image ? 0.0 : std::max(w, h);
  p.u_min = -margin;
  p.v_min = -margin;
  p.u_max = w + margin;
  p.v_max = h + margin;
  p.normal_angles = options.normal_angles;
  p.spacing_px = options.point_spacing_px;
  return p;
}

// Per-thread scratch (no allocation per call): face facing, selected edges.
struct RasterScratch {
  std::vector<uint8_t> facing;
  std::vector<int32_t> va, vb;
  std::vector<uint8_t> want_positive;
  void Reserve(size_t faces, size_t edges) {
    if (facing.size() < faces) facing.resize(faces);
    if (va.size() < edges) {
      va.resize(edges);
      vb.resize(edges);
      want_positive.resize(edges);
    }
  }
};

// Contour-edge selection into raw arrays (local pointers: the compiler
// need not reload the scratch vectors after each store).
struct Selector {
  const uint8_t* facing;
  const uint8_t* table;
  int label_bit;
  int32_t* va;
  int32_t* vb;
  uint8_t* want_positive;
  /// Appends edge `r` at position n (always written, kept if it is a contour
  /// edge: no unpredictable branch); returns the new count.
  size_t Add(const EdgeRecord& r, size_t n) const {
    const uint8_t d = table[r.code | (facing[r.face0] << internal::kFacing0Shift) |
                            (facing[r.face1] << internal::kFacing1Shift) | label_bit];
    va[n] = r.va;
    vb[n] = r.vb;
    want_positive[n] = d >> 1;
    return n + (d & 1);
  }
};

Result<std::vector<MeshContourPoint>> Rasterize(const TriangleMesh& mesh, const EdgeLut* lut,
                                                const CameraIntrinsics& cam, const Pose& X_CO,
                                                const RasterOptions& options) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "vertices are read as x, y, z");
  AG_RETURN_IF_ERROR(CheckInputs(cam, X_CO, options));
  if (lut != nullptr && !lut->Matches(mesh)) {
    return InvalidInput("RasterizeContour: the EdgeLut was built for another mesh (" +
                        std::to_string(mesh.edges.size()) + " edges here)");
  }
  const Eigen::Vector3d p_OC = -(X_CO.linear().transpose() * X_CO.translation());
  const double camera_O[3] = {p_OC.x(), p_OC.y(), p_OC.z()};
  thread_local RasterScratch scratch;
  scratch.Reserve(mesh.triangles.size(), mesh.edges.size());
  const bool avx2 = CnsHaveAvx2();  // the CNS code's probe
  uint8_t* facing = scratch.facing.data();
  const Selector select{facing,
                        internal::ContourDecisionTable().data(),
                        options.label_edges ? 1 << internal::kLabelEdgesShift : 0,
                        scratch.va.data(),
                        scratch.vb.data(),
                        scratch.want_positive.data()};
  // 1. Facing of every face; 2. the contour edges among the candidates (the
  // table's for the camera centre's cell, or all edges), branch-free.
  size_t n = 0;
  if (lut != nullptr) {
    (avx2 ? internal::FacingAvx2 : internal::FacingScalar)(lut->face_planes(), camera_O, facing);
    const EdgeRecord* records = lut->edge_records().data();
    const int32_t *begin = nullptr, *end = nullptr;
    if (lut->Lookup(p_OC, &begin, &end)) {
      for (const int32_t* i = begin; i != end; ++i) {
        n = select.Add(records[*i], n);
      }
    } else {
      for (size_t e = 0; e < mesh.edges.size(); ++e) {
        n = select.Add(records[e], n);
      }
    }
  } else {  // the baseline: the mesh's own arrays, every edge
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Eigen::Vector3d& nrm = mesh.face_normals[t];
      facing[t] = internal::FacesCamera(nrm.x(), nrm.y(), nrm.z(), mesh.face_offsets[t], camera_O);
    }
    for (const MeshEdge& e : mesh.edges) {
      n = select.Add(EdgeRecord::Of(mesh, e), n);
    }
  }
  // 3. Projection and points.
  std::vector<MeshContourPoint> out;
  out.reserve(options.point_spacing_px > 0 ? 2 * n : n);
  const internal::SelectedEdges selected{scratch.va.data(), scratch.vb.data(),
                                         scratch.want_positive.data(), n};
  const double* vertices = mesh.vertices.empty() ? nullptr : mesh.vertices[0].data();
  (avx2 ? internal::EmitContourPointsAvx2 : internal::EmitContourPointsScalar)(
      KernelParams(cam, X_CO, options), vertices, selected, &out);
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
    if (!(std::abs(p.px.x()) < kFar) || !(std::abs(p.px.y()) < kFar)) {
      *keep++ = p;
      continue;
    }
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
