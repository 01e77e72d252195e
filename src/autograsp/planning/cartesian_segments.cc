#include "autograsp/planning/cartesian_segments.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/planning/polynomial.h"

namespace autograsp::planning {

using internal::EvalQuinticScaling;

// ---------------------------------------------------------------- straight

Result<StraightSegment> StraightSegment::Create(const Pose& X_T_start, const Pose& X_T_end,
                                                double duration_s) {
  if (!IsFinite(X_T_start) || !IsFinite(X_T_end)) {
    return InvalidInput("StraightSegment: start and end poses must be finite");
  }
  if (!std::isfinite(duration_s) || duration_s <= 0) {
    return InvalidInput("StraightSegment: duration_s must be > 0 s, got " +
                        std::to_string(duration_s));
  }
  StraightSegment seg;
  seg.X_start_ = X_T_start;
  seg.X_end_ = X_T_end;
  seg.duration_s_ = duration_s;
  // Relative rotation R_start^T R_end as the shortest angle-axis (w >= 0).
  Quat q_rel(X_T_start.linear().transpose() * X_T_end.linear());
  q_rel.normalize();
  if (q_rel.w() < 0) q_rel.coeffs() = -q_rel.coeffs();
  const Eigen::AngleAxisd aa(q_rel);
  seg.angle_ = aa.angle();
  // The axis is fixed along the slerp; express it in T once.
  seg.axis_T_ = seg.angle_ > 0 ? Vec3(X_T_start.linear() * aa.axis()) : Vec3::UnitZ();
  return seg;
}

double StraightSegment::Progress(double t) const { return EvalQuinticScaling(t, duration_s_).s; }

Pose StraightSegment::PoseAt(double t) const {
  const double s = Progress(t);
  Pose X = Pose::Identity();
  X.translation() = X_start_.translation() + s * (X_end_.translation() - X_start_.translation());
  X.linear() = Eigen::AngleAxisd(s * angle_, axis_T_).toRotationMatrix() * X_start_.linear();
  return X;
}

Twist StraightSegment::TwistAt(double t) const {
  const double ds = EvalQuinticScaling(t, duration_s_).ds;
  Twist V;
  V.head<3>() = ds * (X_end_.translation() - X_start_.translation());
  V.tail<3>() = ds * angle_ * axis_T_;
  return V;
}

double MinJerkDuration(const Pose& X_start, const Pose& X_end, double max_speed_mps,
                       double max_angular_speed_radps, double min_duration_s) {
  if (!(max_speed_mps > 0) || !(max_angular_speed_radps > 0)) {
    throw UsageError("MinJerkDuration: speed limits must be > 0, got " +
                     std::to_string(max_speed_mps) + " m/s and " +
                     std::to_string(max_angular_speed_radps) + " rad/s");
  }
  const double d = (X_end.translation() - X_start.translation()).norm();
  const double a = RotationAngle(X_start.linear(), X_end.linear());
  // Peak speed of a quintic over T is 15 / 8 * distance / T.
  const double k = 15.0 / 8.0;
  return std::max({min_duration_s, k * d / max_speed_mps, k * a / max_angular_speed_radps});
}

// ---------------------------------------------------------------- lift-over

Result<LiftOverSegment> LiftOverSegment::Create(const LiftOverSpline& spline,
                                                const Mat3& R_TO_start, double yaw_change_rad,
                                                const Pose& X_OG) {
  if (!R_TO_start.allFinite() ||
      (R_TO_start.transpose() * R_TO_start - Mat3::Identity()).norm() > 1e-6 ||
      R_TO_start.determinant() < 0) {
    return InvalidInput("LiftOverSegment: R_TO_start must be a rotation matrix");
  }
  if (!std::isfinite(yaw_change_rad) || !IsFinite(X_OG)) {
    return InvalidInput("LiftOverSegment: yaw_change_rad and X_OG must be finite");
  }
  return LiftOverSegment(spline, R_TO_start, yaw_change_rad, X_OG);
}

Pose LiftOverSegment::ObjectPoseAt(double t) const {
  const double s = EvalQuinticScaling(t, duration_s()).s;
  return MakePose(RotZ(yaw_change_ * s) * R_TO_start_, spline_.Position(t));
}

Pose LiftOverSegment::PoseAt(double t) const { return ObjectPoseAt(t) * X_OG_; }

Twist LiftOverSegment::TwistAt(double t) const {
  const double ds = EvalQuinticScaling(t, duration_s()).ds;
  const Vec3 w = yaw_change_ * ds * Vec3::UnitZ();
  const Pose X_TO = ObjectPoseAt(t);
  const Vec3 r_T = X_TO.linear() * X_OG_.translation();  // O's origin to G's origin, in T
  Twist V;
  V.head<3>() = spline_.Velocity(t) + w.cross(r_T);
  V.tail<3>() = w;
  return V;
}

}  // namespace autograsp::planning
