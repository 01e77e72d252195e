// Mesh contour rasterization (paper 000, Sec. II-A) of models/objects/mug.obj
// (1412 triangles), one camera (640x480, f = 500 px), midpoint per contour edge:
//   BM_Rasterize        contour edges from the precomputed EdgeLut (default grid)
//   BM_RasterizeNoLut   every edge tested (the paper's "go through all edges"; the baseline)
//   BM_RasterizeUnitNormals  the LUT path without normal angles (what the searches use)
// One pose per iteration, cycling through 1024 seeded random poses: camera
// 0.25-0.8 m from the mug, looking at it, random roll. The paper: 28 us per
// pose per camera on Nao; issue 4 target: <= 5 us.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "autograsp/perception/contour/mesh_contour.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

struct MeshFixture {
  pc::TriangleMesh mesh;
  pc::EdgeLut lut;
  pc::CameraIntrinsics cam;
  std::vector<ag::Pose> poses;  // X_CO
};

const MeshFixture& GetMesh() {
  static const MeshFixture f = [] {
    auto mesh = pc::LoadObjMesh(std::string(AUTOGRASP_SOURCE_DIR) + "/models/objects/mug.obj");
    if (!mesh.ok()) throw std::runtime_error(mesh.status().ToString());
    auto lut = pc::EdgeLut::Build(mesh.value());
    if (!lut.ok()) throw std::runtime_error(lut.status().ToString());
    MeshFixture f{mesh.value(), lut.value(), {}, {}};
    f.cam.K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
    f.cam.width = 640;
    f.cam.height = 480;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1), dist(0.25, 0.8);
    for (int i = 0; i < 1024; ++i) {
      Eigen::Vector3d dir(u(rng), u(rng), u(rng)), up(u(rng), u(rng), u(rng));
      const Eigen::Vector3d target(0.01, 0, 0.05);
      const Eigen::Vector3d p_OC = target + dir.normalized() * dist(rng);
      const Eigen::Vector3d z = (target - p_OC).normalized();
      const Eigen::Vector3d x = z.cross(up).normalized(), y = z.cross(x);
      Eigen::Matrix3d R_OC;
      R_OC << x, y, z;
      f.poses.push_back(ag::MakePose(R_OC, p_OC).inverse());
    }
    return f;
  }();
  return f;
}

void Run(benchmark::State& state, bool use_lut, const pc::RasterOptions& options = {}) {
  const MeshFixture& f = GetMesh();
  size_t i = 0, points = 0, n = 0;
  for (auto _ : state) {
    const ag::Pose& X_CO = f.poses[i++ & 1023];
    auto r = use_lut ? pc::RasterizeContour(f.mesh, f.lut, f.cam, X_CO, options)
                     : pc::RasterizeContourBruteForce(f.mesh, f.cam, X_CO, options);
    points += r->size();
    ++n;
    benchmark::DoNotOptimize(r);
  }
  state.counters["points"] = n ? static_cast<double>(points) / n : 0;
  state.counters["lut_candidates"] = use_lut ? f.lut.mean_candidates() : f.mesh.edges.size();
  state.counters["edges"] = static_cast<double>(f.mesh.edges.size());
}

void BM_Rasterize(benchmark::State& state) { Run(state, true); }
void BM_RasterizeNoLut(benchmark::State& state) { Run(state, false); }
// As the searches rasterize: unit normals only (no atan2 per edge).
void BM_RasterizeUnitNormals(benchmark::State& state) {
  pc::RasterOptions o;
  o.normal_angles = false;
  Run(state, true, o);
}

}  // namespace

BENCHMARK(BM_Rasterize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RasterizeNoLut)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RasterizeUnitNormals)->Unit(benchmark::kMicrosecond);
