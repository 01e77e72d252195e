// One complete seeded pick-and-place inside the test run, plus the
// properties eval promises: determinism per seed, scoring from ground truth,
// clear errors for bad inputs.
#include "autograsp/eval/pick_place_trial.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "autograsp/eval/pick_place_suite.h"
#include "autograsp/eval/test/trial_events.h"
#include "autograsp/eval/trial_recorder.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/sim/scene_config.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/task/pick_place_actions.h"
#include "autograsp/world/object_library.h"

namespace autograsp::eval {
namespace {

const std::string kRoot = AUTOGRASP_SOURCE_DIR;

/// The ideal robot (no instance errors): its nominal mounts are exact, so one
/// stereo calibration serves every trial.
sim::InstanceErrorOptions Ideal() {
  sim::InstanceErrorOptions e;
  e.enabled = false;
  return e;
}

/// One calibration of the ideal robot for the whole test binary (a few seconds).
const std::string& CalibrationFile() {
  static const std::string path = [] {
    const std::string p = ::testing::TempDir() + "/pick_place_trial_test_calibration.yml";
    CalibrationSessionOptions o;
    o.calibrate_mounts = false;
    auto r = CalibrateAndSave(kRoot + "/models/scenes/pick_place.json", 3, o, p, 0, Ideal());
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    return p;
  }();
  return path;
}

PickPlaceTrialOptions Options() {
  PickPlaceTrialOptions o;
  o.root_dir = kRoot;
  o.calibration_file = CalibrationFile();
  o.instance_errors = Ideal();
  return o;
}

/// The record as JSON without the fields that measure the machine.
nlohmann::json Deterministic(const TrialRecord& r) {
  nlohmann::json j = nlohmann::json::parse(TrialToJsonLine(r));
  j.erase("timings_ms");
  j.erase("wall_time_s");
  return j;
}

using testing::HasEvent;

TEST(PickPlaceTrialTest, OrientationCnnByDefaultAndMomentsFallbackWithAReason) {
  PickPlaceTrialOptions o = Options();
  ASSERT_EQ(o.orientation_estimator, "cnn");
  auto cnn = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(cnn.ok()) << cnn.status().ToString();
  EXPECT_TRUE(HasEvent(*cnn, "orientation estimator: cnn"));
  EXPECT_TRUE(cnn->record.success) << cnn->record.failure_reason;
  EXPECT_LT(cnn->record.metrics.at("orientation_error_deg").at(0), 3.0);

  o.orientation_weights = "/nonexistent/orientation_cnn.pt";
  auto fallback = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(fallback.ok()) << fallback.status().ToString();
  EXPECT_TRUE(HasEvent(*fallback, "falling back to the moments estimator"));
  EXPECT_TRUE(HasEvent(*fallback, "/nonexistent/orientation_cnn.pt"));
  EXPECT_TRUE(fallback->record.success) << fallback->record.failure_reason;

  o.orientation_estimator = "sideways";
  EXPECT_FALSE(RunPickPlaceTrial(0, 7, o).ok());
}

TEST(PickPlaceTrialTest, CalibrationMeetsItsTargets) {
  // A robot instance with its camera mounts off the drawing: the stereo pair,
  // then the mounts, which the robot measures itself.
  CalibrationSessionOptions o;
  const std::string p = ::testing::TempDir() + "/cal_targets.yml";
  auto r = CalibrateAndSave(kRoot + "/models/scenes/pick_place.json", 11, o, p, 0,
                            sim::InstanceErrorOptions{});
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_LE(r->calibration.rms_px, 0.3);
  EXPECT_LE(r->baseline_error_mm, 1.0);
  EXPECT_LE(r->table_height_error_mm, 2.0);
  EXPECT_GE(r->calibration.num_views, 8);
  ASSERT_EQ(r->mount_errors.size(), 2u);
  for (const MountError& e : r->mount_errors) {
    EXPECT_LT(e.position_mm, 2.0) << e.camera;
    EXPECT_LT(e.rotation_deg, 0.3) << e.camera;
  }
  // The mounts are in the file and come back from it.
  auto loaded = perception::LoadStereoCalibration(p);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  ASSERT_EQ(loaded->mounts.size(), 2u);
  EXPECT_TRUE(loaded->mounts[0].X_MC.isApprox(r->calibration.mounts[0].X_MC, 1e-9));
}

TEST(PickPlaceTrialTest, ARobotInstanceCalibratesItselfThenSucceeds) {
  PickPlaceTrialOptions o = Options();
  o.instance_errors = sim::InstanceErrorOptions{};
  o.calibrate_to = ::testing::TempDir() + "/instance_calibration.yml";
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
  ASSERT_EQ(r->record.metrics.at("hand_eye_error_mm").size(), 2u);
  for (double e : r->record.metrics.at("position_error_mm")) EXPECT_LT(e, 6.0);
}

TEST(PickPlaceTrialTest, OneSeededTrialSucceedsAndIsDeterministic) {
  auto a = RunPickPlaceTrial(0, 7, Options());
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  EXPECT_TRUE(a->record.success) << a->record.failure_reason;
  const auto& pos = a->record.metrics.at("position_error_mm");
  ASSERT_EQ(pos.size(), 3u);  // object, obstacle, pad
  for (double e : pos) EXPECT_LT(e, 6.0);
  EXPECT_LT(a->record.metrics.at("orientation_error_deg").at(0), 3.0);
  EXPECT_LT(a->record.metrics.at("place_error_mm").at(0), 40.0);
  EXPECT_TRUE(a->record.timings_ms.count("perceive"));
  // Every action of the task ran and succeeded, in order.
  std::vector<std::string> names;
  for (const auto& rec : a->outcome.records) names.push_back(rec.name);
  const std::vector<std::string> expected = {
      "LoadCalibration", "Perceive", "InspectObject", "ComputeGrasp", "Approach", "Grasp", "Lift",
      "CarryOver",       "Place",    "Release",       "Retreat"};
  EXPECT_EQ(names, expected);

  auto b = RunPickPlaceTrial(0, 7, Options());
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(Deterministic(a->record), Deterministic(b->record));
}

// --record: the pictures, trial.json with what the robot believed and the
// tree's status changes, the replay as glTF and as video; keeping the replay
// does not change the trial.
TEST(PickPlaceTrialTest, ARecordedTrialHasItsReplayAndTheSameOutcome) {
  PickPlaceTrialOptions o = Options();
  o.keep_diagnostics = true;
  o.replay_rate_hz = 30;
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_NE(r->replay, nullptr);
  EXPECT_NEAR(r->replay->end_s(), r->record.sim_time_s, 1.0 / 30 + 1e-9);
  auto plain = RunPickPlaceTrial(0, 7, Options());
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->replay, nullptr);
  EXPECT_EQ(Deterministic(r->record), Deterministic(plain->record));

