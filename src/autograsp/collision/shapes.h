#pragma once
/// Geometric primitives for collision checking, and their exact signed
/// distance functions. Frames: an Obstacle's pose X_BO is in the robot base
/// frame B; a shape's own frame O has the box centred on its origin and the
/// cylinder's or capsule's axis along its z, centred too (as MJCF and URDF
/// place them). Units: m.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"

namespace autograsp::collision {

/// A sphere: centre in the frame its owner names, radius, m.
struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius_m = 0;
};

/// Kind of primitive.
enum class ShapeKind { kBox, kCylinder, kSphere, kCapsule };

/// Stable lowercase name: "box", "cylinder", "sphere", "capsule".
const char* ShapeKindName(ShapeKind kind);

/// One primitive's shape, in its own frame O.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  Vec3 box_size_m = Vec3::Zero();  ///< box: full side lengths along O x, y, z, m
  double radius_m = 0;             ///< cylinder, sphere, capsule: radius, m
  /// Cylinder: full height along O z; capsule: distance between its end-cap
  /// centres along O z, m.
  double length_m = 0;
  /// kInvalidInput unless every size is finite and > 0 (a capsule's length >= 0).
  Status Check() const;
  /// Radius of the smallest sphere about O's origin that contains the shape, m.
  double BoundingRadius() const;
};

/// An obstacle of the environment: a named primitive at a pose in B.
struct Obstacle {
  std::string name;
  Shape shape;
  Pose X_BO = Pose::Identity();
  /// kInvalidInput naming the obstacle: a bad shape or a non-finite or
  /// non-rigid pose.
  Status Check() const;
};

Obstacle MakeBox(const std::string& name, const Pose& X_BO, const Vec3& size_m);
Obstacle MakeCylinder(const std::string& name, const Pose& X_BO, double height_m, double radius_m);
Obstacle MakeSphere(const std::string& name, const Vec3& p_BO, double radius_m);
Obstacle MakeCapsule(const std::string& name, const Pose& X_BO, double length_m, double radius_m);

/// Signed distance from a point p_O (in the shape's frame) to the shape's
/// surface: > 0 outside, < 0 inside, m. Exact for every kind.
double SignedDistanceLocal(const Shape& shape, const Vec3& p_O);
/// Signed distance from a point p_B to the obstacle's surface, m.
double SignedDistance(const Obstacle& obstacle, const Vec3& p_B);

/// Distance from p to the segment [a, b], m.
double PointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b);

/// Closest distance between the segments [a0, a1] and [b0, b1] (any frame, the
/// same for all four points), m. Exact up to rounding for every case: crossing,
/// skew, parallel (overlapping or not), touching, and zero-length segments
/// (points). The minimum is taken over the interior stationary point of
/// |a(s) - b(t)|^2 (when the segments are not parallel and it lies inside the
/// unit square) and the four endpoint-to-segment distances, so nearly parallel
/// segments cannot lose accuracy by an ill-conditioned solve.
double SegmentSegmentDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

/// A segment [p0, p1] swept by a ball of radius_m: paper 000's fingers (section
/// IV-D2, "Grab a Mug") and its obstacle cylinders as that paper checks them
/// (the axis segment with the cylinder's radius, so the ends are rounded: a
/// capsule, slightly conservative beyond the flat caps). Frame: the owner's; m.
struct RoundSegment {
  Vec3 p0 = Vec3::Zero();
  Vec3 p1 = Vec3::Zero();
  double radius_m = 0;
};

/// Paper 000's finger-vs-cylinder test: true if the shortest distance between
/// the two axis segments is below the sum of the radii (touching exactly is
/// not a collision). Both in the same frame.
bool RoundSegmentsCollide(const RoundSegment& a, const RoundSegment& b);

}  // namespace autograsp::collision
