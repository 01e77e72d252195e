// The OBJ mesh parser (perception/mesh_model.h) and what is built on a parsed
// mesh: label selection and, for small meshes, the contour-edge table.
#include <string>

#include "autograsp/perception/mesh_edge_lut.h"
#include "autograsp/perception/mesh_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace pc = autograsp::perception;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto mesh = pc::ParseObjMesh(text, "fuzz.obj");
  if (!mesh.ok()) return 0;
  if (!mesh->label_names.empty()) {
    (void)pc::MeshWithoutLabel(*mesh, mesh->label_names.front());
    (void)pc::MeshWithOnlyLabel(*mesh, mesh->label_names.front());
  }
  if (mesh->edges.size() <= 64) {
    pc::EdgeLutOptions o;
    o.cells_per_face = 2;
    o.distance_bins = 1;
    (void)pc::EdgeLut::Build(*mesh, o);
  }
  return 0;
}
