#pragma once
/// CartesianPath: a sequence of named, timed tool motions (StraightSegment or
/// LiftOverSegment) that join end to start. Poses are X_TG (tool frame G in
/// the table frame T; m, rad). Time t is s from the path's start, clamped to
/// [0, duration_s()]. Every segment starts and ends at rest, so poses are
/// continuous and twists are zero at the joins.
#include <string>
#include <variant>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/cartesian_segments.h"

namespace autograsp::planning {

/// The motion of one segment.
using SegmentMotion = std::variant<StraightSegment, LiftOverSegment>;

/// X_TG of a motion at local time t (s, clamped to its duration).
Pose MotionPoseAt(const SegmentMotion& motion, double t);
/// Twist [v; w] of G (m/s, rad/s, frame T) of a motion at local time t.
Twist MotionTwistAt(const SegmentMotion& motion, double t);
/// Duration of a motion, s.
double MotionDuration(const SegmentMotion& motion);

/// One named segment and where it sits on the path's clock.
struct PathSegment {
  std::string name;  ///< the caller's name for it (any non-empty text, e.g. "approach")
  double t_start_s;  ///< path time at which it starts, s
  SegmentMotion motion;

  /// Duration, s.
  double duration_s() const { return MotionDuration(motion); }
  /// Path time at which it ends, s.
  double t_end_s() const { return t_start_s + duration_s(); }
};

/// A chain of segments. A small copyable value.
class CartesianPath {
 public:
  /// Tolerances of the join check in Append: position (m) and rotation (rad).
  static constexpr double kJoinToleranceM = 1e-6;
  static constexpr double kJoinToleranceRad = 1e-6;

  /// An empty path with no start pose: the first Append sets it.
  CartesianPath() = default;
  /// An empty path that starts at X_TG_start (so AppendLine works at once).
  explicit CartesianPath(const Pose& X_TG_start);

  /// Appends a segment. Errors: kInvalidInput if the name is empty or the
  /// segment's start pose differs from the current end pose by more than the
  /// join tolerances (the message names both segments and the gap).
  Status Append(std::string name, SegmentMotion motion);
  /// Appends a straight minimum-jerk line from the current end pose to
  /// X_TG_end. Errors: as Append and StraightSegment::Create. Throws
  /// UsageError if the path has no start pose yet.
  Status AppendLine(std::string name, const Pose& X_TG_end, double duration_s);
  /// Appends a dwell (no motion) at the current end pose, e.g. "grasp" while
  /// the hand closes. Same errors as AppendLine.
  Status AppendDwell(std::string name, double duration_s);

  /// X_TG at path time t (s). At a join the later segment is used (they agree).
  /// Throws UsageError if the path has no start pose.
  Pose PoseAt(double t) const;
  /// Twist of G at path time t: [v; w], m/s and rad/s, frame T. Zero for an
  /// empty path.
  Twist TwistAt(double t) const;
  /// Index of the segment that owns path time t (clamped), or -1 if empty.
  /// Joins belong to the later segment; t >= duration to the last one.
  int SegmentIndexAt(double t) const;

  /// Total duration, s (0 if empty).
  double duration_s() const;
  /// True if there are no segments.
  bool empty() const { return segments_.empty(); }
  /// True once a start pose is known.
  bool has_start_pose() const { return has_start_; }
  /// Start pose X_TG (UsageError without one).
  const Pose& start_pose() const;
  /// End pose X_TG (the start pose if empty; UsageError without one).
  const Pose& end_pose() const;
  /// The segments in order.
  const std::vector<PathSegment>& segments() const { return segments_; }

 private:
  bool has_start_ = false;
  Pose X_start_ = Pose::Identity();
  Pose X_end_ = Pose::Identity();
  std::vector<PathSegment> segments_;
};

}  // namespace autograsp::planning
