#include "autograsp/task/motion.h"

#include <cmath>
#include <vector>

#include "autograsp/common/format.h"
#include "autograsp/control/gripper_controller.h"
#include "autograsp/control/joint_controller.h"
#include "autograsp/planning/cartesian_path.h"
#include "autograsp/planning/joint_space_sampling.h"
#include "autograsp/planning/joint_trajectory.h"
#include "autograsp/planning/transit_path.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {
namespace {

/// One control cycle: track `target`, command the gripper, advance the robot.
Status ControlCycle(TaskContext& ctx, const control::JointTarget& target) {
  const robot::ArmState state = ctx.robot().ReadArmState();
  Result<control::JointCommand> cmd = ctx.controller().Compute(state, target);
  if (!cmd.ok()) return cmd.status();
  ctx.robot().CommandArmTorques(cmd->tau_Nm);
  ctx.robot().CommandGripperForce(ctx.gripper().Update(ctx.robot().ReadGripperState()));
  if (ctx.settings().keep_diagnostics && ctx.cycles % 20 == 0) {
    ctx.diagnostics.executed_path_B.push_back(ctx.arm().ForwardKinematics(state.q).translation());
  }
  ++ctx.cycles;
  return ctx.robot().Advance();
}

}  // namespace

Pose MeasuredGripPose(TaskContext& ctx) {
  return ctx.arm().ForwardKinematics(ctx.robot().ReadArmState().q);
}

Eigen::VectorXd HeldJointTarget(TaskContext& ctx) {
  return ctx.q_target.size() ? ctx.q_target : Eigen::VectorXd(ctx.robot().ReadArmState().q);
}

Result<planning::JointTrajectory> PlanPath(TaskContext& ctx, const planning::CartesianPath& path) {
  const Eigen::VectorXd q_start = HeldJointTarget(ctx);
  planning::SampleOptions options;
  // The robot's own joint speed limits, when its package gives them.
  options.max_joint_velocities_radps =
      ctx.robot_package().description.manipulator_chain().max_velocity_rad_s;
  Result<planning::JointTrajectory> traj =
      planning::SampleIntoJointSpace(path, ctx.arm(), q_start, options);
  if (traj.ok() && ctx.settings().keep_diagnostics) {
    for (double t = 0; t <= path.duration_s(); t += 0.05) {
      ctx.diagnostics.planned_path_B.push_back(path.PoseAt(t).translation());
    }
  }
  return traj;
}

Result<planning::JointTrajectory> PlanLine(TaskContext& ctx, const std::string& name,
                                           const Pose& X_BG_goal, const MotionLimits& limits) {
  if (!IsFinite(X_BG_goal)) return InvalidInput(name + ": goal pose is not finite");
  const Eigen::VectorXd q_start = HeldJointTarget(ctx);
  const Pose X_BG_start = ctx.arm().ForwardKinematics(q_start);
  const double duration =
      planning::MinJerkDuration(X_BG_start, X_BG_goal, limits.max_speed_mps,
                                limits.max_angular_speed_radps, limits.min_duration_s);
  planning::CartesianPath path(X_BG_start);
  AG_RETURN_IF_ERROR(path.AppendLine(name, X_BG_goal, duration));
  return PlanPath(ctx, path);
}

Status MoveTransit(TaskContext& ctx, const std::string& name, const Pose& X_BG_goal,
                   const MotionLimits& limits) {
  if (!IsFinite(X_BG_goal)) return InvalidInput(name + ": goal pose is not finite");
  const Eigen::VectorXd q_start = HeldJointTarget(ctx);
  std::vector<planning::TransitObstacle> obstacles;
  for (const auto& [item_name, item] : ctx.world.items) {
    obstacles.push_back(
        {item_name, item.p_B, item.spec.size_m.head<2>().norm() / 2, item.spec.height_m()});
  }
  planning::TransitOptions options;
  options.max_speed_mps = limits.max_speed_mps;
  options.max_angular_speed_radps = limits.max_angular_speed_radps;
  options.min_duration_s = limits.min_duration_s;
  Result<planning::TransitPlan> plan = planning::TransitPath(
      name, ctx.arm().ForwardKinematics(q_start), X_BG_goal, obstacles, options);
  if (!plan.ok()) return plan.status();
  if (!plan->avoided.empty()) {
    std::string names;
    for (const std::string& n : plan->avoided) names += (names.empty() ? "" : ", ") + n;
    ctx.diagnostics.events.push_back(name + ": over " + names + " at G height " +
                                     FormatFixed(plan->via_height_m, 3) + " m (base frame)");
  }
  Result<planning::JointTrajectory> traj = PlanPath(ctx, plan->path);
  if (!traj.ok()) return traj.status();
  return ExecuteTrajectory(ctx, *traj, name);
}

