#include "autograsp/task/planned_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/collision/robot_collision_model.h"
#include "autograsp/common/format.h"
#include "autograsp/common/timer.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/planning/rrt_connect.h"
#include "autograsp/planning/waypoint_trajectory.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/ik_redundancy.h"
#include "autograsp/robot/inverse_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/task/motion.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {
namespace {

bool FiniteNonNegative(double v) { return std::isfinite(v) && v >= 0; }
bool FinitePositive(double v) { return std::isfinite(v) && v > 0; }

/// The obstacles the robot believes in: the table slab and every perceived
/// item not left out.
Result<std::vector<collision::Obstacle>> PerceivedObstacles(
    const TaskContext& ctx, const std::vector<std::string>& leave_out,
    const PlannedMotionOptions& o) {
  if (!ctx.world.X_BT) return Failed("no table frame (LoadCalibration must run first)");
  std::vector<collision::Obstacle> out;
  // The slab: its top face is the table plane, centred under B's origin.
  const Pose& X_BT = *ctx.world.X_BT;
  Vec3 p_T_under_B = X_BT.inverse() * Vec3::Zero();
  p_T_under_B.z() = -o.table_thickness_m / 2;
  Pose X_B_slab = X_BT * Translation(p_T_under_B);
  out.push_back(collision::MakeBox(
      "table", X_B_slab,
      Vec3(2 * o.table_half_extent_m, 2 * o.table_half_extent_m, o.table_thickness_m)));
  for (const auto& [name, item] : ctx.world.items) {
    if (std::find(leave_out.begin(), leave_out.end(), name) != leave_out.end()) continue;
    // Upright in the table frame, from the table plane to the box's top plus
    // the margin; the radius of the box's footprint diagonal (any yaw).
    const double radius = item.spec.size_m.head<2>().norm() / 2 + o.obstacle_margin_m;
    const double top = item.p_T.z() + item.spec.height_m() / 2 + o.obstacle_margin_m;
    const Vec3 p_T(item.p_T.x(), item.p_T.y(), top / 2);
    out.push_back(collision::MakeCylinder(name, X_BT * Translation(p_T), top, radius));
  }
  for (const collision::Obstacle& ob : out) {
    if (Status s = ob.Check(); !s.ok()) {
      return InvalidInput("obstacle '" + ob.name + "' from perception: " + s.message());
    }
  }
  return out;
}

}  // namespace

Result<planning::TimingLimits> PlannedMotionLimits(const TaskContext& ctx,
                                                   const PlannedMotionOptions& o) {
  const robot::ChainDescription& chain = ctx.robot_package().description.manipulator_chain();
  planning::TimingLimits limits;
  limits.max_velocity = o.velocity_scale * chain.max_velocity_rad_s;
  limits.max_acceleration = o.acceleration_scale * chain.max_acceleration_rad_s2;
  if (Status s = limits.Check(ctx.arm().num_joints()); !s.ok()) {
    return InvalidInput("the robot package " + ctx.settings().robot_package +
                        " gives no usable joint limits for timing (robot.json chain fields "
                        "max_velocity_rad_s and max_acceleration_rad_s2): " +
                        s.message());
  }
  return limits;
}

Status PlannedMotionOptions::Check() const {
  const char* bad = nullptr;
  if (!FiniteNonNegative(robot_padding_m))
    bad = "robot_padding_m must be finite and >= 0 m";
  else if (!FiniteNonNegative(obstacle_margin_m))
    bad = "obstacle_margin_m must be finite and >= 0 m";
  else if (!FiniteNonNegative(held_item_margin_m))
    bad = "held_item_margin_m must be finite and >= 0 m";
  else if (!FinitePositive(table_thickness_m))
    bad = "table_thickness_m must be finite and > 0 m";
  else if (!FinitePositive(table_half_extent_m))
    bad = "table_half_extent_m must be finite and > 0 m";
  else if (!(velocity_scale > 0 && velocity_scale <= 1))
    bad = "velocity_scale must be in (0, 1]";
  else if (!(acceleration_scale > 0 && acceleration_scale <= 1))
    bad = "acceleration_scale must be in (0, 1]";
  else if (!FinitePositive(time_budget_s))
    bad = "time_budget_s must be finite and > 0 s";
  else if (redundancy_samples < 2)
    bad = "redundancy_samples must be >= 2";
  else if (margin_scales.empty())
    bad = "margin_scales must not be empty";
  else if (!FinitePositive(sample_period_s))
    bad = "sample_period_s must be finite and > 0 s";
  for (double scale : margin_scales) {
    if (!(scale >= 0 && scale <= 1)) bad = "every margin_scales entry must be in [0, 1]";
  }
  if (bad) return InvalidInput(std::string("PlannedMotionOptions: ") + bad);
  return Status::Ok();
}

