// Tests of the scene generator (placement.h, SimWorld::Impl::DrawScene): the
// between rule's along / off-line offsets, the footprint-gap and table checks,
// rejection counting, drawn sizes reaching the model, and the reach check
// against an independent IK solve.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/placement.h"
#include "autograsp/sim/sim_world.h"
#include "sim_test_util.h"

namespace autograsp::sim {
namespace {

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kWide = kSourceDir + "/models/scenes/pick_place_wide.json";

/// Two region objects a (at x in [0, 1]) and b (x in [2, 3]), and c between them.
SceneConfig ThreeObjects(double along_lo, double along_hi, double off_lo, double off_hi) {
  SceneConfig s;
  s.json_path = "test_scene.json";
  SceneObject a, b, c;
  a.name = "a";
  a.placement.region = {0, 1, 0, 1, 0, 0};
  b.name = "b";
  b.placement.region = {2, 3, 0, 1, 0, 0};
  c.name = "c";
  c.placement.kind = PlacementRule::Kind::kBetween;
  c.placement.between_a = "a";
  c.placement.between_b = "b";
  c.placement.along_min = along_lo;
  c.placement.along_max = along_hi;
  c.placement.off_line_min_m = off_lo;
  c.placement.off_line_max_m = off_hi;
  s.objects = {a, b, c};
  return s;
}

const std::vector<std::array<double, 3>> kSizes(3, {0.1, 0.1, 0.1});

TEST(DrawObjects, BetweenIsAlongTheSegmentAndOffTheLineWithinTheDrawnBounds) {
  const SceneConfig s = ThreeObjects(0.3, 0.7, -0.2, 0.2);
  Rng rng(5);
  double min_along = 1, max_along = 0, min_off = 1, max_off = -1;
  for (int k = 0; k < 2000; ++k) {
    const std::vector<DrawnObject> d = DrawObjects(s, kSizes, rng);
    ASSERT_EQ(d.size(), 3u);
    const Eigen::Vector2d pa(d[0].pose.x_m, d[0].pose.y_m), pb(d[1].pose.x_m, d[1].pose.y_m),
        pc(d[2].pose.x_m, d[2].pose.y_m);
    const Eigen::Vector2d u = (pb - pa).normalized(), n(-u.y(), u.x());
    const double along = (pc - pa).dot(u) / (pb - pa).norm(), off = (pc - pa).dot(n);
    min_along = std::min(min_along, along);
    max_along = std::max(max_along, along);
    min_off = std::min(min_off, off);
    max_off = std::max(max_off, off);
  }
  EXPECT_GE(min_along, 0.3 - 1e-12);
  EXPECT_LE(max_along, 0.7 + 1e-12);
  EXPECT_LT(min_along, 0.32);  // the whole interval is used
  EXPECT_GT(max_along, 0.68);
  EXPECT_GE(min_off, -0.2 - 1e-12);
  EXPECT_LE(max_off, 0.2 + 1e-12);
  EXPECT_LT(min_off, -0.18);
  EXPECT_GT(max_off, 0.18);
}

TEST(DrawObjects, DefaultBetweenIsExactlyTheMidpoint) {
  const SceneConfig s = ThreeObjects(0.5, 0.5, 0, 0);
  Rng rng(9);
  for (int k = 0; k < 100; ++k) {
    const std::vector<DrawnObject> d = DrawObjects(s, kSizes, rng);
    EXPECT_EQ(d[2].pose.x_m, 0.5 * (d[0].pose.x_m + d[1].pose.x_m));
    EXPECT_EQ(d[2].pose.y_m, 0.5 * (d[0].pose.y_m + d[1].pose.y_m));
  }
}

TEST(DrawObjects, DrawnSizesStayInTheirRangesAndOthersKeepTheGeoms) {
  SceneConfig s = ThreeObjects(0.5, 0.5, 0, 0);
  s.objects[1].has_size_range = true;
  s.objects[1].size_range = SizeRange{{0.02, 0.03, 0.05}, {0.04, 0.03, 0.3}};
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    const std::vector<DrawnObject> d = DrawObjects(s, kSizes, rng);
    EXPECT_FALSE(d[0].resized);
    EXPECT_EQ(d[0].size_m[2], 0.1);
    ASSERT_TRUE(d[1].resized);
    EXPECT_GE(d[1].size_m[0], 0.02);
    EXPECT_LE(d[1].size_m[0], 0.04);
    EXPECT_EQ(d[1].size_m[1], 0.03);
    EXPECT_GE(d[1].size_m[2], 0.05);
    EXPECT_LE(d[1].size_m[2], 0.3);
  }
}

TEST(DrawScene, RejectsOverlappingFootprintsAndCountsTheRejections) {
  // c between a and b on the line: with 0.1 m boxes a and c are at least
  // 1 m apart, so only a huge gap rejects; a 1.3 m gap rejects some draws.
  SceneConfig s = ThreeObjects(0.5, 0.5, 0, 0);
  s.generator.max_draws = 1000;
  s.generator.min_gap_m = 0.9;
  Result<SceneDraw> d = DrawScene(s, kSizes, 4, nullptr);
  ASSERT_TRUE(d.ok()) << d.status().ToString();
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = i + 1; j < 3; ++j) EXPECT_GE(FootprintGap(d->objects[i], d->objects[j]), 0.9);
  }
  int rejected = 0;
  for (const auto& [why, n] : d->rejected) {
    EXPECT_EQ(why.rfind("too close: ", 0), 0u) << why;
    rejected += n;
  }
  EXPECT_EQ(rejected + 1, d->draws);
  EXPECT_GT(rejected, 0);
  // The check callback's reasons count too, and no passing draw is an error
  // naming the file, the field and the reasons.
  s.generator.min_gap_m = 0;
  s.generator.max_draws = 7;
  Result<SceneDraw> none =
      DrawScene(s, kSizes, 4, [](const std::vector<DrawnObject>&) { return std::string("never"); });
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(none.status().message().find("test_scene.json"), std::string::npos);
  EXPECT_NE(none.status().message().find("generator.max_draws"), std::string::npos);
  EXPECT_NE(none.status().message().find("never x7"), std::string::npos);
}

