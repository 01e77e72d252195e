// Tests of the sim: scene loading and seeding, rendering conventions (optical
// frame, row flip, depth), physics sanity, calibration board, and error paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/common/check.h"
#include "autograsp/sim/sim_world.h"
#include "sim_test_util.h"

namespace autograsp::sim {
namespace {

namespace fs = std::filesystem;

// The box of scene object `name` (fails the test if there is none).
const autograsp::sim::BoxTruth& Box(const autograsp::sim::GroundTruth& t, const std::string& name) {
  const autograsp::sim::ObjectTruth* o = t.FindObject(name);
  if (!o) throw std::runtime_error("no scene object " + name);
  return o->box;
}

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kScene = kSourceDir + "/models/scenes/pick_place.json";

std::unique_ptr<SimWorld> MakeWorld(uint64_t seed, SimOptions options = {}) {
  options.scene_path = kScene;
  options.seed = seed;
  auto w = SimWorld::Create(options);
  if (!w.ok()) ADD_FAILURE() << w.status().ToString();
  return w.ok() ? std::move(w).value() : nullptr;
}

/// Projects a world point with the camera's true model; false if behind it.
bool Project(const CameraTruth& cam, const Vec3& p_W, double* u, double* v) {
  const Vec3 p_C = cam.X_WC.inverse() * p_W;
  if (p_C.z() <= 0) return false;
  *u = cam.fx * p_C.x() / p_C.z() + cam.cx;
  *v = cam.fy * p_C.y() / p_C.z() + cam.cy;
  return true;
}

struct Rgb {
  int r, g, b;
};
Rgb PixelAt(const robot::CameraImage& img, double u, double v) {
  const int c = static_cast<int>(std::lround(u)), r = static_cast<int>(std::lround(v));
  const uint8_t* p = img.rgb.data() + (static_cast<size_t>(r) * img.width + c) * 3;
  return {p[0], p[1], p[2]};
}

using testing::TempDir;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The manipulator's home configuration from the scene's robot package, rad.
Eigen::VectorXd HomeQ() {
  nlohmann::json r = ReadJson(kSourceDir + "/models/robots/baxter_like/robot.json");
  const std::vector<double> q = r["chains"][0]["home_q"].get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

// ---- scene description ---------------------------------------------------------

TEST(SceneConfig, LoadsShippedScene) {
  auto c = LoadSceneConfig(kScene);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->image_width, 640);
  EXPECT_EQ(c->image_height, 480);
  EXPECT_TRUE(fs::exists(fs::path(c->robot_package) / "robot.json")) << c->robot_package;
  EXPECT_TRUE(c->world_cameras.empty());
  EXPECT_GT(c->chessboard.square_m, 0);
  EXPECT_TRUE(fs::exists(c->mjcf_path)) << c->mjcf_path;
}

TEST(SceneConfig, MalformedFileNamesFileAndField) {
  TempDir dir;
  nlohmann::json j = ReadJson(kScene);
  j["objects"][0]["place"]["region"].erase("x");
  const fs::path bad = dir.path() / "bad_scene.json";
  WriteText(bad, j.dump());
  auto c = LoadSceneConfig(bad.string());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(c.status().message().find(bad.string()), std::string::npos) << c.status().message();
  EXPECT_NE(c.status().message().find("objects[0].place.region.x"), std::string::npos)
      << c.status().message();

  j = ReadJson(kScene);
  j["world_cameras"] = {"overhead", 3};
  WriteText(bad, j.dump());
  c = LoadSceneConfig(bad.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("world_cameras"), std::string::npos) << c.status().message();

  WriteText(bad, "{ \"mjcf\": ");
  c = LoadSceneConfig(bad.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("not valid JSON"), std::string::npos);

  c = LoadSceneConfig((dir.path() / "missing.json").string());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kNotFound);
}

TEST(SimWorld, UnknownNameInSceneIsAnError) {
  TempDir dir;
  nlohmann::json j = ReadJson(kScene);
  j["mjcf"] = kSourceDir + "/models/scenes/pick_place.xml";
  j["robot"] = kSourceDir + "/models/robots/baxter_like";
  j["objects"][1]["geom"] = "no_such_geom";
  const fs::path bad = dir.path() / "scene.json";
  WriteText(bad, j.dump());
  SimOptions o;
  o.scene_path = bad.string();
  auto w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("objects[1].geom"), std::string::npos) << w.status().message();
  EXPECT_NE(w.status().message().find("no_such_geom"), std::string::npos);
}