namespace {

/// One attempt of PlanCollisionFreeMotion at the margins of `o`.
Result<PlannedMotion> PlanAtMargins(TaskContext& ctx, const std::string& name,
                                    const Pose& X_BG_goal,
                                    const std::vector<std::string>& leave_out, const HeldBox* held,
                                    const PlannedMotionOptions& o,
                                    const planning::TimingLimits& limits) {
  collision::CollisionModelOptions model_options;
  // Never below half the segment resolution: a segment clear at its checked
  // states is then clear between them (docs/planning.md).
  model_options.padding_m =
      std::max(o.robot_padding_m, 0.5 * planning::ArmCheckOptions().max_step_m);
  Result<collision::RobotCollisionModel> model =
      collision::ManipulatorCollisionModel(ctx.robot_package(), model_options);
  if (!model.ok()) return model.status();
  if (held) {
    collision::Shape box;
    box.kind = collision::ShapeKind::kBox;
    box.box_size_m = held->size_m + Vec3::Constant(2 * o.held_item_margin_m);
    model = model->Attach(held->name, box, held->X_GO);
    if (!model.ok()) return InvalidInput(name + ": held item: " + model.status().message());
  }
  Result<std::vector<collision::Obstacle>> obstacles = PerceivedObstacles(ctx, leave_out, o);
  if (!obstacles.ok()) return obstacles.status();
  Result<collision::CollisionChecker> checker =
      collision::CollisionChecker::Create(*model, std::move(obstacles).value());
  if (!checker.ok()) return checker.status();
  Result<planning::ArmConfigurationChecker> configs =
      planning::ArmConfigurationChecker::Create(*checker);
  if (!configs.ok()) return configs.status();

  const Eigen::VectorXd q_start = HeldJointTarget(ctx);
  if (!configs->StateValid(q_start)) {
    return Failed(name + ": the start configuration is not clear under the planning model (" +
                  configs->DescribeInvalid(q_start) + ")");
  }
  // The goal: a 7-DOF arm's redundancy resolved by sampling its third joint
  // (robot/ik_redundancy.h; the clearance under the planning model scored,
  // configurations in collision rejected); a shorter chain's IK from the start.
  Eigen::VectorXd q_goal;
  std::string goal_note;
  const robot::ClearanceFn clearance = [&](const Eigen::VectorXd& q) {
    return configs->StateValid(q) ? checker->Clearance(q) : -1.0;
  };
  if (ctx.arm().num_joints() >= 7) {
    robot::RedundancyOptions ro;
    ro.samples = o.redundancy_samples;
    ro.ik.seed = o.seed;
    Result<robot::RedundantIkSolution> goal =
        robot::SolveIkRedundant(ctx.arm(), X_BG_goal, q_start, ro, clearance);
    if (!goal.ok()) {
      return NoSolution(name + ": no configuration reaches the goal clear of collision (" +
                        goal.status().message() + ")");
    }
    q_goal = goal->solution.q;
    goal_note = "redundancy resolution (" + std::to_string(goal->solved) + " of " +
                std::to_string(ro.samples) + " samples solved, " + std::to_string(goal->rejected) +
                " in collision; clearance " + FormatFixed(goal->best().clearance_m * 1000, 0) +
                " mm)";
  } else {
    robot::IkOptions ik;
    ik.seed = o.seed;
    Result<robot::IkSolution> sol = robot::SolveIk(ctx.arm(), X_BG_goal, q_start, ik);
    if (!sol.ok()) return NoSolution(name + ": " + sol.status().message());
    if (!(clearance(sol->q) >= 0)) {
      return NoSolution(name + ": no configuration reaches the goal clear of collision (IK: " +
                        configs->DescribeInvalid(sol->q) + ")");
    }
    q_goal = sol->q;
    goal_note = "IK from the start";
  }
  planning::RrtConnectOptions rrt;
  rrt.time_budget_s = o.time_budget_s;
  rrt.seed = o.seed;
  Result<planning::JointPlan> plan = planning::PlanRrtConnect(*configs, q_start, q_goal, rrt);
  if (!plan.ok()) {
    return Status(plan.status().code(), name + ": " + plan.status().message());
  }
  Result<planning::WaypointTrajectory> timed =
      planning::WaypointTrajectory::Create(plan->waypoints, limits);
  if (!timed.ok()) return timed.status();
  std::vector<double> times;
  std::vector<Eigen::VectorXd> q, qd;
  const int n = std::max(1, static_cast<int>(std::ceil(timed->duration_s() / o.sample_period_s)));
  for (int i = 0; i <= n; ++i) {
    const double t = timed->duration_s() * i / n;
    const planning::JointState s = timed->Sample(t);
    times.push_back(t);
    q.push_back(s.q);
    qd.push_back(s.qd);
  }
  Result<planning::JointTrajectory> traj = planning::JointTrajectory::Create(
      std::move(times), std::move(q), std::move(qd), {{name, 0.0, timed->duration_s()}});
  if (!traj.ok()) return traj.status();
  PlannedMotion out{std::move(traj).value(), 0, 0, 0, ""};
  out.waypoints = static_cast<int>(plan->waypoints.size());
  out.length_rad = plan->length_rad;
  out.summary = name + ": " + std::to_string(out.waypoints) + " waypoints, " +
                FormatFixed(out.length_rad, 2) + " rad, " + FormatFixed(timed->duration_s(), 2) +
                " s at " + FormatFixed(100 * o.velocity_scale, 0) +
                " % of the joint speed limits; goal by " + goal_note + "; among " +
                std::to_string(checker->obstacles().size()) + " obstacles";
  return out;
}

}  // namespace

