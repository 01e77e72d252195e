// Tests of the trial replay: the kept frames against the world's own state,
// the geoms' triangles against closed-form areas and volumes, the glTF file
// read back with tinygltf's loader, and the video's frames counted by ffprobe.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "autograsp/sim/trial_replay.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "autograsp/common/check.h"
#include "autograsp/sim/replay_mesh_internal.h"
#include "autograsp/sim/sim_world.h"
#include "sim_test_util.h"

namespace autograsp::sim {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kScene = std::string(AUTOGRASP_SOURCE_DIR) + "/models/scenes/pick_place.json";

/// A world whose limp arm falls for 0.5 s, replayed at 30 Hz from t = 0.
struct FallingArm {
  std::unique_ptr<SimWorld> world;
  std::unique_ptr<TrialReplay> replay;
  GroundTruth end;
};

const FallingArm& Fallen() {
  static const FallingArm* fallen = [] {
    auto* f = new FallingArm;
    SimOptions options;
    options.scene_path = kScene;
    options.seed = 3;
    auto w = SimWorld::Create(options);
    if (!w.ok()) throw std::runtime_error(w.status().ToString());
    f->world = std::move(w).value();
    f->world->StartReplay(30);
    while (f->world->time_s() < 0.5 - 1e-9) {
      if (!f->world->Advance().ok()) throw std::runtime_error("physics failed");
    }
    f->replay = f->world->TakeReplay();
    f->end = f->world->ReadGroundTruth();
    return f;
  }();
  return *fallen;
}

TEST(TrialReplay, KeepsAFramePerPeriodWithoutDrift) {
  const FallingArm& f = Fallen();
  ASSERT_NE(f.replay, nullptr);
  EXPECT_DOUBLE_EQ(f.replay->rate_hz(), 30);
  EXPECT_DOUBLE_EQ(f.replay->start_s(), 0);
  // Frames at 0, 1/30, ..., each at most one control period after its mark.
  const double period = f.world->control_period_s();
  EXPECT_EQ(f.replay->frames(), static_cast<int>(std::floor(0.5 * 30 + 1e-6)) + 1);
  EXPECT_LE(f.replay->end_s(), 0.5 + 1e-9);
  EXPECT_GE(f.replay->end_s(), (f.replay->frames() - 1) / 30.0 - 1e-9);
  EXPECT_LT(f.replay->end_s(), (f.replay->frames() - 1) / 30.0 + period + 1e-9);
}

TEST(TrialReplay, BodyPosesAreTheWorldsOwn) {
  const FallingArm& f = Fallen();
  // The last frame is the world's state now iff it was kept by the last Advance().
  const int last = f.replay->frames() - 1;
  ASSERT_NEAR(f.replay->end_s(), f.end.time_s, 1e-12);
  const ObjectTruth* box = f.end.FindObject("red_box");
  ASSERT_NE(box, nullptr);
  // The box geom sits at its body's origin in pick_place.xml.
  const Pose X = f.replay->BodyPose(box->box.name, last);
  EXPECT_LT((X.translation() - box->box.X_WO.translation()).norm(), 1e-9);
  EXPECT_LT(RotationAngle(X.linear(), box->box.X_WO.linear()), 1e-9);
  EXPECT_THROW(f.replay->BodyPose("no_such_body", 0), UsageError);
  EXPECT_THROW(f.replay->BodyPose(box->box.name, last + 1), UsageError);
}

TEST(TrialReplay, NoReplayBeforeStart) {
  SimOptions options;
  options.scene_path = kScene;
  options.seed = 3;
  auto w = SimWorld::Create(options);
  ASSERT_TRUE(w.ok()) << w.status().ToString();
  EXPECT_EQ((*w)->TakeReplay(), nullptr);
  EXPECT_THROW((*w)->StartReplay(0), UsageError);
  EXPECT_THROW((*w)->StartReplay(std::nan("")), UsageError);
}

// ---- Triangles against closed forms -------------------------------------------

struct Measure {
  double area = 0, volume = 0;
  bool outward = true;  ///< every normal points away from the centre
  bool unit = true;
};

Measure MeasureSoup(const TriangleSoup& s) {
  Measure r;
  for (int t = 0; t < s.triangles(); ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = Vec3(s.positions[9 * t + 3 * k], s.positions[9 * t + 3 * k + 1],
                  s.positions[9 * t + 3 * k + 2]);
    }
    const Vec3 n(s.normals[9 * t], s.normals[9 * t + 1], s.normals[9 * t + 2]);
    const Vec3 cross = (p[1] - p[0]).cross(p[2] - p[0]);
    r.area += cross.norm() / 2;
    // Divergence theorem: V = sum over faces of (centroid . n) area / 3.
    const Vec3 c = (p[0] + p[1] + p[2]) / 3;
    r.volume += c.dot(cross) / 6;
    r.outward &= c.dot(n) > 0;
    r.unit &= std::abs(n.norm() - 1) < 1e-5 && cross.normalized().dot(n) > 0.9999;
  }
  return r;
}

