// Stereo contour search benchmarks (paper 000 "Grab a Mug", Sec. III-B, III-C)
// on one rendered cluttered stereo pair (eval::MugClutterScene, seed 11, the
// mug in view), CNS images computed once:
//   BM_GlobalSearch   the whole global search (all 100 64x48 patches, then
//                     candidate refinement, handle rotation, verification)
//   BM_CoarseSearch/S its step 1 only (the response patches) at 1/S resolution
//   BM_Refine         one local search of the full mug model from the pose the
//                     global search found, as tracking does each frame
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "autograsp/eval/head_calibration.h"
#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_local_search.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;

namespace {

struct SearchFixture {
  pc::CnsObjectModel model;
  pc::StereoRig rig;
  pc::CnsImage left, right;
  ag::Vec3 up_L;
  ag::Pose X_LO_found;
};

const SearchFixture& Fixture() {
  static const SearchFixture f = [] {
    SearchFixture s;
    auto mesh = pc::LoadObjMesh(std::string(AUTOGRASP_SOURCE_DIR) + "/models/objects/mug.obj");
    if (!mesh.ok()) throw std::runtime_error(mesh.status().ToString());
    auto model = pc::CnsObjectModel::Build(std::move(mesh).value(), "handle");
    if (!model.ok()) throw std::runtime_error(model.status().ToString());
    s.model = std::move(model).value();
    ag::sim::scenarios::ClutterSceneOptions o;
    o.mug_probability = 1;
    o.occlusion_probability = 0;
    auto world = ag::sim::scenarios::MugClutterScene::Create(o);
    if (!world.ok()) throw std::runtime_error(world.status().ToString());
    auto pair = (*world)->Render(11);
    if (!pair.ok()) throw std::runtime_error(pair.status().ToString());
    auto rig = ag::eval::LoadHeadRig(AUTOGRASP_SOURCE_DIR, "data/calibration/stereo_mug_head.yml");
    if (!rig.ok()) throw std::runtime_error(rig.status().ToString());
    s.rig = *rig;
    s.up_L = (*world)->nominal_up_L();
    s.left = pc::ComputeCnsImageFromRgb(pair->left).value();
    s.right = pc::ComputeCnsImageFromRgb(pair->right).value();
    auto found = pc::GlobalSearch(s.model, s.rig, s.left, s.right, s.up_L);
    if (!found.ok()) throw std::runtime_error(found.status().ToString());
    s.X_LO_found = found->best.X_LO;
    return s;
  }();
  return f;
}

// Argument: GlobalSearchOptions::distance_bisections (2, the default; 0, the
// search before them, as the baseline of the same run).
void BM_GlobalSearch(benchmark::State& state) {
  const SearchFixture& f = Fixture();
  pc::GlobalSearchOptions o;
  o.distance_bisections = static_cast<int>(state.range(0));
  double coarse = 0, sym = 0, yaw = 0, full = 0;
  for (auto _ : state) {
    auto r = pc::GlobalSearch(f.model, f.rig, f.left, f.right, f.up_L, o);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      break;
    }
    coarse += r->coarse_ms;
    sym += r->symmetric_ms;
    yaw += r->yaw_ms;
    full += r->full_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["coarse_ms"] = coarse / n;
  state.counters["symmetric_ms"] = sym / n;
  state.counters["yaw_ms"] = yaw / n;
  state.counters["full_ms"] = full / n;
}
BENCHMARK(BM_GlobalSearch)->Arg(2)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_CoarseSearch(benchmark::State& state) {
  const SearchFixture& f = Fixture();
  pc::GlobalSearchOptions o;
  o.distance_bisections = 0;  // the grid alone
  o.coarse_scale = static_cast<int>(state.range(0));
  o.coarse_raster.point_spacing_px = 8.0 / o.coarse_scale;
  auto search = pc::CnsGlobalSearch::Create(&f.model, f.rig, o);
  if (!search.ok()) throw std::runtime_error(search.status().ToString());
  for (auto _ : state) {
    search->Reset();
    const ag::Status s = search->SearchPatches(f.left, f.right, f.up_L, 0, search->num_patches());
    if (!s.ok()) state.SkipWithError(s.ToString().c_str());
  }
  state.counters["patches"] = search->num_patches();
}
BENCHMARK(BM_CoarseSearch)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_Refine(benchmark::State& state) {
  const SearchFixture& f = Fixture();
  const pc::GlobalSearchOptions o;
  for (auto _ : state) {
    auto r = pc::RefinePose(f.model.full, f.model.full_lut, f.rig.left, f.rig.right, f.rig.X_LR,
                            f.left, f.right, f.X_LO_found, o.full_refine);
    if (!r.ok()) state.SkipWithError(r.status().ToString().c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Refine)->Unit(benchmark::kMillisecond);

}  // namespace
