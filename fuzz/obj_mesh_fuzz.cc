// The OBJ mesh parser (perception/mesh_model.h) and what is built on a parsed
// mesh: label selection and, for small meshes, the contour-edge table and
// the rasterizer, whose LUT path must give what the brute-force one gives.
#include <cmath>
#include <string>

#include "autograsp/perception/contour/mesh_contour.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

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
    auto lut = pc::EdgeLut::Build(*mesh, o);
    if (!lut.ok()) return 0;
    pc::CameraIntrinsics cam;
    cam.K << 500, 0.5, 320, 0, 480, 240, 0, 0, 1;
    cam.width = 640;
    cam.height = 480;
    cam.dist << 0.1, -0.05, 0.001, -0.002, 0.01;
    // Cameras around the origin (the meshes' scale is anything), looking at it.
    const double distances[] = {0.05, 0.3, 2.0, 50.0};
    for (int k = 0; k < 4; ++k) {
      const double a = 1.3 * k;
      const autograsp::Vec3 p_OC(distances[k] * std::cos(a), distances[k] * std::sin(a),
                                 0.5 * distances[k]);
      const autograsp::Vec3 z = -p_OC.normalized();
      const autograsp::Vec3 x = z.cross(autograsp::Vec3::UnitZ()).normalized();
      autograsp::Mat3 R_OC;
      R_OC << x, z.cross(x), z;
      const autograsp::Pose X_CO = autograsp::MakePose(R_OC, p_OC).inverse();
      pc::RasterOptions ro;
      ro.point_spacing_px = (k % 2) * 2.0;
      ro.apply_distortion = k == 2;
      ro.remove_hidden = k == 3;
      ro.skip_outside_image = k != 1;
      ro.label_edges = k != 2;
      ro.normal_angles = k % 2 == 0;
      auto with_lut = pc::RasterizeContour(*mesh, *lut, cam, X_CO, ro);
      auto brute = pc::RasterizeContourBruteForce(*mesh, cam, X_CO, ro);
      if (!with_lut.ok() || !brute.ok()) __builtin_trap();  // valid inputs
      // The same selection and kernels: the same points, bit for bit.
      if (with_lut->size() != brute->size()) __builtin_trap();
      for (size_t i = 0; i < brute->size(); ++i) {
        const pc::MeshContourPoint &a = (*with_lut)[i], &b = (*brute)[i];
        if (a.px != b.px || a.normal != b.normal || a.normal_angle_rad != b.normal_angle_rad ||
            a.inv_depth_per_m != b.inv_depth_per_m) {
          __builtin_trap();
        }
      }
    }
  }
  return 0;
}