  const std::string dir = ::testing::TempDir() + "/recorded_trial";
  RecordOptions ro;
  ro.video = true;
  ro.video_options.width = 320;
  ro.video_options.height = 240;
  auto files = RecordTrial(dir, *r, ro);
  ASSERT_TRUE(files.ok()) << files.status().ToString();
  for (const char* f : {"stereo_pair.png", "path.png", "trial.json", "trial.glb", "trial.mp4"}) {
    EXPECT_NE(files->find(dir + "/" + f), std::string::npos) << f;
    EXPECT_GT(std::filesystem::file_size(dir + "/" + f), 1000u) << f;
  }
  std::ifstream in(dir + "/trial.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("believed"));
  EXPECT_EQ(j["believed"]["perceived_items"].size(), 3u);
  EXPECT_FALSE(j["believed"]["planned_grasp_path_B_m"].empty());
  EXPECT_FALSE(j["node_transitions"].empty());

  // Bad video options: an error before anything is written.
  ro.video_options.width = 3;
  EXPECT_EQ(RecordTrial(dir, *r, ro).status().code(), StatusCode::kInvalidInput);
}

// The task file with the CarryOver's min_clearance_m replaced.
std::string TaskWithClearance(const std::string& clearance) {
  std::ifstream in(kRoot + "/tasks/pick_place.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string key = "min_clearance_m=\"0.02\"";
  const size_t at = xml.find(key);
  if (at == std::string::npos) throw std::runtime_error("tasks/pick_place.xml has no " + key);
  xml.replace(at, key.size(), "min_clearance_m=\"" + clearance + "\"");
  const std::string path = ::testing::TempDir() + "/clearance_" + clearance + ".xml";
  std::ofstream(path) << xml;
  return path;
}

// A failure class of the wide suite: no carry-over spline both clears the
// obstacle and stays within the arm's reach. The reason names the class and
// lists every try with its own reason.
TEST(PickPlaceTrialTest, ACarryOverThatNothingClearsFailsWithEveryTrysReason) {
  PickPlaceTrialOptions o = Options();
  o.task = TaskWithClearance("0.4");  // 40 cm over the obstacle: beyond the arm
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_EQ(FailureClass(r->record.failure_reason), "CarryOver: no_solution")
      << r->record.failure_reason;
  EXPECT_NE(r->record.failure_reason.find("no carry-over spline clears the obstacle by 400.0 mm"),
            std::string::npos);
  EXPECT_NE(r->record.failure_reason.find("k1 1.000: "), std::string::npos);
  EXPECT_NE(r->record.failure_reason.find(" (C1): "), std::string::npos);
}

// The wide scene end to end: sizes drawn and told to the robot, the transit
// over located items, the carry-over's choice logged.
TEST(PickPlaceTrialTest, AWideSceneTrialSucceedsAndLogsTheCarryOverChoice) {
  PickPlaceTrialOptions o = Options();
  o.scene = "models/scenes/pick_place_wide.json";
  auto r = RunPickPlaceTrial(0, 15004, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
  EXPECT_TRUE(HasEvent(*r, "carry_over: k1 ")) << "no carry-over choice logged";
  ASSERT_EQ(r->record.metrics.count("scene_rejected_draws"), 1u);
}

TEST(PickPlaceTrialTest, TickedSleepsHoldTheObjectBetweenBlockingActions) {
  // The tree runs RUNNING ticks between the blocking actions: the executor
  // holds the arm (and the grasp) one control period per tick.
  const std::string task = ::testing::TempDir() + "/ticked_task.xml";
  std::ofstream(task) << R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="pick_place">
      <LoadCalibration/>
      <Perceive attempts="3"/>
      <InspectObject item="red_box" height_m="0.30"/>
      <ComputeGrasp item="red_box" grasp_height_m="0.038" pregrasp_height_m="0.12"/>
      <Approach speed_mps="0.25" descend_speed_mps="0.06"/>
      <Grasp force_N="15" timeout_s="2"/>
      <Lift height_m="0.06"/>
      <SubTree ID="Settle" wait_ms="300"/>
      <CarryOver item="red_box" obstacle="blue_block" target="green_pad" k1="1.0" k2="0.6"
                 duration_s="4" min_clearance_m="0.02"/>
      <Place item="red_box" target="green_pad" gap_m="0.002"/>
      <Release timeout_s="2"/>
      <Retreat height_m="0.12" settle_s="0.5"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Settle">
    <Sequence>
      <Sleep name="settle" msec="{wait_ms}"/>
      <ForceSuccess><Timeout msec="100"><Sleep name="cut" msec="5000"/></Timeout></ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>)";
  PickPlaceTrialOptions o = Options();
  o.task = task;
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
  std::map<std::string, task::ActionRecord> by_name;
  for (const auto& rec : r->outcome.records) by_name[rec.name] = rec;
  ASSERT_TRUE(by_name.count("settle") && by_name.count("cut") && by_name.count("CarryOver"));
  EXPECT_NEAR(by_name["settle"].end_time_s - by_name["settle"].start_time_s, 0.3, 0.005);
  EXPECT_TRUE(by_name["cut"].halted);
  EXPECT_NEAR(by_name["cut"].end_time_s - by_name["cut"].start_time_s, 0.1, 0.005);
  EXPECT_NEAR(by_name["CarryOver"].start_time_s, by_name["cut"].end_time_s, 1e-9);
  EXPECT_GT(r->outcome.ticks, 100);
}

TEST(PickPlaceTrialTest, ARobotThatCannotCalibrateFailsItsTrialWithTheReason) {
  PickPlaceTrialOptions o = Options();
  o.instance_errors = sim::InstanceErrorOptions{};
  o.calibrate_to = ::testing::TempDir() + "/uncalibrated.yml";
  o.calibration.mounts.num_views = 3;
  o.calibration.mounts.solver.min_views = 10;  // more views than it takes
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << "a failed calibration is a failed trial, not an error: "
                      << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_NE(r->record.failure_reason.find("calibration: not_found"), std::string::npos)
      << r->record.failure_reason;
  EXPECT_FALSE(std::filesystem::exists(o.calibrate_to)) << "nothing half-written";
}

TEST(PickPlaceTrialTest, ObjectLibraryMatchesTheScene) {
  // The robot is told the item sizes (models/objects); the sim builds them
  // from the MJCF. They must agree or the stack plans for the wrong boxes.
  auto lib = world::LoadObjectLibrary(kRoot + "/models/objects/pick_place_items.json");
  ASSERT_TRUE(lib.ok()) << lib.status().ToString();
  sim::SimOptions so;
  so.scene_path = kRoot + "/models/scenes/pick_place.json";
  so.instance_errors = Ideal();
  auto w = sim::SimWorld::Create(so);
  ASSERT_TRUE(w.ok());
  const sim::GroundTruth t = (*w)->ReadGroundTruth();
  ASSERT_EQ(t.objects.size(), lib->items.size());
  for (const sim::ObjectTruth& o : t.objects) {
    auto spec = lib->Find(o.name);
    ASSERT_TRUE(spec.ok()) << o.name;
    EXPECT_LT((spec->size_m - 2 * o.box.half_size_m).norm(), 1e-6) << o.name;
  }
}

TEST(PickPlaceTrialTest, TheTaskFileNamesTheRoles) {
  auto tree = task::ParseTaskFile(kRoot + "/tasks/pick_place.xml");
  ASSERT_TRUE(tree.ok()) << tree.status().ToString();
  auto roles = ReadPickPlaceRoles(*tree);
  ASSERT_TRUE(roles.ok()) << roles.status().ToString();
  EXPECT_EQ(roles->item, "red_box");
  EXPECT_EQ(roles->obstacle, "blue_block");
  EXPECT_EQ(roles->target, "green_pad");
  // No obstacle named: an error saying which role and where it comes from.
  auto partial = task::ParseTaskString(R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
      <ComputeGrasp item="red_box"/><Place item="red_box" target="green_pad"/>
      </Sequence></BehaviorTree></root>)",
                                       "partial.xml");
  ASSERT_TRUE(partial.ok()) << partial.status().ToString();
  auto missing = ReadPickPlaceRoles(*partial);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("CarryOver obstacle"), std::string::npos)
      << missing.status().message();
  // Two actions naming different items for one role.
  auto clash = task::ParseTaskString(R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
      <ComputeGrasp item="red_box"/>
      <CarryOver item="blue_block" obstacle="blue_block" target="green_pad"/>
      </Sequence></BehaviorTree></root>)",
                                     "clash.xml");
  ASSERT_TRUE(clash.ok()) << clash.status().ToString();
  auto bad = ReadPickPlaceRoles(*clash);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("clash.xml:3"), std::string::npos)
      << bad.status().message();
  // ComputeGrasp's place_on is the target role too.
  auto place_on = task::ParseTaskString(R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
      <ComputeGrasp item="red_box" place_on="blue_block"/>
      <CarryOver item="red_box" obstacle="blue_block" target="green_pad"/>
      </Sequence></BehaviorTree></root>)",
                                        "place_on.xml");
  ASSERT_TRUE(place_on.ok()) << place_on.status().ToString();
  auto bad_target = ReadPickPlaceRoles(*place_on);
  ASSERT_FALSE(bad_target.ok());
  EXPECT_NE(bad_target.status().message().find("place_on.xml:3"), std::string::npos)
      << bad_target.status().message();
  // An action without its role port does not build.
  task::ActionRegistry registry;
  task::RegisterPickPlaceActions(registry);
  auto no_role = task::ParseTaskString(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
      <Place gap_m="0.002"/></BehaviorTree></root>)",
                                       "no_role.xml");
  ASSERT_TRUE(no_role.ok());
  auto exe = task::ExecutableTree::Build(*no_role, registry);
  ASSERT_FALSE(exe.ok());
  EXPECT_NE(exe.status().message().find("port 'item' is required"), std::string::npos)
      << exe.status().message();
}

