// The recorded trial as others see it: trial.glb through the Khronos glTF
// validator, and replay.html in headless Chromium (WebGL on SwiftShader),
// stepped to known sim times and checked against the sim's own poses
// projected with the page's camera: the item where the replay puts it, the
// arm where it was, the timeline drawn. A page that does not load, draw or
// animate fails here.
#include "autograsp/eval/replay_page.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/trial_recorder.h"

namespace autograsp::eval {
namespace {

namespace fs = std::filesystem;

TEST(ReplayPage, Base64MatchesTheRfcVectors) {
  // RFC 4648, section 10.
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : vectors) EXPECT_EQ(Base64(in), out) << in;
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ReplayPage, TheTemplateHasItsViewerAndDataMarker) {
  const std::string_view page = ReplayPageTemplate();
  EXPECT_NE(page.find("<!--AUTOGRASP_TRIAL_DATA-->"), std::string::npos);
  EXPECT_EQ(page.find("/*AUTOGRASP_VIEWER*/"), std::string::npos);  // filled by the bundle
  EXPECT_GT(page.size(), 100000u);                                  // three.js is in it
}

TEST(ReplayPage, NeedsTheSceneAndAJsonObject) {
  const std::string dir = ::testing::TempDir() + "/replay_page_empty";
  fs::create_directories(dir);
  EXPECT_EQ(WriteReplayPage(dir, "{}", {}).code(), StatusCode::kNotFound);
  EXPECT_EQ(WriteReplayPage(dir, "[1]", {}).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(WriteReplayPage(dir, "{", {}).code(), StatusCode::kInvalidInput);
  EXPECT_FALSE(fs::exists(dir + "/replay.html"));
}

/// One recorded trial (the ideal robot with the package's calibration), in a
/// folder of this process's own: ctest runs each test of this file as its own
/// process, two at a time, and each records the trial.
struct Recorded {
  std::string dir;
  PickPlaceTrialResult result;
  ~Recorded() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const Recorded& Trial() {
  static const std::unique_ptr<const Recorded> recorded = [] {
    PickPlaceTrialOptions o;
    o.instance_errors.enabled = false;
    o.keep_diagnostics = true;
    o.replay_rate_hz = 30;
    auto r = RunPickPlaceTrial(0, 7, o);
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    std::unique_ptr<Recorded> rec(
        new Recorded{::testing::TempDir() + "/replay_page_trial_" + std::to_string(::getpid()),
                     std::move(r).value()});
    auto files = RecordTrial(rec->dir, rec->result);
    if (!files.ok()) throw std::runtime_error(files.status().ToString());
    return std::unique_ptr<const Recorded>(std::move(rec));
  }();
  return *recorded;
}

TEST(ReplayPage, TheSceneIsValidGltf) {
  const Recorded& t = Trial();
  const std::string cmd =
      std::string(AUTOGRASP_NODE) + " " + AUTOGRASP_GLTF_VALIDATOR + " " + t.dir + "/trial.glb";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// The page's fixed layout (web/replay/src/replay.html) in a 1280 x 800 window.
constexpr int kWindowW = 1280, kWindowH = 800, kViewW = 1280 - 360, kViewH = 800 - 140;
constexpr double kFovDeg = 40;

/// The camera the test puts in the URL: eye and target in W.
struct View {
  Vec3 eye, target;
  /// Pixel of world point p in the 3D view (three.js: vertical fov, square
  /// pixels, world z up as the page sets it).
  cv::Point2d Project(const Vec3& p) const {
    const Vec3 f = (target - eye).normalized();
    const Vec3 r = f.cross(Vec3::UnitZ()).normalized();
    const Vec3 u = r.cross(f);
    const Vec3 d = p - eye;
    const double t = std::tan(kFovDeg * M_PI / 360);
    const double x = d.dot(r) / (d.dot(f) * t * kViewW / kViewH), y = d.dot(u) / (d.dot(f) * t);
    return {(x + 1) / 2 * kViewW, (1 - y) / 2 * kViewH};
  }
};

/// Screenshot of the page at sim time t seen from `view`.
cv::Mat Screenshot(const std::string& page, double t, const View& v, const std::string& png) {
  std::ostringstream url;
  url << "file://" << page << "#t=" << t << "&view=" << v.eye.x() << "," << v.eye.y() << ","
      << v.eye.z() << "," << v.target.x() << "," << v.target.y() << "," << v.target.z() << ","
      << kFovDeg;
  const std::string profile =
      ::testing::TempDir() + "/chromium_profile_" + std::to_string(getpid());
  const std::string cmd =
      "chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
      "--no-first-run --hide-scrollbars --user-data-dir=" +
      profile + " --window-size=" + std::to_string(kWindowW) + "," + std::to_string(kWindowH) +
      " --virtual-time-budget=20000 --screenshot=" + png + " '" + url.str() + "' >/dev/null 2>&1";
  fs::remove(png);
  if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "chromium failed: " << cmd;
  return cv::imread(png);  // BGR
}

/// Pixels within `radius` of p that satisfy `pred(b, g, r)`, as a fraction.
template <class Pred>
double Fraction(const cv::Mat& img, cv::Point2d p, int radius, Pred pred) {
  int n = 0, hit = 0;
  for (int y = static_cast<int>(p.y) - radius; y <= static_cast<int>(p.y) + radius; ++y) {
    for (int x = static_cast<int>(p.x) - radius; x <= static_cast<int>(p.x) + radius; ++x) {
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      ++n;
      hit += pred(c[0], c[1], c[2]) ? 1 : 0;
    }
  }
  return n ? static_cast<double>(hit) / n : 0;
}

bool Red(int b, int g, int r) { return r > 120 && r > 2 * g && r > 2 * b; }

TEST(ReplayPage, ChromiumShowsTheItemAndTheArmWhereTheSimHadThem) {
  const Recorded& t = Trial();
  const sim::TrialReplay& replay = *t.result.replay;
  const int last = replay.frames() - 1;
  // The item ("object" in pick_place.xml) at the start and at the end.
  const Vec3 item0 = replay.BodyPose("object", 0).translation();
  const Vec3 item1 = replay.BodyPose("object", last).translation();
  ASSERT_GT((item1 - item0).norm(), 0.2);  // it was carried to the pad
  // The time the hand closed on the item (the end of Grasp), and where the
  // flange was then.
  double t_grasp = -1;
  for (const auto& a : t.result.outcome.records) {
    if (a.name == "Grasp") t_grasp = a.end_time_s;
  }
  ASSERT_GT(t_grasp, 0);
  const int grasp_frame =
      static_cast<int>(std::lround((t_grasp - replay.start_s()) * replay.rate_hz()));
  const Vec3 flange = replay.BodyPose("r_flange", grasp_frame).translation();
  const double t_at_grasp = replay.start_s() + grasp_frame / replay.rate_hz();

  View v;
  v.target = (item0 + item1) / 2;
  v.eye = v.target + Vec3(0.75, -0.433, 0.5) * 1.4;
  const std::string page = t.dir + "/replay.html";
  const cv::Mat start = Screenshot(page, replay.start_s(), v, t.dir + "/shot_start.png");
  const cv::Mat grasp = Screenshot(page, t_at_grasp, v, t.dir + "/shot_grasp.png");
  const cv::Mat end = Screenshot(page, replay.end_s(), v, t.dir + "/shot_end.png");
  ASSERT_FALSE(start.empty());
  ASSERT_EQ(start.cols, kWindowW);
  ASSERT_EQ(start.rows, kWindowH);

  // The red item: at its start place first, at the pad at the end, and gone
  // from its start place then.
  EXPECT_GT(Fraction(start, v.Project(item0), 3, Red), 0.8);
  EXPECT_GT(Fraction(end, v.Project(item1), 3, Red), 0.8);
  EXPECT_LT(Fraction(end, v.Project(item0), 3, Red), 0.2);
  // The arm: at grasp time its flange is drawn where the sim had it, on a
  // spot that showed something else at the start.
  const cv::Point2d f = v.Project(flange);
  EXPECT_GT(Fraction(grasp, f, 3,
                     [&](int b, int g, int r) {
                       const cv::Vec3b s =
                           start.at<cv::Vec3b>(static_cast<int>(f.y), static_cast<int>(f.x));
                       return std::abs(b - s[0]) + std::abs(g - s[1]) + std::abs(r - s[2]) > 60;
                     }),
            0.5);
  // The timeline: the actions' bar (green: every action ok) across the bottom.
  for (int x : {100, 640, 1200}) {
    EXPECT_GT(Fraction(end, cv::Point2d(x, kWindowH - 104 + 30), 2,
                       [](int b, int g, int r) { return g > r + 40 && g > b + 40; }),
              0.9)
        << "timeline at x = " << x;
  }
}

}  // namespace
}  // namespace autograsp::eval
