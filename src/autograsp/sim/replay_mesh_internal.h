#pragma once
/// Private to sim/: a geom's surface as triangles in the geom's frame, for the
/// replay's glTF scene.
#include <mujoco/mujoco.h>

#include <vector>

namespace autograsp::sim {

/// Unindexed triangles: three vertices per triangle, each with its
/// triangle's outward normal (flat shading), counter-clockwise seen from
/// outside. Metres, geom frame.
struct TriangleSoup {
  std::vector<float> positions;  ///< x, y, z per vertex
  std::vector<float> normals;    ///< unit, x, y, z per vertex
  int triangles() const { return static_cast<int>(positions.size() / 9); }
};

/// The surface of geom `geom` of `m`: boxes, spheres, ellipsoids, cylinders
/// and capsules tessellated (`segments` around the axis), planes as their
/// rectangle (an infinite plane as 10 m x 10 m), meshes as compiled (MuJoCo
/// has already scaled and centred their vertices). Height fields and other
/// types: empty.
TriangleSoup GeomTriangles(const mjModel* m, int geom, int segments = 24);

}  // namespace autograsp::sim
