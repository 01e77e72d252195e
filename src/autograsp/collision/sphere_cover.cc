#include "autograsp/collision/sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"

namespace autograsp::collision {

Status CoverOptions::Check() const {
  if (!(max_overshoot_m > 0) || !std::isfinite(max_overshoot_m))
    return InvalidInput("CoverOptions: max_overshoot_m must be finite and > 0 m");
  if (!(cell_m > 0) || !std::isfinite(cell_m))
    return InvalidInput("CoverOptions: cell_m must be finite and > 0 m");
  return Status::Ok();
}

namespace {

/// Circumscribed spheres of a grid of equal cells over the box [-h, h].
std::vector<Sphere> GridCover(const Vec3& size, double cell_m, bool cylinder, double radius) {
  int n[3];
  Vec3 d;
  for (int i = 0; i < 3; ++i) {
    n[i] = std::max(1, static_cast<int>(std::ceil(size[i] / cell_m - 1e-9)));
    d[i] = size[i] / n[i];
  }
  const double r = 0.5 * d.norm();
  std::vector<Sphere> out;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        const Vec3 c = -0.5 * size + Vec3((i + 0.5) * d.x(), (j + 0.5) * d.y(), (k + 0.5) * d.z());
        if (cylinder) {
          // Keep the cell if its closest point in x-y to the axis is within the radius.
          const double cx = std::max(std::abs(c.x()) - 0.5 * d.x(), 0.0);
          const double cy = std::max(std::abs(c.y()) - 0.5 * d.y(), 0.0);
          if (cx * cx + cy * cy > radius * radius) continue;
        }
        out.push_back(Sphere{c, r});
      }
    }
  }
  return out;
}

}  // namespace

std::vector<Sphere> CoverShape(const Shape& shape, const CoverOptions& options) {
  Status s = shape.Check();
  if (!s.ok()) throw UsageError("CoverShape: " + s.message());
  s = options.Check();
  if (!s.ok()) throw UsageError("CoverShape: " + s.message());
  switch (shape.kind) {
    case ShapeKind::kSphere:
      return {Sphere{Vec3::Zero(), shape.radius_m}};
    case ShapeKind::kCapsule: {
      const double r = shape.radius_m, L = shape.length_m;
      const double e = options.max_overshoot_m;
      const double max_step = 2 * std::sqrt((r + e) * (r + e) - r * r);
      const int n = std::max(1, static_cast<int>(std::ceil(L / max_step - 1e-9)));
      const double step = L / n;
      const double R = std::sqrt(r * r + 0.25 * step * step);
      std::vector<Sphere> out;
      for (int i = 0; i <= n; ++i) out.push_back(Sphere{Vec3(0, 0, -0.5 * L + i * step), R});
      return out;
    }
    case ShapeKind::kBox:
      return GridCover(shape.box_size_m, options.cell_m, false, 0);
    case ShapeKind::kCylinder:
      return GridCover(Vec3(2 * shape.radius_m, 2 * shape.radius_m, shape.length_m), options.cell_m,
                       true, shape.radius_m);
  }
  return {};
}

Vec3 SamplePoint(const Shape& s, bool inside, double u0, double u1, double u2, double u3) {
  switch (s.kind) {
    case ShapeKind::kBox: {
      Vec3 p = (Vec3(u0, u1, u2) - Vec3::Constant(0.5)).cwiseProduct(s.box_size_m);
      if (!inside) {
        const int axis = std::min(2, static_cast<int>(u3 * 3));
        p[axis] = (u3 * 3 - axis < 0.5 ? -0.5 : 0.5) * s.box_size_m[axis];
      }
      return p;
    }
    case ShapeKind::kCylinder: {
      const double a = 2 * M_PI * u0;
      const double rho = inside ? s.radius_m * std::sqrt(u1) : s.radius_m;
      Vec3 p(rho * std::cos(a), rho * std::sin(a), (u2 - 0.5) * s.length_m);
      if (!inside && u3 < 0.3) {  // a point on one of the flat ends
        const double rr = s.radius_m * std::sqrt(u1);
        p = Vec3(rr * std::cos(a), rr * std::sin(a), (u3 < 0.15 ? -0.5 : 0.5) * s.length_m);
      }
      return p;
    }
    case ShapeKind::kSphere:
    case ShapeKind::kCapsule: {
      const double z = 2 * u0 - 1, a = 2 * M_PI * u1;
      const double rxy = std::sqrt(std::max(0.0, 1 - z * z));
      const double r = inside ? s.radius_m * std::cbrt(u2) : s.radius_m;
      Vec3 p = r * Vec3(rxy * std::cos(a), rxy * std::sin(a), z);
      if (s.kind == ShapeKind::kCapsule) {
        const double h = 0.5 * s.length_m;
        const double t = (u3 - 0.5) * s.length_m;  // where along the axis
        // A point on the cylinder part at height t, or on a cap (z sign picks it).
        if (std::abs(t) < h && u3 > 0.1 && u3 < 0.9) {
          p = Vec3(r * std::cos(a), r * std::sin(a), t);
        } else {
          p.z() += (p.z() >= 0 ? h : -h);
        }
      }
      return p;
    }
  }
  return Vec3::Zero();
}

double UncoveredDistance(const Shape& shape, const std::vector<Sphere>& spheres, int samples,
                         uint64_t seed) {
  Rng rng(seed);
  double worst = 0;
  for (int i = 0; i < samples; ++i) {
    const Vec3 p =
        SamplePoint(shape, i % 2 == 1, rng.Uniform(), rng.Uniform(), rng.Uniform(), rng.Uniform());
    double best = std::numeric_limits<double>::infinity();
    for (const Sphere& s : spheres) best = std::min(best, (p - s.center).norm() - s.radius_m);
    worst = std::max(worst, best);
  }
  return worst;
}

double CoverOvershoot(const Shape& shape, const std::vector<Sphere>& spheres, int directions,
                      uint64_t seed) {
  Rng rng(seed);
  double worst = 0;
  for (const Sphere& s : spheres) {
    for (int i = 0; i < directions; ++i) {
      const double z = rng.Uniform(-1, 1), a = rng.Uniform(0, 2 * M_PI);
      const double rxy = std::sqrt(std::max(0.0, 1 - z * z));
      const Vec3 p = s.center + s.radius_m * Vec3(rxy * std::cos(a), rxy * std::sin(a), z);
      worst = std::max(worst, SignedDistanceLocal(shape, p));
    }
  }
  return worst;
}

}  // namespace autograsp::collision