TEST(PickPlaceTrialTest, EachRobotNamesItsDefaultAndWideScenes) {
  for (const char* robot : {"baxter_like", "panda_like"}) {
    auto d = PickPlaceDefaultsForRobot(kRoot, robot);
    ASSERT_TRUE(d.ok()) << d.status().ToString();
    ASSERT_EQ(d->named_scenes.count("default"), 1u) << robot;
    ASSERT_EQ(d->named_scenes.count("wide"), 1u) << robot;
    EXPECT_EQ(d->named_scenes.at("default"), d->scene);
    // The wide scene loads and names this robot.
    auto scene = sim::LoadSceneConfig(d->named_scenes.at("wide"));
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    EXPECT_NE(scene->robot_package.find(robot), std::string::npos);
    EXPECT_GT(scene->generator.max_draws, 1);
  }
}

TEST(PickPlaceTrialTest, BadInputsAreClearErrors) {
  // A malformed task file: the error names the file and the line.
  const std::string task = ::testing::TempDir() + "/bad_task.xml";
  std::ofstream(task) << "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sequence>\n"
                         "<Perceive atempts=\"2\"/>\n</Sequence>\n</BehaviorTree>\n</root>\n";
  PickPlaceTrialOptions o = Options();
  o.task = task;
  auto r = RunPickPlaceTrial(0, 1, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(task + ":4"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("unknown port 'atempts'"), std::string::npos);

  // A missing calibration file: the trial fails at LoadCalibration, naming it.
  o = Options();
  o.calibration_file = "/nonexistent/stereo.yml";
  r = RunPickPlaceTrial(0, 1, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_NE(r->record.failure_reason.find("LoadCalibration"), std::string::npos);
  EXPECT_NE(r->record.failure_reason.find("/nonexistent/stereo.yml"), std::string::npos);
}

TEST(PickPlaceTrialTest, LostCameraFramesAreRetriedOrReported) {
  // Every frame lost: the trial fails at Perceive with a sensor failure that
  // names the camera, and nothing crashes.
  PickPlaceTrialOptions o = Options();
  o.frame_drop_probability = 1.0;
  auto r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_NE(r->record.failure_reason.find("Perceive: sensor_failure"), std::string::npos)
      << r->record.failure_reason;
  EXPECT_NE(r->record.failure_reason.find("frame lost"), std::string::npos);
  // Some frames lost: Perceive retries and the task still succeeds.
  o.frame_drop_probability = 0.3;
  r = RunPickPlaceTrial(0, 7, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
}

}  // namespace
}  // namespace autograsp::eval
