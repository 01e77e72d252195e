#pragma once
/// Control primitives the actions are made of: plan a Cartesian path into
/// joint space, track a joint trajectory with the joint controller while the
/// gripper holds its command, and hold still until a condition. Each ends on
/// its end conditions: target reached (tracking error within tolerance),
/// timeout, or a watchdog failure (e.g. the object slipped).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"

namespace autograsp::planning {
class CartesianPath;
class JointTrajectory;
}  // namespace autograsp::planning

namespace autograsp::task {

class TaskContext;

/// Speed limits of planned tool motions.
struct MotionLimits {
  double max_speed_mps = 0.25;           ///< peak linear speed of G, m/s
  double max_angular_speed_radps = 1.0;  ///< peak angular speed of G, rad/s
  double min_duration_s = 0.3;           ///< shortest segment, s
};

/// End conditions of trajectory tracking.
struct TrackingEnd {
  double tolerance_rad = 0.01;    ///< max |q - q_final| for "reached", rad
  double settle_timeout_s = 1.5;  ///< extra time after the trajectory's end, s
};

/// Called every control cycle; a non-ok Status aborts the motion with it.
using Watchdog = std::function<Status()>;

/// G's pose in B at the measured joint angles.
Pose MeasuredGripPose(TaskContext& ctx);

/// Where the arm is meant to be: the joint target the controller holds, or
/// the measured joint angles before the first motion. Motions are planned
/// from it, so that consecutive ones join without a step.
Eigen::VectorXd HeldJointTarget(TaskContext& ctx);

/// Samples `path` (poses of G in B) into joint space from the measured joint
/// angles, checking joint limits and steps before anything moves; a segment
/// too fast for the robot's joint speed limits (its package's
/// max_velocity_rad_s) is slowed down to them, and the arm's redundancy drifts
/// toward the centres of its joint ranges as the tool travels
/// (planning::SampleOptions).
Result<planning::JointTrajectory> PlanPath(TaskContext& ctx, const planning::CartesianPath& path);

/// A straight minimum-jerk line of G from its measured pose to X_BG_goal,
/// timed by `limits`, planned into joint space.
Result<planning::JointTrajectory> PlanLine(TaskContext& ctx, const std::string& name,
                                           const Pose& X_BG_goal, const MotionLimits& limits);

/// A move of the empty hand from where the controller holds it to X_BG_goal
/// over every item perception has located (planning::TransitPath: the
/// straight line when the hand clears them all, else up, across and down),
/// timed by `limits`, planned into joint space and tracked. Lifting over an
/// item is noted in ctx.diagnostics.events.
Status MoveTransit(TaskContext& ctx, const std::string& name, const Pose& X_BG_goal,
                   const MotionLimits& limits);

/// Tracks `traj` (its clock starts now). Ok when its end is reached within
/// tolerance; kTimeout naming `what`, the joint and the error otherwise.
Status ExecuteTrajectory(TaskContext& ctx, const planning::JointTrajectory& traj,
                         const std::string& what, const TrackingEnd& end = {},
                         const Watchdog& watchdog = {});

/// PlanLine, then ExecuteTrajectory: the primitive most actions are made of.
Status MoveLine(TaskContext& ctx, const std::string& name, const Pose& X_BG_goal,
                const MotionLimits& limits, const TrackingEnd& end = {},
                const Watchdog& watchdog = {});

/// One control period holding the arm at its last target (the measured joint
/// angles before the first motion): what the executor runs between ticks
/// while an action is RUNNING.
Status HoldCycle(TaskContext& ctx);

/// Holds the arm at its last target for `duration_s` of robot time (settling).
Status HoldFor(TaskContext& ctx, double duration_s, const std::string& what);

/// Holds the arm at its last target while `done` is polled every cycle:
/// it returns a Status to end the hold (ok or failure) or nullopt to go on.
/// kTimeout naming `what` after timeout_s.
Status HoldUntil(TaskContext& ctx, const std::function<std::optional<Status>()>& done,
                 double timeout_s, const std::string& what);

}  // namespace autograsp::task