/// A model with one geom of each drawn type (sizes in MJCF's convention).
mjModel* ShapesModel() {
  const TempDir tmp;
  const fs::path file = tmp.path() / "shapes.xml";
  std::ofstream(file) << R"(<mujoco><worldbody>
    <geom name="box" type="box" size="0.1 0.2 0.3"/>
    <geom name="sphere" type="sphere" size="0.1" pos="1 0 0"/>
    <geom name="cylinder" type="cylinder" size="0.1 0.2" pos="2 0 0"/>
    <geom name="capsule" type="capsule" size="0.1 0.2" pos="3 0 0"/>
    <geom name="ellipsoid" type="ellipsoid" size="0.1 0.2 0.3" pos="4 0 0"/>
    <geom name="plane" type="plane" size="0.5 0.25 0.1"/>
  </worldbody></mujoco>)";
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(ReplayMesh, PrimitivesMatchClosedFormAreaAndVolume) {
  mjModel* m = ShapesModel();
  ASSERT_NE(m, nullptr);
  auto geom = [&](const char* name) { return mj_name2id(m, mjOBJ_GEOM, name); };
  const double r = 0.1, h = 0.2;
  struct Case {
    const char* name;
    double area, volume, tolerance;  ///< relative: the tessellation's chords
  };
  const Case cases[] = {
      {"box", 8 * (0.1 * 0.2 + 0.2 * 0.3 + 0.1 * 0.3), 8 * 0.1 * 0.2 * 0.3, 1e-6},
      {"sphere", 4 * M_PI * r * r, 4.0 / 3 * M_PI * r * r * r, 0.03},
      {"cylinder", 2 * M_PI * r * r + 2 * M_PI * r * 2 * h, M_PI * r * r * 2 * h, 0.03},
      {"capsule", 4 * M_PI * r * r + 2 * M_PI * r * 2 * h,
       4.0 / 3 * M_PI * r * r * r + M_PI * r * r * 2 * h, 0.03},
      // An ellipsoid's volume (its area has no closed form).
      {"ellipsoid", -1, 4.0 / 3 * M_PI * 0.1 * 0.2 * 0.3, 0.03},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Measure s = MeasureSoup(GeomTriangles(m, geom(c.name)));
    if (c.area > 0) {
      EXPECT_NEAR(s.area / c.area, 1, c.tolerance);
    }
    EXPECT_NEAR(s.volume / c.volume, 1, c.tolerance);
    EXPECT_TRUE(s.outward);
    EXPECT_TRUE(s.unit);
  }
  const TriangleSoup plane = GeomTriangles(m, geom("plane"));
  EXPECT_EQ(plane.triangles(), 2);
  EXPECT_NEAR(MeasureSoup(plane).area, 1.0 * 0.5, 1e-6);
  EXPECT_FLOAT_EQ(plane.normals[2], 1);  // faces +z, up
  mj_deleteModel(m);
}