TEST(SimWorld, RobotPackageErrorsNameTheSceneAndTheDescription) {
  TempDir dir;
  nlohmann::json j = ReadJson(kScene);
  j["mjcf"] = kSourceDir + "/models/scenes/pick_place.xml";
  j["robot"] = (dir.path() / "no_robot").string();
  const fs::path bad = dir.path() / "scene.json";
  WriteText(bad, j.dump());
  SimOptions o;
  o.scene_path = bad.string();
  auto w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.status().code(), StatusCode::kNotFound);
  EXPECT_NE(w.status().message().find("field 'robot'"), std::string::npos) << w.status().message();

  // A package whose names the scene's MJCF lacks (a camera the model does not have).
  fs::create_directories(dir.path() / "robot");
  nlohmann::json r = ReadJson(kSourceDir + "/models/robots/baxter_like/robot.json");
  r["model"] = kSourceDir + "/models/robots/baxter_like/model.xml";
  r["cameras"][1]["name"] = "wrist_camera";
  r["camera_roles"]["stereo_second"] = "wrist_camera";
  WriteText(dir.path() / "robot/robot.json", r.dump());
  j["robot"] = (dir.path() / "robot").string();
  WriteText(bad, j.dump());
  w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("no camera named 'wrist_camera'"), std::string::npos)
      << w.status().message();
  EXPECT_NE(w.status().message().find("cameras[1].name"), std::string::npos) << w.status().message();
}

TEST(SimOptions, CheckRejectsBadValues) {
  SimOptions o;
  o.scene_path = kScene;
  EXPECT_TRUE(o.Check().ok());
  o.control_period_s = 0;
  EXPECT_FALSE(o.Check().ok());
  o.control_period_s = 0.0015;  // not a multiple of the 1 ms timestep
  auto w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("control_period_s"), std::string::npos);
  o.control_period_s = 0.002;
  o.noise.pixel_sigma = -1;
  EXPECT_FALSE(o.Check().ok());
}

// ---- seeding and placement ---------------------------------------------------------

TEST(SimWorld, SameSeedSameSceneDifferentSeedDifferentScene) {
  auto a = MakeWorld(7), b = MakeWorld(7), c = MakeWorld(8);
  ASSERT_TRUE(a && b && c);
  const GroundTruth ta = a->ReadGroundTruth(), tb = b->ReadGroundTruth(), tc = c->ReadGroundTruth();
  for (const char* name : {"red_box", "blue_block", "green_pad"}) {
    EXPECT_TRUE(Box(ta, name).X_WO.isApprox(Box(tb, name).X_WO, 1e-12)) << name;
  }
  EXPECT_GT((Box(ta, "red_box").X_WO.translation() - Box(tc, "red_box").X_WO.translation()).norm(),
            1e-4);
  EXPECT_GT(
      (Box(ta, "green_pad").X_WO.translation() - Box(tc, "green_pad").X_WO.translation()).norm(),
      1e-4);
}

TEST(SimWorld, ItemsInRegionsAndObstacleBetween) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    auto w = MakeWorld(seed);
    ASSERT_TRUE(w);
    const SceneConfig& s = w->scene();
    const GroundTruth t = w->ReadGroundTruth();
    const Vec3 o = Box(t, "red_box").X_WO.translation(), p = Box(t, "green_pad").X_WO.translation(),
               b = Box(t, "blue_block").X_WO.translation();
    ASSERT_EQ(s.objects.size(), 3u);
    const PlanarRegion& object_region = s.objects[0].placement.region;
    const PlanarRegion& pad_region = s.objects[1].placement.region;
    const double jitter = s.objects[2].placement.jitter_m;
    EXPECT_EQ(s.objects[2].placement.kind, PlacementRule::Kind::kBetween);
    const double tol = 0.003;  // settling may nudge a free item by a little
    EXPECT_GE(o.x(), object_region.x_min_m - tol);
    EXPECT_LE(o.x(), object_region.x_max_m + tol);
    EXPECT_GE(o.y(), object_region.y_min_m - tol);
    EXPECT_LE(o.y(), object_region.y_max_m + tol);
    EXPECT_GE(p.x(), pad_region.x_min_m - 1e-9);
    EXPECT_LE(p.x(), pad_region.x_max_m + 1e-9);
    EXPECT_GE(p.y(), pad_region.y_min_m - 1e-9);
    EXPECT_LE(p.y(), pad_region.y_max_m + 1e-9);
    const Vec3 mid = 0.5 * (o + p);
    EXPECT_LE(std::fabs(b.x() - mid.x()), jitter + tol);
    EXPECT_LE(std::fabs(b.y() - mid.y()), jitter + tol);
    // At rest on the table top (z = 0.72), upright, untouched.
    const double top = t.table_top.X_WO.translation().z() + t.table_top.half_size_m.z();
    EXPECT_NEAR(top, 0.72, 1e-9);
    EXPECT_NEAR(o.z(), top + Box(t, "red_box").half_size_m.z(), 1e-3);
    EXPECT_NEAR(b.z(), top + Box(t, "blue_block").half_size_m.z(), 1e-3);
    EXPECT_NEAR(p.z(), top + Box(t, "green_pad").half_size_m.z(), 1e-9);
    EXPECT_GT(Box(t, "red_box").X_WO.linear()(2, 2), std::cos(0.01));
    EXPECT_TRUE(t.FindObject("red_box")->touching.empty());
    EXPECT_TRUE(t.contacts.objects_touched.empty());
    EXPECT_TRUE(t.contacts.robot_touched.empty());
    EXPECT_FALSE(t.contacts.robot_touched_table);
    EXPECT_FALSE(t.chessboard_visible);
    // The sampled yaw shows in the object's pose.
    const Mat3 R = Box(t, "red_box").X_WO.linear();
    EXPECT_LT(
        PeriodicAngleDistance(std::atan2(R(1, 0), R(0, 0)), w->placements()[0].yaw_rad, M_PI),
        0.01);
  }
}

