#pragma once
/// Test-only: the mug mesh of models/objects and its edge look-up table, loaded once.
#include <stdexcept>
#include <string>

#include "autograsp/perception/mesh_edge_lut.h"
#include "autograsp/perception/mesh_model.h"

namespace autograsp::perception::testing {

inline const TriangleMesh& Mug() {
  static const TriangleMesh m = [] {
    auto r = LoadObjMesh(std::string(AUTOGRASP_SOURCE_DIR) + "/models/objects/mug.obj");
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return r.value();
  }();
  return m;
}

inline const EdgeLut& MugLut() {
  static const EdgeLut lut = EdgeLut::Build(Mug()).value();
  return lut;
}

}  // namespace autograsp::perception::testing
