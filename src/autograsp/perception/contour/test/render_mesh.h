#pragma once
/// Test-only: a z-buffered, shaded rendering of a mesh, with known pose.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception::testing {

// A z-buffered, Lambert-shaded rendering of the mesh at X_CO on a flat
// background, smoothed by a (1 2 1)^2 / 16 filter (the camera's blur).
inline GrayImage Render(const TriangleMesh& mesh, const CameraIntrinsics& cam,
                        const autograsp::Pose& X_CO) {
  const int w = cam.width, h = cam.height;
  std::vector<double> zbuf(static_cast<size_t>(w) * h, std::numeric_limits<double>::infinity());
  std::vector<double> img(zbuf.size(), 50.0);
  const autograsp::Vec3 light = autograsp::Vec3(0.3, -0.8, -0.5).normalized();  // towards the light, frame C
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    autograsp::Vec3 pc[3];
    Eigen::Vector2d uv[3];
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      pc[k] = X_CO * mesh.vertices[mesh.triangles[t][k]];
      if (pc[k].z() < 1e-3) ok = false;
      uv[k] = Eigen::Vector2d(cam.K(0, 0) * pc[k].x() / pc[k].z() + cam.K(0, 2),
                              cam.K(1, 1) * pc[k].y() / pc[k].z() + cam.K(1, 2));
    }
    if (!ok) continue;
    const autograsp::Vec3 n = X_CO.linear() * mesh.face_normals[t];
    if (n.dot(pc[0]) >= 0) continue;  // back face
    const double shade = 40 + 170 * std::max(0.15, -n.dot(light));
    const int u0 =
        std::max(0, static_cast<int>(std::floor(std::min({uv[0].x(), uv[1].x(), uv[2].x()}))));
    const int u1 =
        std::min(w - 1, static_cast<int>(std::ceil(std::max({uv[0].x(), uv[1].x(), uv[2].x()}))));
    const int v0 =
        std::max(0, static_cast<int>(std::floor(std::min({uv[0].y(), uv[1].y(), uv[2].y()}))));
    const int v1 =
        std::min(h - 1, static_cast<int>(std::ceil(std::max({uv[0].y(), uv[1].y(), uv[2].y()}))));
    const auto edge = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x, double y) {
      return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
    };
    const double area = edge(uv[0], uv[1], uv[2].x(), uv[2].y());
    if (std::abs(area) < 1e-12) continue;
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double b0 = edge(uv[1], uv[2], u, v) / area;
        const double b1 = edge(uv[2], uv[0], u, v) / area;
        const double b2 = 1 - b0 - b1;
        if (b0 < 0 || b1 < 0 || b2 < 0) continue;
        const double z = b0 * pc[0].z() + b1 * pc[1].z() + b2 * pc[2].z();
        const size_t i = static_cast<size_t>(v) * w + u;
        if (z < zbuf[i]) {
          zbuf[i] = z;
          img[i] = shade;
        }
      }
    }
  }
  GrayImage out;
  out.width = w;
  out.height = h;
  out.pixels.assign(img.size(), 50);
  const double k[3] = {1, 2, 1};
  for (int v = 1; v < h - 1; ++v) {
    for (int u = 1; u < w - 1; ++u) {
      double s = 0;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) s += k[du + 1] * k[dv + 1] * img[(v + dv) * w + u + du];
      out.pixels[static_cast<size_t>(v) * w + u] = static_cast<uint8_t>(std::lround(s / 16));
    }
  }
  return out;
}

}  // namespace autograsp::perception::testing