// ---- rendering -------------------------------------------------------------------------

TEST(SimWorld, RenderedItemsAppearWhereTheyProject) {
  auto w = MakeWorld(11);
  ASSERT_TRUE(w);
  const GroundTruth t = w->ReadGroundTruth();
  for (const std::string cam : {"head_camera", "left_hand_camera"}) {
    auto img = w->camera(cam).Capture(false);
    ASSERT_TRUE(img.ok()) << img.status().ToString();
    ASSERT_EQ(img->width, 640);
    ASSERT_EQ(img->height, 480);
    ASSERT_EQ(img->rgb.size(), 640u * 480u * 3u);
    EXPECT_DOUBLE_EQ(img->stamp_s, w->time_s());
    const CameraTruth c = w->ReadCameraTruth(cam);
    EXPECT_NEAR(c.cx, 319.5, 1e-12);
    EXPECT_NEAR(c.fx, 240.0 / std::tan(25.0 * M_PI / 180.0), 1e-9);
    struct Expect {
      const BoxTruth* box;
      int channel;  // 0 red, 1 green, 2 blue
    };
    for (const Expect e : {Expect{&Box(t, "red_box"), 0}, Expect{&Box(t, "green_pad"), 1},
                           Expect{&Box(t, "blue_block"), 2}}) {
      double u = 0, v = 0;
      ASSERT_TRUE(Project(c, e.box->X_WO.translation(), &u, &v)) << cam << " " << e.box->name;
      ASSERT_TRUE(u > 2 && u < 637 && v > 2 && v < 477)
          << cam << " " << e.box->name << " " << u << "," << v;
      const Rgb p = PixelAt(*img, u, v);
      const int ch[3] = {p.r, p.g, p.b};
      EXPECT_GT(ch[e.channel], 80) << cam << " " << e.box->name << " at " << u << "," << v;
      for (int k = 0; k < 3; ++k) {
        if (k != e.channel) {
          EXPECT_LT(ch[k], 40) << cam << " " << e.box->name << " channel " << k;
        }
      }
    }
  }
}

