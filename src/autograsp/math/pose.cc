#include "autograsp/math/pose.h"

#include <cmath>

namespace autograsp {

Pose MakePose(const Mat3& R, const Vec3& p) {
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Pose Translation(const Vec3& p) { return MakePose(Mat3::Identity(), p); }

Mat3 RotX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 RotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 RotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

Quat QuatFromWxyz(const std::array<double, 4>& q) {
  return Quat(q[0], q[1], q[2], q[3]).normalized();
}

std::array<double, 4> QuatToWxyz(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }

double RotationAngle(const Mat3& R_AB, const Mat3& R_AC) {
  const Mat3 R = R_AB.transpose() * R_AC;
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

double WrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

double PeriodicAngleDistance(double a, double b, double period) {
  double d = std::fmod(std::fabs(a - b), period);
  return std::min(d, period - d);
}

bool IsFinite(const Pose& X) { return X.matrix().allFinite(); }

}  // namespace autograsp
