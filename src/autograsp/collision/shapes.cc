#include "autograsp/collision/shapes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace autograsp::collision {

const char* ShapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kCylinder:
      return "cylinder";
    case ShapeKind::kSphere:
      return "sphere";
    case ShapeKind::kCapsule:
      return "capsule";
  }
  return "unknown";
}

Status Shape::Check() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  std::ostringstream os;
  switch (kind) {
    case ShapeKind::kBox:
      if (!positive(box_size_m.x()) || !positive(box_size_m.y()) || !positive(box_size_m.z()))
        os << "box size (" << box_size_m.transpose() << ") m must be finite and > 0";
      break;
    case ShapeKind::kCylinder:
      if (!positive(radius_m) || !positive(length_m))
        os << "cylinder radius " << radius_m << " m and height " << length_m
           << " m must be finite and > 0";
      break;
    case ShapeKind::kSphere:
      if (!positive(radius_m)) os << "sphere radius " << radius_m << " m must be finite and > 0";
      break;
    case ShapeKind::kCapsule:
      if (!positive(radius_m) || !(std::isfinite(length_m) && length_m >= 0))
        os << "capsule radius " << radius_m << " m must be finite and > 0, its length " << length_m
           << " m finite and >= 0";
      break;
  }
  const std::string m = os.str();
  return m.empty() ? Status::Ok() : InvalidInput(m);
}

double Shape::BoundingRadius() const {
  switch (kind) {
    case ShapeKind::kBox:
      return 0.5 * box_size_m.norm();
    case ShapeKind::kCylinder:
      return std::hypot(radius_m, 0.5 * length_m);
    case ShapeKind::kSphere:
      return radius_m;
    case ShapeKind::kCapsule:
      return radius_m + 0.5 * length_m;
  }
  return 0;
}

Status Obstacle::Check() const {
  Status s = shape.Check();
  if (!s.ok()) return InvalidInput("obstacle '" + name + "': " + s.message());
  if (!IsFinite(X_BO)) return InvalidInput("obstacle '" + name + "': its pose is not finite");
  const Mat3 R = X_BO.linear();
  if (!(R.transpose() * R).isApprox(Mat3::Identity(), 1e-6) || R.determinant() < 0)
    return InvalidInput("obstacle '" + name + "': its pose's rotation is not a rotation");
  return Status::Ok();
}

Obstacle MakeBox(const std::string& name, const Pose& X_BO, const Vec3& size_m) {
  Obstacle o{name, Shape{}, X_BO};
  o.shape.kind = ShapeKind::kBox;
  o.shape.box_size_m = size_m;
  return o;
}

Obstacle MakeCylinder(const std::string& name, const Pose& X_BO, double height_m, double radius_m) {
  Obstacle o{name, Shape{}, X_BO};
  o.shape.kind = ShapeKind::kCylinder;
  o.shape.length_m = height_m;
  o.shape.radius_m = radius_m;
  return o;
}

Obstacle MakeSphere(const std::string& name, const Vec3& p_BO, double radius_m) {
  Obstacle o{name, Shape{}, Translation(p_BO)};
  o.shape.kind = ShapeKind::kSphere;
  o.shape.radius_m = radius_m;
  return o;
}

Obstacle MakeCapsule(const std::string& name, const Pose& X_BO, double length_m, double radius_m) {
  Obstacle o{name, Shape{}, X_BO};
  o.shape.kind = ShapeKind::kCapsule;
  o.shape.length_m = length_m;
  o.shape.radius_m = radius_m;
  return o;
}

double SignedDistanceLocal(const Shape& s, const Vec3& p) {
  switch (s.kind) {
    case ShapeKind::kBox: {
      const Vec3 q = p.cwiseAbs() - 0.5 * s.box_size_m;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeKind::kCylinder: {
      const double dr = std::hypot(p.x(), p.y()) - s.radius_m;
      const double dz = std::abs(p.z()) - 0.5 * s.length_m;
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
    case ShapeKind::kSphere:
      return p.norm() - s.radius_m;
    case ShapeKind::kCapsule: {
      const double h = 0.5 * s.length_m;
      return PointSegmentDistance(p, Vec3(0, 0, -h), Vec3(0, 0, h)) - s.radius_m;
    }
  }
  return 0;
}

double SignedDistance(const Obstacle& o, const Vec3& p_B) {
  return SignedDistanceLocal(o.shape, o.X_BO.inverse() * p_B);
}

double PointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

namespace {

double PointSegmentDistanceSquared(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

}  // namespace

double SegmentSegmentDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // f(s, t) = |a0 + s u - b0 - t v|^2 is a convex quadratic on [0, 1]^2: its
  // minimum is at the interior stationary point or on one of the four edges,
  // and each edge is an endpoint-to-segment distance.
  double best = std::min(
      std::min(PointSegmentDistanceSquared(a0, b0, b1), PointSegmentDistanceSquared(a1, b0, b1)),
      std::min(PointSegmentDistanceSquared(b0, a0, a1), PointSegmentDistanceSquared(b1, a0, a1)));
  // The lines' closest parameters by cross products (accurate at small
  // angles, where a c - (u.v)^2 cancels): n = u x v, r = b0 - a0,
  // s = ((r x v).n) / |n|^2, t = ((r x u).n) / |n|^2. Any (s, t) inside the
  // square is a pair of real points, so a rounded one can only overestimate,
  // and the edges hold the minimum when the segments are (nearly) parallel.
  const Vec3 u = a1 - a0, v = b1 - b0, r = b0 - a0;
  const Vec3 n = u.cross(v);
  const double n2 = n.squaredNorm();
  if (n2 > 0) {
    const double s = r.cross(v).dot(n) / n2;
    const double t = r.cross(u).dot(n) / n2;
    if (s > 0 && s < 1 && t > 0 && t < 1) {
      best = std::min(best, (a0 + s * u - b0 - t * v).squaredNorm());
    }
  }
  return std::sqrt(best);
}

bool RoundSegmentsCollide(const RoundSegment& a, const RoundSegment& b) {
  return SegmentSegmentDistance(a.p0, a.p1, b.p0, b.p1) < a.radius_m + b.radius_m;
}

}  // namespace autograsp::collision
