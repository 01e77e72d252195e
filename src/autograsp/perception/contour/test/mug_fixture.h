#pragma once
/// Test-only: the mug mesh of models/objects and its edge look-up table, loaded once.
#include <stdexcept>
#include <string>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception::testing {

inline const TriangleMesh& Mug() {
  static const TriangleMesh m = [] {
    auto r = LoadObjMesh(std::string(AUTOGRASP_SOURCE_DIR) + "/models/objects/mug.obj");
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return r.value();
  }();
  return m;
}

/// A 640x480 pinhole camera, f = 500 px, principal point (320, 240).
inline CameraIntrinsics Camera640x480() {
  CameraIntrinsics c;
  c.K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  c.width = 640;
  c.height = 480;
  return c;
}

inline const EdgeLut& MugLut() {
  static const EdgeLut lut = EdgeLut::Build(Mug()).value();
  return lut;
}

}  // namespace autograsp::perception::testing