Result<PlannedMotion> PlanCollisionFreeMotion(TaskContext& ctx, const std::string& name,
                                              const Pose& X_BG_goal,
                                              const std::vector<std::string>& leave_out,
                                              const HeldBox* held, const PlannedMotionOptions& o) {
  if (Status s = o.Check(); !s.ok()) return InvalidInput(name + ": " + s.message());
  if (!IsFinite(X_BG_goal)) return InvalidInput(name + ": goal pose is not finite");
  const WallTimer timer;
  Result<planning::TimingLimits> timing = PlannedMotionLimits(ctx, o);
  if (!timing.ok()) return InvalidInput(name + ": " + timing.status().message());
  const planning::TimingLimits& limits = *timing;
  // The margins in full, then scaled down: an arm that lifted an item beside
  // a block can start inside the full margins (the true block is farther).
  std::string tried;
  Status last;
  for (double scale : o.margin_scales) {
    PlannedMotionOptions at = o;
    at.robot_padding_m *= scale;
    at.obstacle_margin_m *= scale;
    at.held_item_margin_m *= scale;
    Result<PlannedMotion> r = PlanAtMargins(ctx, name, X_BG_goal, leave_out, held, at, limits);
    if (r.ok()) {
      r->plan_ms = timer.ElapsedMs();
      r->summary += "; margins x" + FormatFixed(scale, 2) + tried + "; planned in " +
                    FormatFixed(r->plan_ms, 1) + " ms";
      return r;
    }
    if (r.status().code() == StatusCode::kInvalidInput) return r.status();
    last = r.status();
    tried += " (at x" + FormatFixed(scale, 2) + ": " + r.status().message() + ")";
  }
  return Status(last.code(), name + ": no plan at any margin scale:" + tried);
}

}  // namespace autograsp::task
