#include "autograsp/planning/cartesian_path.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "autograsp/common/check.h"

namespace autograsp::planning {

Pose MotionPoseAt(const SegmentMotion& motion, double t) {
  return std::visit([t](const auto& m) { return m.PoseAt(t); }, motion);
}

Twist MotionTwistAt(const SegmentMotion& motion, double t) {
  return std::visit([t](const auto& m) { return m.TwistAt(t); }, motion);
}

double MotionDuration(const SegmentMotion& motion) {
  return std::visit([](const auto& m) { return m.duration_s(); }, motion);
}

CartesianPath::CartesianPath(const Pose& X_TG_start)
    : has_start_(true), X_start_(X_TG_start), X_end_(X_TG_start) {}

Status CartesianPath::Append(std::string name, SegmentMotion motion) {
  if (name.empty()) return InvalidInput("CartesianPath::Append: segment name must not be empty");
  const Pose X_first = MotionPoseAt(motion, 0.0);
  if (has_start_) {
    const double gap_m = (X_first.translation() - X_end_.translation()).norm();
    const double gap_rad = RotationAngle(X_end_.linear(), X_first.linear());
    if (gap_m > kJoinToleranceM || gap_rad > kJoinToleranceRad) {
      std::ostringstream os;
      os << "CartesianPath::Append: segment '" << name << "' starts " << gap_m << " m and "
         << gap_rad << " rad away from the end of "
         << (segments_.empty() ? std::string("the start pose")
                               : "segment '" + segments_.back().name + "'");
      return InvalidInput(os.str());
    }
  } else {
    has_start_ = true;
    X_start_ = X_first;
  }
  const double t0 = duration_s();
  X_end_ = MotionPoseAt(motion, MotionDuration(motion));
  segments_.push_back(PathSegment{std::move(name), t0, std::move(motion)});
  return Status::Ok();
}

Status CartesianPath::AppendLine(std::string name, const Pose& X_TG_end, double duration_s) {
  if (!has_start_) {
    throw UsageError(
        "CartesianPath::AppendLine: the path has no start pose; construct it with "
        "CartesianPath(X_TG_start) or Append a segment first");
  }
  Result<StraightSegment> seg = StraightSegment::Create(X_end_, X_TG_end, duration_s);
  if (!seg.ok()) {
    return Status(seg.status().code(), "segment '" + name + "': " + seg.status().message());
  }
  return Append(std::move(name), std::move(seg).value());
}

Status CartesianPath::AppendDwell(std::string name, double duration_s) {
  if (!has_start_) {
    throw UsageError(
        "CartesianPath::AppendDwell: the path has no start pose; construct it with "
        "CartesianPath(X_TG_start) or Append a segment first");
  }
  const Pose X_here = X_end_;
  return AppendLine(std::move(name), X_here, duration_s);
}

int CartesianPath::SegmentIndexAt(double t) const {
  if (segments_.empty()) return -1;
  // Last segment whose start is <= t (joins go to the later segment).
  const auto it =
      std::upper_bound(segments_.begin(), segments_.end(), t,
                       [](double value, const PathSegment& s) { return value < s.t_start_s; });
  if (it == segments_.begin()) return 0;
  return static_cast<int>(std::distance(segments_.begin(), it)) - 1;
}

Pose CartesianPath::PoseAt(double t) const {
  if (!has_start_) throw UsageError("CartesianPath::PoseAt: the path has no start pose");
  const int k = SegmentIndexAt(t);
  if (k < 0) return X_start_;
  const PathSegment& s = segments_[k];
  return MotionPoseAt(s.motion, t - s.t_start_s);
}

Twist CartesianPath::TwistAt(double t) const {
  const int k = SegmentIndexAt(t);
  if (k < 0) return Twist::Zero();
  const PathSegment& s = segments_[k];
  return MotionTwistAt(s.motion, t - s.t_start_s);
}

double CartesianPath::duration_s() const {
  return segments_.empty() ? 0.0 : segments_.back().t_end_s();
}

const Pose& CartesianPath::start_pose() const {
  if (!has_start_) throw UsageError("CartesianPath::start_pose: the path has no start pose");
  return X_start_;
}

const Pose& CartesianPath::end_pose() const {
  if (!has_start_) throw UsageError("CartesianPath::end_pose: the path has no start pose");
  return X_end_;
}

}  // namespace autograsp::planning