/// Parameter t >= 0 where the ray o + t d first enters box b, or +inf.
double RayBox(const Vec3& o, const Vec3& d, const BoxTruth& b) {
  const Vec3 ol = b.X_WO.inverse() * o, dl = b.X_WO.linear().transpose() * d;
  double t0 = 0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    const double h = b.half_size_m[k];
    if (std::fabs(dl[k]) < 1e-12) {
      if (std::fabs(ol[k]) > h) return INFINITY;
      continue;
    }
    double a = (-h - ol[k]) / dl[k], c = (h - ol[k]) / dl[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : INFINITY;
}

TEST(SimWorld, DepthMatchesTrueDistanceAlongTheOpticalAxis) {
  auto w = MakeWorld(4);
  ASSERT_TRUE(w);
  const GroundTruth t = w->ReadGroundTruth();
  for (const std::string cam : {"head_camera", "left_hand_camera"}) {
    auto img = w->camera(cam).Capture(true);
    ASSERT_TRUE(img.ok()) << img.status().ToString();
    ASSERT_EQ(img->depth_m.size(), 640u * 480u);
    const CameraTruth c = w->ReadCameraTruth(cam);
    // Pixel (u, v) looks along d = R_WC (x, y, 1): then the ray parameter is the
    // depth along the optical axis. Check the image centre (on or near the
    // obstacle, which stands at the workspace centre) and a table point.
    double u_table = 0, v_table = 0;
    ASSERT_TRUE(Project(c, Vec3(0.50, -0.20, 0.72), &u_table, &v_table));
    for (const auto& [u, v] :
         {std::pair<int, int>{320, 240},
          std::pair<int, int>{int(std::lround(u_table)), int(std::lround(v_table))}}) {
      const Vec3 d = c.X_WC.linear() * Vec3((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      const Vec3 o = c.X_WC.translation();
      double expected = INFINITY;
      for (const BoxTruth* b : {&t.table_top, &Box(t, "red_box"), &Box(t, "blue_block"),
                                &Box(t, "green_pad")}) {
        expected = std::min(expected, RayBox(o, d, *b));
      }
      ASSERT_TRUE(std::isfinite(expected)) << cam;
      EXPECT_NEAR(img->depth_m[v * 640 + u], expected, 0.01) << cam << " pixel " << u << "," << v;
    }
    printf("[ info ] %s depth at centre %.4f m; RGB+depth frame %.1f ms\n", cam.c_str(),
           img->depth_m[240 * 640 + 320], w->render_stats().last_ms);
  }
}

TEST(SimWorld, PixelNoiseIsSeededAndHasTheRequestedSigma) {
  SimOptions noisy;
  noisy.noise.pixel_sigma = 6.0;
  auto a = MakeWorld(3, noisy), b = MakeWorld(3, noisy), clean = MakeWorld(3);
  ASSERT_TRUE(a && b && clean);
  auto ia = a->camera("left_hand_camera").Capture(false), ib = b->camera("left_hand_camera").Capture(false),
       ic = clean->camera("left_hand_camera").Capture(false);
  ASSERT_TRUE(ia.ok() && ib.ok() && ic.ok());
  EXPECT_EQ(ia->rgb, ib->rgb);
  double sum2 = 0;
  int n = 0;
  for (size_t i = 0; i < ia->rgb.size(); ++i) {
    if (ic->rgb[i] < 30 || ic->rgb[i] > 225) continue;  // away from clipping
    const double e = double(ia->rgb[i]) - ic->rgb[i];
    sum2 += e * e;
    ++n;
  }
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(std::sqrt(sum2 / n), 6.0, 0.6);
}

/// Detected chessboard corners vs the projected inner corners of the board at
/// X_W_board: the worst distance from a detection to its nearest projection, px
/// (OpenCV may order a board either way). Negative if no board was found.
double WorstCornerErrorPx(SimWorld& w, const std::string& cam, const Pose& X_W_board) {
  const ChessboardSpec& spec = w.chessboard_spec();
  auto img = w.camera(cam).Capture(false);
  if (!img.ok()) return -1;
  cv::Mat rgb(img->height, img->width, CV_8UC3, img->rgb.data()), gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(gray, cv::Size(spec.inner_cols, spec.inner_rows), corners)) {
    return -1;
  }
  cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  const CameraTruth c = w.ReadCameraTruth(cam);
  double worst = 0;
  for (const cv::Point2f& q : corners) {
    double best = 1e9;
    for (int j = 0; j < spec.inner_rows; ++j) {
      for (int i = 0; i < spec.inner_cols; ++i) {
        double u, v;
        if (!Project(c, X_W_board * Vec3(i * spec.square_m, j * spec.square_m, 0), &u, &v))
          return -1;
        best = std::min(best, std::hypot(u - q.x, v - q.y));
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(SimWorld, ChessboardCornersAreWhereTheBoardFrameSaysOnBothCameras) {
  auto w = MakeWorld(5);
  ASSERT_TRUE(w);
  const ChessboardSpec& spec = w->chessboard_spec();
  // Hold the board level above the items (the obstacle's top is at 0.86 m),
  // pattern up: board z points down, so x cross y = down.
  Mat3 R;
  R.col(0) = Vec3(0, -1, 0);
  R.col(1) = Vec3(-1, 0, 0);
  R.col(2) = R.col(0).cross(R.col(1));
  const Vec3 centre_offset = R * Vec3(0.5 * (spec.inner_cols - 1) * spec.square_m,
                                      0.5 * (spec.inner_rows - 1) * spec.square_m, 0);
  const Pose X_W_board = MakePose(R, Vec3(0.70, -0.22, 0.90) - centre_offset);
  w->SetChessboardPose(X_W_board);
  EXPECT_TRUE(w->ReadGroundTruth().chessboard_visible);
  EXPECT_TRUE(w->ReadGroundTruth().X_W_board.isApprox(X_W_board, 1e-9));
  for (const std::string cam : {"head_camera", "left_hand_camera"}) {
    const double err = WorstCornerErrorPx(*w, cam, X_W_board);
    EXPECT_GE(err, 0) << cam << ": board not found";
    EXPECT_LT(err, 1.0) << cam;
    auto img = w->camera(cam).Capture(false);
    ASSERT_TRUE(img.ok());
    cv::Mat rgb(img->height, img->width, CV_8UC3, img->rgb.data()), gray;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    const CameraTruth c = w->ReadCameraTruth(cam);
    // Square (0, 0), centred at (-s/2, -s/2), is black; square (1, 0) is white.
    double u, v;
    ASSERT_TRUE(
        Project(c, X_W_board * Vec3(-0.5 * spec.square_m, -0.5 * spec.square_m, 0), &u, &v));
    EXPECT_LT(gray.at<uint8_t>(int(std::lround(v)), int(std::lround(u))), 60) << cam;
    ASSERT_TRUE(Project(c, X_W_board * Vec3(0.5 * spec.square_m, -0.5 * spec.square_m, 0), &u, &v));
    EXPECT_GT(gray.at<uint8_t>(int(std::lround(v)), int(std::lround(u))), 150) << cam;
  }
  w->HideChessboard();
  EXPECT_FALSE(w->ReadGroundTruth().chessboard_visible);
  auto img = w->camera("head_camera").Capture(false);
  ASSERT_TRUE(img.ok());
  cv::Mat rgb(img->height, img->width, CV_8UC3, img->rgb.data()), gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> corners;
  EXPECT_FALSE(cv::findChessboardCorners(gray, cv::Size(spec.inner_cols, spec.inner_rows), corners,
                                         cv::CALIB_CB_FAST_CHECK));
}

TEST(SimWorld, LightingJitterIsSeeded) {
  SimOptions lit;
  lit.randomize_lighting = true;
  lit.light_intensity_jitter = 0.5;
  auto a = MakeWorld(12, lit), b = MakeWorld(12, lit), plain = MakeWorld(12);
  ASSERT_TRUE(a && b && plain);
  auto ia = a->camera("head_camera").Capture(false), ib = b->camera("head_camera").Capture(false),
       ip = plain->camera("head_camera").Capture(false);
  ASSERT_TRUE(ia.ok() && ib.ok() && ip.ok());
  EXPECT_EQ(ia->rgb, ib->rgb);
  EXPECT_NE(ia->rgb, ip->rgb);
}

TEST(SimWorld, CamerasSitWhereDesignedAndTheLeftArmHoldsStill) {
  auto w = MakeWorld(2);
  ASSERT_TRUE(w);
  const Vec3 target(0.70, -0.22, 0.72);
  struct Design {
    const char* name;
    Vec3 p_W;
  };
  for (const Design& e : {Design{"head_camera", Vec3(0.15, 0, 1.50)},
                          Design{"left_hand_camera", Vec3(0.20, 0.30, 1.45)}}) {
    const CameraTruth c = w->ReadCameraTruth(e.name);
    EXPECT_LT((c.X_WC.translation() - e.p_W).norm(), 0.01) << e.name;
    // The optical axis passes through the workspace centre; image x points to the
    // robot's right (-W y side), image y downwards.
    const Vec3 z = c.X_WC.linear().col(2), x = c.X_WC.linear().col(0), y = c.X_WC.linear().col(1);
    const Vec3 to_target = target - c.X_WC.translation();
    EXPECT_LT((to_target - to_target.dot(z) * z).norm(), 0.01) << e.name;
    EXPECT_LT(x.y(), -0.5) << e.name;
    EXPECT_LT(y.z(), -0.3) << e.name;
  }
  const Pose before = w->ReadCameraTruth("left_hand_camera").X_WC;
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(w->Advance().ok());
  const Pose after = w->ReadCameraTruth("left_hand_camera").X_WC;
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-3);
  EXPECT_LT(RotationAngle(before.linear(), after.linear()), 2e-3);
}

TEST(SimWorld, RenderTimePerFrame) {
  auto w = MakeWorld(9);
  ASSERT_TRUE(w);
  for (const std::string& cam : w->devices().cameras) ASSERT_TRUE(w->camera(cam).Capture(false).ok()) << cam;
  const int n = 3;
  double rgb_ms = 0, rgbd_ms = 0;
  for (int k = 0; k < n; ++k) {
    for (const std::string& cam : w->devices().cameras) {
      ASSERT_TRUE(w->camera(cam).Capture(false).ok());
      rgb_ms += w->render_stats().last_ms;
      ASSERT_TRUE(w->camera(cam).Capture(true).ok());
      rgbd_ms += w->render_stats().last_ms;
    }
  }
  const double frames = n * 3.0;
  printf("[ info ] renderer set-up %.1f ms; per 640x480 frame: RGB %.1f ms, RGB+depth %.1f ms\n",
         w->render_stats().setup_ms, rgb_ms / frames, rgbd_ms / frames);
  SimOptions noisy;
  noisy.noise.pixel_sigma = 3.0;
  auto wn = MakeWorld(9, noisy);
  ASSERT_TRUE(wn);
  ASSERT_TRUE(wn->camera("head_camera").Capture(false).ok());
  double noisy_ms = 0;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(wn->camera("head_camera").Capture(false).ok());
    noisy_ms += wn->render_stats().last_ms;
  }
  printf("[ info ] head_camera RGB with pixel noise: %.1f ms per frame\n", noisy_ms / n);
  RecordProperty("rgb_ms", std::to_string(rgb_ms / frames));
  RecordProperty("rgbd_ms", std::to_string(rgbd_ms / frames));
  EXPECT_GT(w->render_stats().frames, 0);
}

TEST(SimWorld, BoardLaidExactlyOnTheClearedTableIsDetected) {
  auto w = MakeWorld(6);
  ASSERT_TRUE(w);
  w->ClearTable();
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(w->Advance().ok());
  const GroundTruth t = w->ReadGroundTruth();
  for (const BoxTruth* b : {&Box(t, "red_box"), &Box(t, "blue_block"), &Box(t, "green_pad")}) {
    EXPECT_LT(b->X_WO.translation().x(), -0.5) << b->name << " should be off the table";
  }
  const ChessboardSpec& spec = w->chessboard_spec();
  const Mat3 R = (Mat3() << 0, -1, 0, -1, 0, 0, 0, 0, -1).finished();  // pattern up
  const double z_top = t.table_top.X_WO.translation().z() + t.table_top.half_size_m.z();
  const Vec3 centre_B(0.5 * (spec.inner_cols - 1) * spec.square_m,
                      0.5 * (spec.inner_rows - 1) * spec.square_m, 0);
  const Pose X_W_board = MakePose(R, Vec3(0.70, -0.22, z_top) - R * centre_B);
  w->SetChessboardPose(X_W_board);
  for (const std::string cam : {"head_camera", "left_hand_camera"}) {
    const double err = WorstCornerErrorPx(*w, cam, X_W_board);
    EXPECT_GE(err, 0) << cam << ": board not found";
    EXPECT_LT(err, 1.0) << cam;
  }
}

// ---- physics -----------------------------------------------------------------------------

/// The ideal robot: nominal camera mounts, exact encoders, nominal items.
SimOptions Ideal() {
  SimOptions o;
  o.instance_errors.enabled = false;
  return o;
}

TEST(SimWorld, InstanceErrorsAreOnByDefaultSeededAndWhatTheyClaim) {
  ASSERT_TRUE(SimOptions{}.instance_errors.enabled);
  auto a = MakeWorld(5), b = MakeWorld(5), c = MakeWorld(6), ideal = MakeWorld(5, Ideal());
  ASSERT_TRUE(a && b && c && ideal);
  const InstanceTruth& ta = a->ReadInstanceTruth();
  const InstanceTruth& tb = b->ReadInstanceTruth();
  const InstanceTruth& tc = c->ReadInstanceTruth();
  ASSERT_TRUE(ta.enabled);
  ASSERT_EQ(ta.cameras.size(), 3u);
  EXPECT_TRUE(ta.encoder_offset_rad.isApprox(tb.encoder_offset_rad, 0)) << "same seed, same robot";
  EXPECT_FALSE(ta.encoder_offset_rad.isApprox(tc.encoder_offset_rad, 1e-6)) << "another seed";
  // Per scene object (red box, green pad, blue block): the fixed pad keeps 1.
  ASSERT_EQ(ta.object_mass_scale.size(), 3u);
  EXPECT_EQ(ta.object_mass_scale, tb.object_mass_scale);
  EXPECT_EQ(ta.object_mass_scale[1], 1.0);
  EXPECT_EQ(ta.object_friction_scale[1], 1.0);
  for (size_t i : {0u, 2u}) {
    EXPECT_GE(ta.object_mass_scale[i], 0.7);
    EXPECT_LE(ta.object_mass_scale[i], 1.4);
    EXPECT_GE(ta.object_friction_scale[i], 0.5);
    EXPECT_LE(ta.object_friction_scale[i], 1.2);
  }
  EXPECT_NE(ta.object_mass_scale[0], ta.object_mass_scale[2]) << "each object its own draw";
  EXPECT_FALSE(ideal->ReadInstanceTruth().enabled);
  // The scene itself does not change with the instance (its own stream).
  EXPECT_EQ(a->placements()[0].x_m, ideal->placements()[0].x_m);
  // Encoders read the true angle plus the offset (both arms rest at home).
  EXPECT_TRUE((a->manipulator_arm().Read().q - ideal->manipulator_arm().Read().q).isApprox(ta.encoder_offset_rad, 1e-9));
  for (size_t i = 0; i < ta.cameras.size(); ++i) {
    const Pose& E = ta.camera_mount_error[i];
    EXPECT_GT(E.translation().norm(), 0) << ta.cameras[i];
    EXPECT_LT(E.translation().norm(), 0.02) << ta.cameras[i];  // 3 mm sigma per axis
    // The rendered camera is the nominal one times the error (same mount body pose).
    const Pose X_true = a->ReadCameraTruth(ta.cameras[i]).X_WC;
    const Pose X_nominal = ideal->ReadCameraTruth(ta.cameras[i]).X_WC;
    EXPECT_TRUE((X_nominal * E).isApprox(X_true, 1e-9)) << ta.cameras[i];
  }
  SimOptions bad;
  bad.instance_errors.mass_scale_min = 2;
  bad.instance_errors.mass_scale_max = 1;
  bad.scene_path = kScene;
  EXPECT_NE(bad.Check().message().find("instance_errors.mass_scale"), std::string::npos);
}

TEST(SimWorld, LimpArmFallsAndTorquesAreClipped) {
  auto w = MakeWorld(1, Ideal());
  ASSERT_TRUE(w);
  ASSERT_EQ(w->manipulator_arm().num_joints(), 7);
  const robot::ArmState s0 = w->manipulator_arm().Read();
  ASSERT_TRUE(s0.q.isApprox(HomeQ(), 1e-9));
  EXPECT_EQ(w->time_s(), 0.0);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(w->Advance().ok());
  EXPECT_NEAR(w->time_s(), 0.2, 1e-9);
  const robot::ArmState s1 = w->manipulator_arm().Read();
  EXPECT_GT((s1.q - s0.q).norm(), 0.01) << "a limp arm should sag under gravity";
  EXPECT_LT(s1.tau.norm(), 1e-12);

  Eigen::VectorXd tau = Eigen::VectorXd::Constant(7, 1000.0);
  tau[6] = -1000.0;
  w->manipulator_arm().Command(robot::ControlMode::kTorque, tau);
  w->ReadGroundTruth();  // observing does not apply the command early
  EXPECT_LT(w->manipulator_arm().Read().tau.norm(), 1e-12);
  ASSERT_TRUE(w->Advance().ok());
  const robot::ArmState s2 = w->manipulator_arm().Read();
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(s2.tau[i], 50.0);
  EXPECT_DOUBLE_EQ(s2.tau[4], 15.0);
  EXPECT_DOUBLE_EQ(s2.tau[6], -15.0);
  EXPECT_THROW(w->manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Zero(6)), UsageError);
  EXPECT_THROW(w->manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Constant(7, NAN)), UsageError);
}

TEST(SimWorld, GripperClosesUnderPositiveForce) {
  auto w = MakeWorld(1, Ideal());
  ASSERT_TRUE(w);
  const robot::GripperState g0 = w->manipulator_hand().Read().jaw;
  // Two fingers at 0.04 m each plus the pads' gap at zero travel.
  EXPECT_NEAR(g0.width_m, 0.08 + 0.01, 1e-6);
  const Eigen::VectorXd q_home = HomeQ();
  w->manipulator_hand().CommandActuators(robot::ControlMode::kForce, Eigen::Vector2d::Constant(10.0));
  double min_rate = 0;
  for (int k = 0; k < 150; ++k) {
    const robot::ArmState s = w->manipulator_arm().Read();  // hold the arm near home with a stiff PD
    w->manipulator_arm().Command(robot::ControlMode::kTorque, 400.0 * (q_home - s.q) - 20.0 * s.qd);
    ASSERT_TRUE(w->Advance().ok());
    min_rate = std::min(min_rate, w->manipulator_hand().Read().jaw.width_rate_mps);
  }
  const robot::GripperState g1 = w->manipulator_hand().Read().jaw;
  EXPECT_LT(g1.width_m, g0.width_m - 0.05);
  EXPECT_LT(min_rate, -0.05);
  EXPECT_NEAR(g1.force_N, 10.0, 1e-9);
  w->manipulator_hand().CommandActuators(robot::ControlMode::kForce, Eigen::Vector2d::Constant(-1000.0));  // opens, clipped to the motors' 40 N
  ASSERT_TRUE(w->Advance().ok());
  EXPECT_NEAR(w->manipulator_hand().Read().jaw.force_N, -40.0, 1e-9);
  EXPECT_FALSE(w->ReadGroundTruth().contacts.robot_touched_table);
}

TEST(SimWorld, DivergedPhysicsIsAnErrorNotACrash) {
  // A copy of the scene with an absurdly stiff spring: explicit in MuJoCo's
  // integrators, it blows up on the first step (no settling, so Create succeeds).
  TempDir dir;
  fs::create_directories(dir.path() / "robots");
  fs::create_directories(dir.path() / "scenes");
  fs::copy(kSourceDir + "/models/robots/baxter_like", dir.path() / "robots/baxter_like");
  std::string xml = ReadText(kSourceDir + "/models/scenes/pick_place.xml");
  const std::string spring =
      "<body name=\"spring\" pos=\"2 2 0.5\">"
      "<joint name=\"spring_joint\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" ref=\"0.5\" "
      "springref=\"0\" "
      "stiffness=\"1e9\" damping=\"0\" armature=\"0\"/>"
      "<inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-6 1e-6 1e-6\"/></body></worldbody>";
  const size_t at = xml.rfind("</worldbody>");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, std::string("</worldbody>").size(), spring);
  WriteText(dir.path() / "scenes/diverge.xml", xml);
  nlohmann::json j = ReadJson(kScene);
  j["mjcf"] = "diverge.xml";
  j["settle_s"] = 0;
  WriteText(dir.path() / "scenes/diverge.json", j.dump());

  SimOptions o;
  o.scene_path = (dir.path() / "scenes/diverge.json").string();
  auto w = SimWorld::Create(o);
  ASSERT_TRUE(w.ok()) << w.status().ToString();
  const Status s = (*w)->Advance();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kInternal);
  EXPECT_NE(s.message().find("diverged"), std::string::npos) << s.message();
  EXPECT_FALSE((*w)->Advance().ok()) << "a diverged world stays failed";
}

}  // namespace
}  // namespace autograsp::sim