// ---- The glTF file, read back ---------------------------------------------------

TEST(TrialReplay, GltfReadsBackWithTheBodiesAndTheirMotion) {
  const FallingArm& f = Fallen();
  const TempDir tmp;
  const fs::path file = tmp.path() / "trial.glb";
  auto stats = f.replay->WriteGltf(file.string());
  ASSERT_TRUE(stats.ok()) << stats.status().ToString();
  EXPECT_EQ(stats->bytes, fs::file_size(file));
  EXPECT_EQ(stats->keyframes, f.replay->frames());
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

  tinygltf::TinyGLTF loader;
  tinygltf::Model g;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&g, &err, &warn, file.string())) << err;
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_EQ(g.asset.version, "2.0");
  EXPECT_EQ(static_cast<int>(g.nodes.size()), stats->nodes);
  EXPECT_EQ(static_cast<int>(g.meshes.size()), stats->meshes);
  ASSERT_EQ(g.scenes.size(), 1u);
  ASSERT_EQ(g.nodes[g.scenes[0].nodes[0]].name, "world");

  auto node_named = [&](const std::string& name) {
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      if (g.nodes[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  // The falling arm moves, the table does not.
  ASSERT_EQ(g.animations.size(), 1u);
  const tinygltf::Animation& anim = g.animations[0];
  EXPECT_EQ(static_cast<int>(anim.channels.size()), 2 * stats->animated);
  auto channel_of = [&](int node, const std::string& path) -> const tinygltf::AnimationChannel* {
    for (const auto& c : anim.channels) {
      if (c.target_node == node && c.target_path == path) return &c;
    }
    return nullptr;
  };
  EXPECT_EQ(channel_of(node_named("table"), "translation"), nullptr);

  // The red box's last translation key is the world's box position (floats).
  const ObjectTruth* box = f.end.FindObject("red_box");
  const int box_node = node_named(box->box.name);
  ASSERT_GE(box_node, 0);
  const tinygltf::AnimationChannel* ch = channel_of(box_node, "translation");
  if (ch) {  // the box settles before the replay: it may not move at all
    const tinygltf::Accessor& out = g.accessors[anim.samplers[ch->sampler].output];
    ASSERT_EQ(static_cast<int>(out.count), f.replay->frames());
    const tinygltf::BufferView& view = g.bufferViews[out.bufferView];
    const float* p = reinterpret_cast<const float*>(g.buffers[view.buffer].data.data() +
                                                    view.byteOffset + out.byteOffset) +
                     3 * (out.count - 1);
    EXPECT_NEAR(p[0], box->box.X_WO.translation().x(), 1e-6);
    EXPECT_NEAR(p[2], box->box.X_WO.translation().z(), 1e-6);
  } else {
    const auto& t = g.nodes[box_node].translation;
    ASSERT_EQ(t.size(), 3u);
    EXPECT_NEAR(t[0], box->box.X_WO.translation().x(), 1e-6);
  }
  // Some robot link does move: the arm falls.
  EXPECT_GT(stats->animated, 3);

  // The box's mesh: a child of its node whose bounds are the box's half sizes.
  const tinygltf::Node& box_body = g.nodes[box_node];
  ASSERT_FALSE(box_body.children.empty());
  const tinygltf::Node& geom = g.nodes[box_body.children[0]];
  ASSERT_GE(geom.mesh, 0);
  const tinygltf::Accessor& pos =
      g.accessors[g.meshes[geom.mesh].primitives[0].attributes.at("POSITION")];
  ASSERT_EQ(pos.maxValues.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(pos.maxValues[k], box->box.half_size_m[k], 1e-6);
}

TEST(TrialReplay, GltfToAMissingFolderFailsCleanly) {
  const FallingArm& f = Fallen();
  auto stats = f.replay->WriteGltf("/nonexistent_dir/trial.glb");
  ASSERT_FALSE(stats.ok());
  EXPECT_EQ(stats.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(stats.status().message().find("/nonexistent_dir/trial.glb"), std::string::npos);
}

// ---- The video ------------------------------------------------------------------

TEST(TrialReplay, VideoHasAFramePerReplayFrame) {
  const FallingArm& f = Fallen();
  const TempDir tmp;
  const fs::path& dir = tmp.path();
  const fs::path file = dir / "trial.mp4";
  ReplayVideoOptions options;
  options.width = 320;
  options.height = 240;
  const std::vector<ReplayStage> stages = {{"Falling", 0, 0.25}, {"Still falling", 0.25, 1}};
  Status s = f.replay->WriteVideo(file.string(), options, stages);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const std::string count_file = (dir / "frames.txt").string();
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=nb_read_frames,codec_name,width -of csv=p=0 " +
      file.string() + " > " + count_file;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::string line;
  std::getline(std::ifstream(count_file), line);
  EXPECT_EQ(line, "h264,320," + std::to_string(f.replay->frames()));
}

// Filmed with a camera of the model, the video's last frame is what that
// camera saw of the world then (the sim's own capture, no noise): the same
// picture up to the codec's loss.
TEST(TrialReplay, VideoFromAModelCameraIsWhatTheCameraSaw) {
  const FallingArm& f = Fallen();
  const TempDir tmp;
  const fs::path& dir = tmp.path();
  const std::string file = (dir / "trial.mp4").string();
  ReplayVideoOptions options;
  options.camera = "head_camera";
  options.crf = 12;
  Status s = f.replay->WriteVideo(file, options, {});
  ASSERT_TRUE(s.ok()) << s.ToString();
  const std::string last = (dir / "last.png").string();
  const std::string cmd = "ffmpeg -v error -y -sseof -0.2 -i " + file + " -update 1 " + last;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat video = cv::imread(last);  // BGR
  ASSERT_FALSE(video.empty());
  auto frame = f.world->camera("head_camera").Capture(false);
  ASSERT_TRUE(frame.ok()) << frame.status().ToString();
  ASSERT_EQ(video.cols, frame->width);
  ASSERT_EQ(video.rows, frame->height);
  cv::Mat rgb(frame->height, frame->width, CV_8UC3, frame->rgb.data());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  // Away from the caption in the top-left corner.
  const cv::Rect body(0, 60, video.cols, video.rows - 60);
  cv::Mat diff;
  cv::absdiff(video(body), bgr(body), diff);
  EXPECT_LT(cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2], 3 * 6.0);
  EXPECT_GT(cv::mean(bgr(body))[0] + cv::mean(bgr(body))[1] + cv::mean(bgr(body))[2], 3 * 40.0)
      << "the camera sees something";
}

TEST(TrialReplay, VideoErrorsNameTheProblem) {
  const FallingArm& f = Fallen();
  const TempDir tmp;
  const std::string file = (tmp.path() / "trial.mp4").string();
  ReplayVideoOptions options;
  options.ffmpeg = "/nonexistent/ffmpeg";
  Status s = f.replay->WriteVideo(file, options, {});
  EXPECT_EQ(s.code(), StatusCode::kNotFound) << s.ToString();
  options = {};
  options.camera = "no_such_camera";
  s = f.replay->WriteVideo(file, options, {});
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput) << s.ToString();
  EXPECT_NE(s.message().find("no_such_camera"), std::string::npos);
  options = {};
  options.width = 641;
  EXPECT_EQ(f.replay->WriteVideo(file, options, {}).code(), StatusCode::kInvalidInput);
  // An encoder that exits at once: an error, no file, and this process lives on.
  options = {};
  options.ffmpeg = "/bin/false";
  s = f.replay->WriteVideo(file, options, {});
  EXPECT_EQ(s.code(), StatusCode::kInternal) << s.ToString();
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
}

}  // namespace
}  // namespace autograsp::sim