Status ExecuteTrajectory(TaskContext& ctx, const planning::JointTrajectory& traj,
                         const std::string& what, const TrackingEnd& end,
                         const Watchdog& watchdog) {
  const double t0 = ctx.robot().time_s();
  const Eigen::VectorXd q_final = traj.positions().back();
  ctx.q_target = q_final;
  while (true) {
    const double t = ctx.robot().time_s() - t0 + traj.start_time_s();
    const planning::JointState s = traj.Sample(std::min(t, traj.end_time_s()));
    control::JointTarget target{s.q, s.qd, s.qdd};
    if (t >= traj.end_time_s()) target = control::JointTarget{q_final, {}, {}};
    AG_RETURN_IF_ERROR(ControlCycle(ctx, target));
    if (watchdog) AG_RETURN_IF_ERROR(watchdog());
    if (t >= traj.end_time_s()) {
      const Eigen::VectorXd err = (ctx.robot().ReadArmState().q - q_final).cwiseAbs();
      int joint = 0;
      const double max_err = err.maxCoeff(&joint);
      if (max_err <= end.tolerance_rad) return Status::Ok();
      if (t >= traj.end_time_s() + end.settle_timeout_s) {
        return Timeout(what + ": target not reached " + std::to_string(end.settle_timeout_s) +
                       " s after the trajectory ended (joint " + ctx.arm().joint_names()[joint] +
                       " off by " + std::to_string(max_err) + " rad)");
      }
    }
  }
}

Status MoveLine(TaskContext& ctx, const std::string& name, const Pose& X_BG_goal,
                const MotionLimits& limits, const TrackingEnd& end, const Watchdog& watchdog) {
  Result<planning::JointTrajectory> traj = PlanLine(ctx, name, X_BG_goal, limits);
  if (!traj.ok()) return traj.status();
  return ExecuteTrajectory(ctx, *traj, name, end, watchdog);
}

Status HoldFor(TaskContext& ctx, double duration_s, const std::string& what) {
  const double t_end = ctx.robot().time_s() + duration_s;
  return HoldUntil(
      ctx,
      [&]() -> std::optional<Status> {
        if (ctx.robot().time_s() >= t_end) return Status::Ok();
        return std::nullopt;
      },
      duration_s + 1.0, what);
}

Status HoldCycle(TaskContext& ctx) {
  if (ctx.q_target.size() == 0) ctx.q_target = ctx.robot().ReadArmState().q;
  return ControlCycle(ctx, control::JointTarget{ctx.q_target, {}, {}});
}

Status HoldUntil(TaskContext& ctx, const std::function<std::optional<Status>()>& done,
                 double timeout_s, const std::string& what) {
  if (ctx.q_target.size() == 0) ctx.q_target = ctx.robot().ReadArmState().q;
  const control::JointTarget target{ctx.q_target, {}, {}};
  const double t_end = ctx.robot().time_s() + timeout_s;
  while (true) {
    if (std::optional<Status> s = done()) return *s;
    if (ctx.robot().time_s() >= t_end) {
      return Timeout(what + ": no end condition within " + std::to_string(timeout_s) + " s");
    }
    AG_RETURN_IF_ERROR(ControlCycle(ctx, target));
  }
}

}  // namespace autograsp::task
