// Example 2: the stereo contour mug detector (paper 000). The world module
// renders one cluttered table with a mug as a stereo pair (sim scenarios,
// what `autograsp eval mug-detect` draws from); the detector gets only the two
// images, the head's stereo calibration file, the "up" direction the head's
// nominal mount gives, and the mug's mesh. The rendered scene's truth is read
// afterwards, to score the detection. Exits 1 unless the mug is found within
// 2 cm with a score over the detection threshold.
//   02_detect_mug [SEED]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/timer.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace ag = autograsp;
namespace pc = autograsp::perception;
namespace sc = autograsp::sim::scenarios;

namespace {

int Fail(const ag::Status& s) {
  std::fprintf(stderr, "02_detect_mug: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 3;
  const std::string root = ag::DataRoot();

  // The world: one seeded scene with the mug, unoccluded, among distractors.
  sc::ClutterSceneOptions scene;
  scene.root_dir = root;
  scene.mug_probability = 1;
  scene.occlusion_probability = 0;
  ag::Result<std::unique_ptr<sc::MugClutterScene>> world = sc::MugClutterScene::Create(scene);
  if (!world.ok()) return Fail(world.status());
  ag::Result<sc::ClutterPair> pair = (*world)->Render(seed);
  if (!pair.ok()) return Fail(pair.status());

  // The detector: its model, the calibrated rig and the two images' CNS.
  ag::Result<pc::TriangleMesh> mesh = pc::LoadObjMesh(root + "/models/objects/mug.obj");
  if (!mesh.ok()) return Fail(mesh.status());
  ag::Result<pc::CnsObjectModel> model = pc::CnsObjectModel::Build(std::move(*mesh), "handle");
  if (!model.ok()) return Fail(model.status());
  ag::Result<pc::StereoCalibration> calibration =
      pc::LoadStereoCalibration(root + "/data/calibration/stereo_mug_head.yml");
  if (!calibration.ok()) return Fail(calibration.status());
  ag::Result<pc::StereoRig> rig = pc::StereoRigFromCalibration(*calibration);
  if (!rig.ok()) return Fail(rig.status());
  ag::WallTimer timer;
  ag::Result<pc::CnsImage> cns_left = pc::ComputeCnsImageFromRgb(pair->left);
  if (!cns_left.ok()) return Fail(cns_left.status());
  ag::Result<pc::CnsImage> cns_right = pc::ComputeCnsImageFromRgb(pair->right);
  if (!cns_right.ok()) return Fail(cns_right.status());
  ag::Result<pc::GlobalSearchResult> found =
      pc::GlobalSearch(*model, *rig, *cns_left, *cns_right, (*world)->nominal_up_L());
  const double detect_ms = timer.ElapsedMs();
  std::printf("scene seed %llu: %dx%d stereo pair, %d distractors\n",
              static_cast<unsigned long long>(seed), pair->left.width, pair->left.height,
              pair->distractors);
  if (!found.ok()) {
    std::printf("no mug found (%s)\n", found.status().ToString().c_str());
    return 1;
  }

  // Scoring, from the scene's truth: the mug centre (on its axis, half its
  // height up from the bottom) in the left camera frame.
  const ag::Vec3 centre_O(0, 0, 0.5 * scene.mug_height_m);
  const ag::Vec3 found_L = found->best.X_LO * centre_O;
  const ag::Vec3 true_L = pair->X_LO * centre_O;
  const double error_m = (found_L - true_L).norm();
  const double threshold = 0.62;  // the tracker's detection threshold (docs/mug_detection.md)
  std::printf("detected mug at (%.3f, %.3f, %.3f) m in the left camera, score %.3f, %.0f ms\n",
              found_L.x(), found_L.y(), found_L.z(), found->best.score, detect_ms);
  std::printf("true mug at     (%.3f, %.3f, %.3f) m: error %.1f mm\n", true_L.x(), true_L.y(),
              true_L.z(), error_m * 1000);
  const bool ok = error_m <= 0.02 && found->best.score >= threshold;
  std::printf("%s\n", ok ? "ok" : "FAILED: not within 2 cm with a score over the threshold");
  return ok ? 0 : 1;
}