namespace autograsp::sim {

// ---- objects built from an object library ------------------------------------------

namespace {

// pick_place.json plus four objects built from models/objects/tabletop_objects.json.
nlohmann::json SceneWithBuiltObjects() {
  nlohmann::json j = ReadJson(kScene);
  j["mjcf"] = kSourceDir + "/models/scenes/pick_place.xml";
  j["robot"] = kSourceDir + "/models/robots/baxter_like";
  j["object_library"] = kSourceDir + "/models/objects/tabletop_objects.json";
  const auto region = [](double x0, double x1, double y0, double y1) {
    return nlohmann::json{{"region", {{"x", {x0, x1}}, {"y", {y0, y1}}, {"yaw", {0.0, 3.0}}}}};
  };
  j["objects"].push_back({{"name", "can"}, {"entry", "soup_can"}, {"place", region(0.93, 0.98, 0.15, 0.2)}});
  j["objects"].push_back({{"name", "ball"}, {"entry", "tennis_ball"}, {"place", region(0.93, 0.98, -0.55, -0.5)}});
  j["objects"].push_back({{"name", "crate"}, {"entry", "crate"},
                          {"place", {{"between", {"can", "ball"}}, {"jitter_m", 0.01}}}});
  j["objects"].push_back({{"name", "mat"}, {"entry", "place_mat"}, {"fixed", true},
                          {"place", region(0.45, 0.47, 0.15, 0.17)}});
  return j;
}

}  // namespace

TEST(SimWorld, BuildsObjectsFromTheObjectLibrary) {
  TempDir dir;
  const fs::path path = dir.path() / "built.json";
  WriteText(path, SceneWithBuiltObjects().dump());
  SimOptions o;
  o.scene_path = path.string();
  o.seed = 3;
  auto w = SimWorld::Create(o);
  ASSERT_TRUE(w.ok()) << w.status().ToString();
  const GroundTruth t = (*w)->ReadGroundTruth();
  ASSERT_EQ(t.objects.size(), 7u);
  const double top = t.table_top.X_WO.translation().z() + t.table_top.half_size_m.z();
  // Independent answer: the library file's extents (full sizes) and the table top.
  const std::map<std::string, Vec3> half = {{"can", Vec3(0.033, 0.033, 0.05)},
                                            {"ball", Vec3(0.0335, 0.0335, 0.0335)},
                                            {"crate", Vec3(0.06, 0.04, 0.03)},
                                            {"mat", Vec3(0.075, 0.075, 0.002)}};
  for (const auto& [name, h] : half) {
    const BoxTruth& b = Box(t, name);
    EXPECT_LT((b.half_size_m - h).norm(), 1e-9) << name;
    EXPECT_NEAR(b.X_WO.translation().z(), top + h.z(), name == "mat" ? 1e-9 : 2e-3) << name;
  }
  const Vec3 can = Box(t, "can").X_WO.translation(), ball = Box(t, "ball").X_WO.translation();
  const Vec3 crate = Box(t, "crate").X_WO.translation();
  EXPECT_LT((crate.head<2>() - 0.5 * (can + ball).head<2>()).norm(), 0.01 * std::sqrt(2) + 3e-3);
  EXPECT_GE(can.x(), 0.93 - 3e-3);
  EXPECT_LE(can.y(), 0.2 + 3e-3);
  // The hand-made items are where they were: the same seed, the same draws first.
  SimOptions plain;
  plain.scene_path = kScene;
  plain.seed = 3;
  auto p = SimWorld::Create(plain);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ((*w)->placements()[0].x_m, (*p)->placements()[0].x_m);
  // Every free built object has its own instance draw; the fixed mat none.
  const InstanceTruth& inst = (*w)->ReadInstanceTruth();
  ASSERT_EQ(inst.object_mass_scale.size(), 7u);
  EXPECT_EQ(inst.object_mass_scale[6], 1.0);
  EXPECT_NE(inst.object_mass_scale[3], 1.0);
}

TEST(SimWorld, BuiltObjectErrorsNameTheSceneAndTheObject) {
  TempDir dir;
  const fs::path path = dir.path() / "built.json";
  nlohmann::json j = SceneWithBuiltObjects();
  j["objects"][4]["entry"] = "no_such_entry";
  WriteText(path, j.dump());
  SimOptions o;
  o.scene_path = path.string();
  auto w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("objects[4].entry"), std::string::npos) << w.status().message();
  EXPECT_NE(w.status().message().find("no_such_entry"), std::string::npos) << w.status().message();
  // An object both in the MJCF and built, or neither.
  j = SceneWithBuiltObjects();
  j["objects"][3]["body"] = "object";
  WriteText(path, j.dump());
  auto c = LoadSceneConfig(path.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("objects[3]"), std::string::npos) << c.status().message();
  // A between rule naming a later object.
  j = SceneWithBuiltObjects();
  j["objects"][5]["place"]["between"] = {"can", "mat"};
  WriteText(path, j.dump());
  c = LoadSceneConfig(path.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("'mat' is not an object listed before"), std::string::npos)
      << c.status().message();
}

}  // namespace autograsp::sim
