// GeomTriangles: MuJoCo geoms as triangle soups (replay_gltf.cc).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "autograsp/sim/replay_mesh_internal.h"

namespace autograsp::sim {
namespace {

using V3 = Eigen::Vector3d;

/// Adds triangle (a, b, c) with its normal; degenerate ones (a pole of a
/// lathe) are dropped.
void AddTriangle(TriangleSoup& s, const V3& a, const V3& b, const V3& c) {
  const V3 n = (b - a).cross(c - a);
  if (n.norm() < 1e-12) return;
  const V3 u = n.normalized();
  for (const V3* p : {&a, &b, &c}) {
    for (int k = 0; k < 3; ++k) {
      s.positions.push_back(static_cast<float>((*p)[k]));
      s.normals.push_back(static_cast<float>(u[k]));
    }
  }
}

/// The surface of revolution about z of a profile (radius, z) from the
/// bottom to the top, scaled per axis by `scale`.
void AddLathe(TriangleSoup& s, const std::vector<std::pair<double, double>>& profile, int segments,
              const V3& scale) {
  auto at = [&](size_t i, int j) {
    const double a = 2 * M_PI * j / segments;
    const auto [r, z] = profile[i];
    return V3(r * std::cos(a) * scale.x(), r * std::sin(a) * scale.y(), z * scale.z());
  };
  for (size_t i = 0; i + 1 < profile.size(); ++i) {
    for (int j = 0; j < segments; ++j) {
      AddTriangle(s, at(i, j), at(i, j + 1), at(i + 1, j + 1));
      AddTriangle(s, at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
}

/// A quarter circle of radius r around (0, z0), from angle a0 to a1 (from
/// the equator, + up), in `steps` pieces.
void AddArc(std::vector<std::pair<double, double>>& profile, double r, double z0, double a0,
            double a1, int steps) {
  for (int k = 0; k <= steps; ++k) {
    const double a = a0 + (a1 - a0) * k / steps;
    profile.emplace_back(r * std::cos(a), z0 + r * std::sin(a));
  }
}

void AddBox(TriangleSoup& s, const V3& h) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      V3 u = V3::Unit((axis + 1) % 3), v = V3::Unit((axis + 2) % 3);  // u x v = +axis
      if (sign < 0) std::swap(u, v);
      const V3 c = sign * h[axis] * V3::Unit(axis);
      const V3 du = u.cwiseProduct(h), dv = v.cwiseProduct(h);
      AddTriangle(s, c - du - dv, c + du - dv, c + du + dv);
      AddTriangle(s, c - du - dv, c + du + dv, c - du + dv);
    }
  }
}

}  // namespace

TriangleSoup GeomTriangles(const mjModel* m, int geom, int segments) {
  TriangleSoup s;
  const mjtNum* size = m->geom_size + 3 * geom;
  const int rings = std::max(4, segments / 2);
  std::vector<std::pair<double, double>> profile;
  switch (m->geom_type[geom]) {
    case mjGEOM_BOX:
      AddBox(s, V3(size[0], size[1], size[2]));
      break;
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID: {
      AddArc(profile, 1, 0, -M_PI / 2, M_PI / 2, rings);
      const V3 scale = m->geom_type[geom] == mjGEOM_SPHERE ? V3::Constant(size[0])
                                                           : V3(size[0], size[1], size[2]);
      AddLathe(s, profile, segments, scale);
      break;
    }
    case mjGEOM_CYLINDER:
      profile = {{0, -size[1]}, {size[0], -size[1]}, {size[0], size[1]}, {0, size[1]}};
      AddLathe(s, profile, segments, V3::Ones());
      break;
    case mjGEOM_CAPSULE:
      AddArc(profile, size[0], -size[1], -M_PI / 2, 0, rings / 2);
      AddArc(profile, size[0], size[1], 0, M_PI / 2, rings / 2);
      AddLathe(s, profile, segments, V3::Ones());
      break;
    case mjGEOM_PLANE: {
      const double hx = size[0] > 0 ? size[0] : 5, hy = size[1] > 0 ? size[1] : 5;
      AddTriangle(s, V3(-hx, -hy, 0), V3(hx, -hy, 0), V3(hx, hy, 0));
      AddTriangle(s, V3(-hx, -hy, 0), V3(hx, hy, 0), V3(-hx, hy, 0));
      break;
    }
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[geom];
      if (mesh < 0) break;
      const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      const int* face = m->mesh_face + 3 * m->mesh_faceadr[mesh];
      auto v = [&](int i) { return V3(vert[3 * i], vert[3 * i + 1], vert[3 * i + 2]); };
      for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
        AddTriangle(s, v(face[3 * f]), v(face[3 * f + 1]), v(face[3 * f + 2]));
      }
      break;
    }
    default:
      break;  // height fields and the rest: not drawn
  }
  return s;
}

}  // namespace autograsp::sim
