#include "autograsp/eval/reach_plan_suite.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "autograsp/common/rng.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/plot_internal.h"
#include "autograsp/planning/arm5_ik.h"
#include "autograsp/planning/arm_path_follow.h"
#include "autograsp/planning/bezier_path.h"
#include "autograsp/planning/grasp_rules.h"
#include "autograsp/planning/shoulder_poses.h"

namespace autograsp::eval {
namespace {

using planning::ReachCostPreset;

constexpr ReachCostPreset kSets[4] = {
    ReachCostPreset::kSet1Homogeneous, ReachCostPreset::kSet2Distance,
    ReachCostPreset::kSet3GreedyHomogeneous, ReachCostPreset::kSet4GreedyDistance};

/// One plan of one set: its result and its thread CPU time.
struct SetPlan {
  planning::ReachPlan plan;
  Status status;
  double cpu_ms = 0;
};

/// Top view (S x right, y up) of the evaluated cells and the path of each
/// set, as the paper's Fig. 10/11 draw them.
Status WriteFigure(const std::string& path, const planning::ReachGrid& g,
                   const std::vector<SetPlan>& plans,
                   const std::vector<planning::ReachObstacle>& obstacles) {
  const int px = std::max(4, 320 / std::max(g.nx, g.ny));
  const int w = g.nx * px, h = g.ny * px, margin = 20, top = 60;
  cv::Mat img(top + h + 40, margin + 4 * (w + margin), CV_8UC3, cv::Scalar(255, 255, 255));
  internal::PutLabel(&img,
                     "A* cells evaluated (grey free, orange collides, light unreachable) and the "
                     "path (red), S from above; Table I sets 1-4",
                     cv::Point(margin, 22), 0.5);
  auto to_px = [&](const Vec3& p_S, int x0) {
    const Vec3 u = (p_S - g.origin_S) / g.cell_m;
    return cv::Point(x0 + static_cast<int>(u.x() * px), top + h - static_cast<int>(u.y() * px));
  };
  for (int s = 0; s < 4; ++s) {
    const int x0 = margin + s * (w + margin);
    cv::rectangle(img, cv::Rect(x0, top, w, h), cv::Scalar(0, 0, 0), 1);
    const planning::ReachPlan& p = plans[s].plan;
    for (const planning::EvaluatedCell& e : p.evaluated) {
      const int i = e.cell % g.nx, j = (e.cell / g.nx) % g.ny, k = e.cell / (g.nx * g.ny);
      const cv::Point c = to_px(g.Centre_S(i, j, k), x0);
      const cv::Scalar colour =
          e.verdict == planning::CellVerdict::kFree       ? cv::Scalar(150, 150, 150)
          : e.verdict == planning::CellVerdict::kCollides ? cv::Scalar(0, 140, 255)
                                                          : cv::Scalar(225, 225, 225);
      cv::circle(img, c, std::max(1, px / 4), colour, cv::FILLED);
    }
    for (const planning::ReachObstacle& o : obstacles)
      cv::circle(img, to_px(o.p0_S, x0), static_cast<int>(o.radius_m / g.cell_m * px),
                 cv::Scalar(0, 100, 200), 2);
    for (size_t k = 1; k < p.waypoints.size(); ++k)
      cv::line(img, to_px(p.waypoints[k - 1].p_S, x0), to_px(p.waypoints[k].p_S, x0),
               cv::Scalar(30, 30, 220), 2, cv::LINE_AA);
    char label[160];
    std::snprintf(label, sizeof label, "set %d: %d expanded, %d evaluated, %.2f m", s + 1,
                  p.nodes_expanded, p.nodes_evaluated, p.path_length_m);
    internal::PutLabel(&img, label, cv::Point(x0, top + h + 22), 0.4);
  }
  return internal::WritePng(path, img);
}

}  // namespace

ReachPlanEvalOptions::ReachPlanEvalOptions() {
  // Two fingers opened around the mug: beside the lower arm's axis, clear of
  // the mug's radius.
  fingers.count = 2;
  fingers.length_m = 0.06;
  fingers.radius_m = 0.008;
  fingers.spread_m = mug_radius_m + fingers.radius_m + 0.005;
}

Status ReachPlanEvalOptions::Check() const {
  std::ostringstream e;
  if (grasps < 1)
    e << "grasps must be >= 1";
  else if (!(x_min_m < x_max_m) || !(y_min_m < y_max_m))
    e << "the mug region is empty";
  else if (!std::isfinite(table_top_z_m))
    e << "table_top_z_m must be finite";
  else if (!(mug_radius_m > 0) || !(mug_height_m > 0))
    e << "the mug's size must be > 0";
  else if (!(obstacle_radius_m > 0) || !(obstacle_height_m > 0))
    e << "the obstacle's size must be > 0";
  if (e.str().empty()) return Status::Ok();
  return InvalidInput("reach-plan options: " + e.str());
}

Result<SuiteReport> RunReachPlanEval(const robot::RobotPackage& package,
                                     const planning::ReachabilityMap& map,
                                     const ReachPlanEvalOptions& options,
                                     const std::function<void(int, int)>& progress) {
  if (Status s = options.Check(); !s.ok()) return s;
  const robot::RobotDescription& d = package.description;
  auto arm = robot::ChainKinematics(package, map.chain);
  if (!arm.ok()) return arm.status();
  if (Status s = planning::CheckReachabilityMapFor(map, *arm, "the reachability map"); !s.ok())
    return s;
  const Eigen::VectorXd& home_q = d.chain(map.chain).home_q;
  auto poses = planning::ShoulderPoses(package, map);
  if (!poses.ok()) return poses.status();
  const std::vector<planning::GraspRule> rules =
      planning::MugGraspRules(options.mug_radius_m, options.mug_height_m);

  auto ik = planning::Arm5Ik::ForMap(*arm, map);
  if (!ik.ok()) return ik.status();
  // The hand at home, in S (the same at every shoulder pose: S moves with the torso).
  const planning::Arm5HandState home = ik->Forward(home_q);
  const Vec3 hand_S = home.p_S, hand_d_S = home.d_S;
  // The robot starts standing (the pose named "stand", else the first).
  const planning::ShoulderPose* start_pose = &poses->front();
  for (const auto& p : *poses)
    if (p.name == "stand") start_pose = &p;
  const Vec3 hand_B = start_pose->X_B_S * hand_S;

  SuiteReport report;
  report.suite = "reach-plan";
  report.seed = options.seed;
  for (int s = 1; s <= 4; ++s) {
    const std::string k = std::to_string(s);
    report.metric_units["path_length_set" + k + "_m"] = "m";
    report.metric_units["obstacle_path_length_set" + k + "_m"] = "m";
    report.metric_units["nodes_expanded_set" + k] = "nodes";
    report.metric_units["nodes_evaluated_set" + k] = "nodes";
    report.metric_units["obstacle_nodes_expanded_set" + k] = "nodes";
    report.metric_units["obstacle_solved_set" + k] = "1";
  }
  report.metric_units["grasp_quality"] = "1-3";
  report.metric_units["mug_draws"] = "draws";
  report.metric_units["grasp_attempts"] = "matches";
  report.metric_units["followed_set1"] = "1";
  report.metric_units["follow_direction_error_deg_set1"] = "deg";
  report.metric_units["mug_x_m"] = "m";
  report.metric_units["mug_y_m"] = "m";
  report.metric_units["grasp_rule"] = "index";
  report.metric_units["shoulder_pose"] = "index";
  report.metric_units["nodes_expanded_dijkstra"] = "nodes";
  planning::ReachAStar planner;
  bool figure_written = options.figure_dir.empty();
  for (int i = 0; i < options.grasps; ++i) {
    const WallTimer wall;
    TrialRecord t;
    t.trial = i;
    t.seed = options.seed * 1000003ULL + static_cast<uint64_t>(i);
    Rng rng(t.seed);
    Pose X_B_O = Pose::Identity();
    // Within reach of some shoulder pose (a grasp rule matches the map) and
    // not where the hand is (the mug's axis within the hand's reach of the
    // palm at home, the palm level with the mug): redrawn until both hold.
    Result<std::vector<planning::GraspMatch>> ranked = NoSolution("not drawn");
    int draws = 0;
    while (draws < 1000) {
      ++draws;
      X_B_O.translation() =
          Vec3(rng.Uniform(options.x_min_m, options.x_max_m),
               rng.Uniform(options.y_min_m, options.y_max_m), options.table_top_z_m);
      X_B_O.linear() =
          Eigen::AngleAxisd(rng.Uniform(-M_PI, M_PI), Vec3::UnitZ()).toRotationMatrix();
      const Vec3 off = hand_B - X_B_O.translation();
      const bool level = off.z() > -0.03 && off.z() < options.mug_height_m + 0.03;
      const double clear = options.mug_radius_m + options.fingers.length_m +
                           options.fingers.spread_m + options.fingers.radius_m;
      if (level && off.head<2>().norm() <= clear) continue;
      ranked = planning::RankGraspRules(map, *poses, rules, X_B_O);
      if (ranked.ok()) break;
    }
    t.metrics["mug_draws"] = {static_cast<double>(draws)};
    // The grasp: the best match whose plan (set 1, the mug as the obstacle)
    // exists, trying up to max_grasp_attempts of them in rank order.
    const planning::GraspMatch* match = nullptr;
    if (ranked.ok()) {
      planning::ReachAStarOptions o = planning::ReachAStarOptions::Preset(kSets[0]);
      o.fingers = options.fingers;
      o.direction_reference = options.direction_reference;
      int attempts = 0;
      for (const planning::GraspMatch& m : *ranked) {
        if (attempts == options.max_grasp_attempts) break;
        ++attempts;
        const Pose X_S_O = (*poses)[m.pose].X_B_S.inverse() * X_B_O;
        planning::ReachQuery q{hand_S, hand_d_S, m.p_S, m.d_S};
        planning::ReachPlan plan;
        if (planner
                .Plan(map.grid, q,
                      {planning::VerticalCylinder("mug", X_S_O.translation(), options.mug_height_m,
                                                  options.mug_radius_m)},
                      o, &plan)
                .ok()) {
          match = &m;
          break;
        }
      }
      t.metrics["grasp_attempts"] = {static_cast<double>(attempts)};
      if (!match) match = &ranked->front();  // reported as the best's plan failure below
    }
    if (!ranked.ok()) {
      t.failure_reason = "grasp: " + ranked.status().message();
    } else {
      t.metrics["grasp_quality"] = {static_cast<double>(match->quality)};
      t.metrics["mug_x_m"] = {X_B_O.translation().x()};
      t.metrics["mug_y_m"] = {X_B_O.translation().y()};
      t.metrics["grasp_rule"] = {static_cast<double>(match->rule)};
      t.metrics["shoulder_pose"] = {static_cast<double>(match->pose)};
      const Pose X_S_O = (*poses)[match->pose].X_B_S.inverse() * X_B_O;
      std::vector<planning::ReachObstacle> obstacles = {planning::VerticalCylinder(
          "mug", X_S_O.translation(), options.mug_height_m, options.mug_radius_m)};
      planning::ReachQuery query;
      query.p_hand_S = hand_S;
      query.d_hand_S = hand_d_S;
      query.p_grasp_S = match->p_S;
      query.d_grasp_S = match->d_S;
      // The extra obstacle halfway between the hand and the grasp, on the table.
      Vec3 mid = 0.5 * (hand_S + match->p_S);
      mid.z() = X_S_O.translation().z();
      std::vector<planning::ReachObstacle> with_extra = obstacles;
      with_extra.push_back(planning::VerticalCylinder("extra", mid, options.obstacle_height_m,
                                                      options.obstacle_radius_m));
      std::vector<SetPlan> plans(4);
      bool all_ok = true;
      for (int s = 0; s < 4; ++s) {
        const std::string k = std::to_string(s + 1);
        planning::ReachAStarOptions o = planning::ReachAStarOptions::Preset(kSets[s]);
        o.fingers = options.fingers;
        o.direction_reference = options.direction_reference;
        for (int variant = 0; variant < 2; ++variant) {
          SetPlan sp;
          const ThreadCpuTimer cpu;
          sp.status = planner.Plan(map.grid, query, variant ? with_extra : obstacles, o, &sp.plan);
          sp.cpu_ms = cpu.ElapsedMs();
          if (variant == 0) {
            if (!sp.status.ok()) {
              all_ok = false;
              if (t.failure_reason.empty())
                t.failure_reason =
                    "plan: set " + k + ": " + planning::ReachFailureName(sp.plan.failure);
              continue;
            }
            t.timings_ms["plan_set" + k] = {sp.cpu_ms};
            t.metrics["nodes_expanded_set" + k] = {static_cast<double>(sp.plan.nodes_expanded)};
            t.metrics["nodes_evaluated_set" + k] = {static_cast<double>(sp.plan.nodes_evaluated)};
            t.metrics["path_length_set" + k + "_m"] = {sp.plan.path_length_m};
            plans[s] = std::move(sp);
          } else {
            t.metrics["obstacle_solved_set" + k] = {sp.status.ok() ? 1.0 : 0.0};
            if (sp.status.ok()) {
              t.timings_ms["plan_obstacle_set" + k] = {sp.cpu_ms};
              t.metrics["obstacle_nodes_expanded_set" + k] = {
                  static_cast<double>(sp.plan.nodes_expanded)};
              t.metrics["obstacle_path_length_set" + k + "_m"] = {sp.plan.path_length_m};
            }
          }
        }
      }
      // Can the arm follow set 1's path? Its smoothed path from the hand's
      // exact position to the grasp's (the plan's ends are cell centres),
      // followed by the arm's IK from home (arm_path_follow.h).
      if (plans[0].status.ok() && plans[0].plan.waypoints.size() >= 2) {
        std::vector<Vec3> positions, directions;
        for (const planning::ReachWaypoint& w : plans[0].plan.waypoints) {
          positions.push_back(w.p_S);
          directions.push_back(w.d_S);
        }
        positions.front() = hand_S;
        directions.front() = hand_d_S;
        positions.back() = match->p_S;
        directions.back() = match->d_S;
        auto path = planning::BezierPath::Create(positions, directions);
        bool followed = false;
        if (path.ok()) {
          auto traj = planning::FollowArmPath(*ik, *path, home_q);
          followed = traj.ok();
          if (followed)
            t.metrics["follow_direction_error_deg_set1"] = {traj->max_direction_error_rad * 180 /
                                                            M_PI};
        }
        t.metrics["followed_set1"] = {followed ? 1.0 : 0.0};
      }
      // The in-run baseline: Dijkstra (set 1's costs, no heuristic) on the
      // same query, so that a timing can be given as a ratio on any host.
      {
        planning::ReachAStarOptions o = planning::ReachAStarOptions::Preset(kSets[0]);
        o.f_h0 = o.f_h1 = 0;
        o.fingers = options.fingers;
        o.direction_reference = options.direction_reference;
        planning::ReachPlan plan;
        const ThreadCpuTimer cpu;
        const Status st = planner.Plan(map.grid, query, obstacles, o, &plan);
        const double ms = cpu.ElapsedMs();
        if (st.ok()) {
          t.timings_ms["plan_dijkstra"] = {ms};
          t.metrics["nodes_expanded_dijkstra"] = {static_cast<double>(plan.nodes_expanded)};
        }
      }
      t.success = all_ok;
      if (all_ok && !figure_written) {
        if (Status st =
                WriteFigure(options.figure_dir + "/reach_plan.png", map.grid, plans, obstacles);
            !st.ok())
          return st;
        figure_written = true;
      }
    }
    t.wall_time_s = wall.ElapsedMs() / 1000;
    report.trials.push_back(std::move(t));
    if (progress) progress(i + 1, options.grasps);
  }
  return report;
}

}  // namespace autograsp::eval