TEST(DrawScene, WithoutChecksTheFirstDrawIsKept) {
  const SceneConfig s = ThreeObjects(0.3, 0.7, -0.1, 0.1);
  Result<SceneDraw> d = DrawScene(s, kSizes, 11, nullptr);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->draws, 1);
  Rng rng(11);
  const std::vector<DrawnObject> first = DrawObjects(s, kSizes, rng);
  EXPECT_EQ(d->objects[2].pose.x_m, first[2].pose.x_m);
}

// ---- the wide scene through the sim ------------------------------------------------

TEST(WideScene, DrawsOnTheTableWithinReachAndResizesTheGeoms) {
  Result<robot::RobotPackage> pkg =
      robot::LoadRobotPackage(kSourceDir + "/models/robots/baxter_like");
  ASSERT_TRUE(pkg.ok()) << pkg.status().ToString();
  Result<robot::ArmKinematics> arm = robot::ArmKinematics::Create(
      pkg->model, pkg->description.manipulator_chain().base, pkg->description.tool_frame);
  ASSERT_TRUE(arm.ok());
  int total_rejected = 0;
  for (uint64_t seed : {21u, 22u, 23u}) {
    SimOptions o;
    o.scene_path = kWide;
    o.seed = seed;
    auto w = SimWorld::Create(o);
    ASSERT_TRUE(w.ok()) << w.status().ToString();
    const SceneDraw& draw = (*w)->scene_draw();
    const GroundTruth t = (*w)->ReadGroundTruth();
    const double top = t.table_top.X_WO.translation().z() + t.table_top.half_size_m.z();
    for (const auto& [why, n] : draw.rejected) total_rejected += n;
    for (size_t i = 0; i < draw.objects.size(); ++i) {
      const DrawnObject& d = draw.objects[i];
      const ObjectTruth* truth = t.FindObject((*w)->scene().objects[i].name);
      ASSERT_NE(truth, nullptr);
      // The drawn size is the geom's size now (full extents = 2 x half).
      ASSERT_TRUE(d.resized);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(2 * truth->box.half_size_m[k], d.size_m[k], 1e-12);
      const SizeRange& range = (*w)->scene().objects[i].size_range;
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(d.size_m[k], range.lo_m[k]);
        EXPECT_LE(d.size_m[k], range.hi_m[k]);
      }
      // On the table: the footprint's bounding circle inside the top.
      const Vec3 c = t.table_top.X_WO.inverse() * Vec3(d.pose.x_m, d.pose.y_m, top);
      const double r = 0.5 * std::hypot(d.size_m[0], d.size_m[1]);
      EXPECT_LE(std::fabs(c.x()) + r, t.table_top.half_size_m.x() + 1e-9);
      EXPECT_LE(std::fabs(c.y()) + r, t.table_top.half_size_m.y() + 1e-9);
      // Resting on it at its drawn height.
      EXPECT_NEAR(truth->box.X_WO.translation().z(), top + d.size_m[2] / 2, 2e-3);
    }
    // The item's grasp and pre-grasp: an IK solve of our own (many restarts,
    // from home) reaches one of the two grasp yaws within the limits.
    const DrawnObject& item = draw.objects[0];
    bool reached = false;
    for (double yaw : {item.pose.yaw_rad, item.pose.yaw_rad + M_PI}) {
      const Vec3 x(std::cos(yaw), std::sin(yaw), 0), z(0, 0, -1);
      Mat3 R;
      R << x, z.cross(x), z;
      robot::IkOptions ik;
      ik.restarts = 50;
      bool both = true;
      for (double h : {0.038, 0.158}) {
        const Pose X_BG =
            t.X_WB.inverse() * MakePose(R, Vec3(item.pose.x_m, item.pose.y_m, top + h));
        Result<robot::IkSolution> s =
            robot::SolveIk(*arm, X_BG, pkg->description.manipulator_chain().home_q, ik);
        if (!s.ok()) {
          both = false;
          break;
        }
        EXPECT_LT((arm->ForwardKinematics(s->q).translation() - X_BG.translation()).norm(), 1e-3);
      }
      reached = reached || both;
    }
    EXPECT_TRUE(reached) << "seed " << seed;
  }
  // The table is larger than the arm's reach: the generator had to reject.
  EXPECT_GT(total_rejected, 0);
}

