#pragma once
/// Collision-free joint motions planned from what the robot believes: its
/// own sphere model (collision::ManipulatorCollisionModel, padded), the
/// obstacles perception located (ctx.world: each item but those left out as
/// an upright cylinder around its box, whose yaw may be unknown, and the
/// table as a slab under the calibrated table plane), a held item carried
/// with the hand (RobotCollisionModel::Attach), a collision-free goal (the
/// arm's redundancy resolved by sampling, scored by seed distance, joint-limit
/// distance, manipulability and clearance: robot/ik_redundancy.h),
/// RRT-Connect between (planning::PlanRrtConnect) and the quintic waypoint
/// timing under the package's joint velocity and acceleration limits
/// (planning::WaypointTrajectory). Nothing here reads the simulator.
#include <cstdint>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/joint_trajectory.h"
#include "autograsp/planning/waypoint_trajectory.h"

namespace autograsp::task {

class TaskContext;

/// Options of PlanCollisionFreeMotion; units as named.
struct PlannedMotionOptions {
  /// Added to every robot sphere's radius, m, >= 0: room for the tracking
  /// error and the robot instance's errors.
  double robot_padding_m = 0.01;
  /// Added to every perceived obstacle's radius and height, m, >= 0: room for
  /// the perception error (about 1 mm, docs/pick_place.md) and a knock.
  double obstacle_margin_m = 0.01;
  /// Added to every side of a held item's box, m, >= 0.
  double held_item_margin_m = 0.01;
  /// The three margins above are tried scaled by each of these in turn, until
  /// one gives a plan; each in [0, 1], the robot's padding never below half
  /// the segment resolution. An arm that lifted an item next to a block can
  /// start inside the full margins, which the true block is beyond.
  std::vector<double> margin_scales{1.0, 0.5, 0.0};
  /// Thickness of the table slab below the table plane, m, > 0; it extends
  /// table_half_extent_m around the point of the plane under B's origin.
  double table_thickness_m = 0.05;
  double table_half_extent_m = 1.5;  ///< m, > 0
  /// Fractions of the package's joint velocity and acceleration limits the
  /// timing uses, (0, 1].
  double velocity_scale = 0.5;
  double acceleration_scale = 0.5;
  double time_budget_s = 1.0;  ///< RRT-Connect's search budget (wall clock), s, > 0
  /// Values of a 7-DOF arm's redundant joint tried for the goal, >= 2
  /// (robot/ik_redundancy.h; paper 003: 200).
  int redundancy_samples = 200;
  uint64_t seed = 1;               ///< the planner's and IK restarts' seed
  double sample_period_s = 0.005;  ///< spacing of the executed trajectory's samples, s, > 0
  Status Check() const;
};

/// A box held in the hand: its full extents and its frame O in the tool frame G.
struct HeldBox {
  std::string name;
  Vec3 size_m = Vec3::Zero();
  Pose X_GO = Pose::Identity();
};

/// What PlanCollisionFreeMotion planned.
struct PlannedMotion {
  planning::JointTrajectory trajectory;  ///< sampled from the timed path, its clock from 0
  int waypoints = 0;                     ///< of the shortcut path
  double length_rad = 0;                 ///< joint-space length of the path, rad
  double plan_ms = 0;                    ///< IK, search and shortcutting, wall ms
  std::string summary;                   ///< one line for diagnostics.events
};

/// The package's joint limits scaled for timing by `options`; kInvalidInput
/// naming the robot.json fields when it gives none (or the wrong number).
Result<planning::TimingLimits> PlannedMotionLimits(const TaskContext& ctx,
                                                   const PlannedMotionOptions& options);

/// Plans a collision-free motion of the arm from the joint target the
/// controller holds (the measured joint angles before any motion) to a
/// configuration with the tool frame at X_BG_goal, avoiding every perceived
/// item not named in `leave_out`, carrying `held` when given, at the first
/// of options.margin_scales that plans. Errors (after every scale, each
/// one's reason in the message): kInvalidInput for bad options, a
/// non-finite goal, or a package without velocity and acceleration limits;
/// kFailed when the start is in collision under the model (the message says
/// what meets what); kNoSolution when no collision-free goal configuration
/// is found, kTimeout when the search runs out (as planning::PlanRrtConnect).
/// `name` prefixes every message.
Result<PlannedMotion> PlanCollisionFreeMotion(TaskContext& ctx, const std::string& name,
                                              const Pose& X_BG_goal,
                                              const std::vector<std::string>& leave_out,
                                              const HeldBox* held,
                                              const PlannedMotionOptions& options = {});

}  // namespace autograsp::task
