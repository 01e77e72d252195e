#pragma once
// Pieces shared by the CNS local and global searches (not a public API).
#include <cmath>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_response.h"
#include "autograsp/perception/contour/mesh_contour.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception::internal {

// Nearest integer of x (ties up), without a libm call (no SSE4.1 roundsd here).
inline int32_t RoundToInt(double x) {
  const double y = x + 0.5;
  const int32_t i = static_cast<int32_t>(y);  // truncates towards zero
  return i - (static_cast<double>(i) > y ? 1 : 0);
}

// Rasterized points as response input: pixels rounded to nearest, normals
// round(90 n) from the unit normal (as MakeContour does from the angle,
// without its trigonometry); empty if no point. Errors: InvalidInput for more
// than Contour::kMaxPoints points or a coordinate beyond kMaxCoordinate.
inline Result<Contour> ToResponseContour(const std::vector<MeshContourPoint>& pts) {
  Contour c;
  if (pts.empty()) return c;
  if (pts.size() > static_cast<size_t>(Contour::kMaxPoints)) {
    return InvalidInput("contour of " + std::to_string(pts.size()) + " points, at most " +
                        std::to_string(Contour::kMaxPoints));
  }
  const size_t n = pts.size();
  c.u.resize(n);
  c.v.resize(n);
  c.normal.resize(2 * n);
  constexpr double kMax = Contour::kMaxCoordinate;
  for (size_t i = 0; i < n; ++i) {
    const MeshContourPoint& p = pts[i];
    if (!(std::abs(p.px.x()) < kMax) || !(std::abs(p.px.y()) < kMax)) {
      return InvalidInput("contour point " + std::to_string(i) + " beyond +-2^20 px");
    }
    c.u[i] = RoundToInt(p.px.x());
    c.v[i] = RoundToInt(p.px.y());
    c.normal[2 * i] = static_cast<int8_t>(RoundToInt(Contour::kNormalScale * p.normal.x()));
    c.normal[2 * i + 1] = static_cast<int8_t>(RoundToInt(Contour::kNormalScale * p.normal.y()));
  }
  return c;
}

// The contour of `mesh` at X_CO in a camera, as response input; an empty
// Contour if no point falls inside the image.
inline Result<Contour> ResponseContour(const TriangleMesh& mesh, const EdgeLut& lut,
                                       const CameraIntrinsics& K, const Pose& X_CO,
                                       const RasterOptions& raster) {
  RasterOptions no_angles = raster;
  no_angles.normal_angles = false;  // the response reads only the unit normal
  auto pts = RasterizeContour(mesh, lut, K, X_CO, no_angles);
  if (!pts.ok()) return pts.status();
  return ToResponseContour(*pts);
}

// Adds weight times the responses of `contour` shifted by (x0 + dx, y0 + dy)
// into window[dy * tw + dx], dx in [0, tw), dy in [0, th), in tile x tile
// blocks (tile 8 or 16; tw and th multiples of it).
inline void AddResponseWindow(const CnsImage& cns, const Contour& contour, int x0, int y0, int tw,
                              int th, int tile, double weight, bool use_simd, double* window) {
  for (int ty = 0; ty < th; ty += tile) {
    for (int tx = 0; tx < tw; tx += tile) {
      if (tile == 16) {
        const auto b = ContourResponse16x16(cns, contour, x0 + tx, y0 + ty, use_simd);
        for (int i = 0; i < 256; ++i) {
          window[static_cast<size_t>(ty + i / 16) * tw + tx + i % 16] += weight * b[i];
        }
      } else {
        const auto b = ContourResponse8x8(cns, contour, x0 + tx, y0 + ty, use_simd);
        for (int i = 0; i < 64; ++i) {
          window[static_cast<size_t>(ty + i / 8) * tw + tx + i % 8] += weight * b[i];
        }
      }
    }
  }
}

// Rotates X_LO about the left camera centre so that the projection of the
// object point c_O moves by (du, dv) px in the camera with intrinsics K.
inline Pose ShiftInImage(const Pose& X_LO, const Vec3& c_O, const CameraIntrinsics& K, double du,
                         double dv) {
  const Vec3 c_L = X_LO * c_O;
  const double fx = K.K(0, 0), fy = K.K(1, 1);
  const Vec3 d0 = c_L / c_L.z();
  const Vec3 d1(d0.x() + du / fx, d0.y() + dv / fy, 1.0);
  const Quat q = Quat::FromTwoVectors(d0, d1);
  return Pose(q.toRotationMatrix()) * X_LO;
}

// Bounding-box centre of the mesh (frame O, m) and the largest vertex
// distance from it (m, at least 1e-6).
inline void CentreAndRadius(const TriangleMesh& mesh, Vec3* c_O, double* radius) {
  Vec3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  *c_O = 0.5 * (lo + hi);
  double r = 0;
  for (const auto& v : mesh.vertices) r = std::max(r, (v - *c_O).norm());
  *radius = std::max(r, 1e-6);
}

}  // namespace autograsp::perception::internal