TEST(WideScene, AnObjectBeyondTheArmsReachIsRejectedAsOutOfReach) {
  testing::TempDir dir;
  nlohmann::json j;
  std::ifstream(kWide) >> j;
  j["mjcf"] = kSourceDir + "/models/scenes/pick_place.xml";
  j["robot"] = kSourceDir + "/models/robots/baxter_like";
  j["generator"]["max_draws"] = 5;
  // The table's far left corner (0.95-0.98 m out, 0.15-0.20 m to the
  // left): beyond the right arm's reach at the inspection height. The pad
  // where the paper's scene has it.
  j["objects"][0]["place"]["region"]["x"] = {0.95, 0.98};
  j["objects"][0]["place"]["region"]["y"] = {0.15, 0.20};
  j["objects"][1]["place"]["region"]["x"] = {0.7, 0.7};
  j["objects"][1]["place"]["region"]["y"] = {-0.45, -0.45};
  const std::string path = (dir.path() / "far.json").string();
  std::ofstream(path) << j.dump();
  SimOptions o;
  o.scene_path = path;
  o.seed = 1;
  auto w = SimWorld::Create(o);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(w.status().message().find("out of reach: red_box x"), std::string::npos)
      << w.status().ToString();
  EXPECT_EQ(w.status().message().find("off the table: red_box"), std::string::npos)
      << w.status().ToString();
}

TEST(SceneConfig, GeneratorFieldErrorsNameTheField) {
  testing::TempDir dir;
  nlohmann::json base;
  std::ifstream(kWide) >> base;
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string field;
  };
  const std::vector<Case> cases{
      {[](nlohmann::json& j) {
         j["objects"][2]["place"]["along"] = {0.5, 1.5};
       },
       "objects[2].place.along"},
      {[](nlohmann::json& j) {
         j["objects"][0]["size_m"]["x"] = {0.0, 0.1};
       },
       "objects[0].size_m.x"},
      {[](nlohmann::json& j) {
         j["objects"][0]["size_m"]["w"] = {0.1, 0.1};
       },
       "objects[0].size_m.w"},
      {[](nlohmann::json& j) {
         j["objects"][0]["place"]["along"] = {0.1, 0.2};
       },
       "objects[0].place.along"},
      {[](nlohmann::json& j) { j["objects"][0]["place"]["reach"] = nlohmann::json::object(); },
       "objects[0].place.reach"},
      {[](nlohmann::json& j) { j["generator"]["max_draws"] = 0; }, "generator.max_draws"},
      {[](nlohmann::json& j) { j["generator"]["min_gap_m"] = -1; }, "generator.min_gap_m"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = base;
    c.edit(j);
    const std::string path = (dir.path() / "bad.json").string();
    std::ofstream(path) << j.dump();
    Result<SceneConfig> s = LoadSceneConfig(path);
    ASSERT_FALSE(s.ok()) << c.field;
    EXPECT_NE(s.status().message().find(c.field), std::string::npos) << s.status().ToString();
    EXPECT_NE(s.status().message().find("bad.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace autograsp::sim
