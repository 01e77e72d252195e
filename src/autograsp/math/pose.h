#pragma once
/// Rigid poses with Drake-style frame names: X_AB is the pose of frame B in
/// frame A (metres, radians), so X_AB * X_BC = X_AC and p_A = X_AB * p_B.
#include <Eigen/Geometry>
#include <array>

namespace autograsp {

using Pose = Eigen::Isometry3d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// A pose from a rotation and a translation.
Pose MakePose(const Mat3& R, const Vec3& p);
/// A pose from a translation only.
Pose Translation(const Vec3& p);
/// Rotation about the x, y or z axis by `angle` radians.
Mat3 RotX(double angle);
Mat3 RotY(double angle);
Mat3 RotZ(double angle);

/// Quaternion from MuJoCo/MJCF order (w, x, y, z). Normalized.
Quat QuatFromWxyz(const std::array<double, 4>& wxyz);
/// Quaternion to MuJoCo/MJCF order (w, x, y, z).
std::array<double, 4> QuatToWxyz(const Quat& q);

/// Angle of the rotation R_AB^T R_AC (geodesic distance), radians in [0, pi].
double RotationAngle(const Mat3& R_AB, const Mat3& R_AC);
/// Wraps an angle to (-pi, pi].
double WrapAngle(double a);
/// Distance between two axis directions that are equivalent modulo `period`
/// (e.g. pi for a box's major axis): the smallest |a - b + k*period|.
double PeriodicAngleDistance(double a, double b, double period);

/// True if every entry is finite.
bool IsFinite(const Pose& X);

}  // namespace autograsp
