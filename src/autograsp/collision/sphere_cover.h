#pragma once
/// Sphere covers of primitives: a set of spheres whose union contains the
/// primitive, so that a sphere model never misses a contact the primitive
/// makes; what it adds is measured as its overshoot (how far the spheres
/// reach beyond the primitive's surface).
///
/// Construction, in the shape's frame O:
/// - sphere: itself;
/// - capsule (radius r, cap centres at z = +-L/2): n + 1 spheres on the axis,
///   spaced s = L/n, of radius sqrt(r^2 + (s/2)^2), with n the smallest count
///   for which that radius exceeds r by at most max_overshoot_m. A point within
///   r of the axis at height t lies within sqrt(r^2 + (s/2)^2) of the nearest
///   centre, so the capsule is covered exactly;
/// - box: a grid of n_x x n_y x n_z equal cells (n_i = ceil(side_i / cell_m)),
///   each inside its circumscribed sphere;
/// - cylinder: the same grid over its bounding box, keeping the cells that meet
///   the cylinder.
/// Overshoot: a capsule's spheres reach at most max_overshoot_m beyond it; a
/// box's at most half a cell diagonal (sqrt(3)/2 cell_m), a cylinder's at
/// most a whole one at its rim.
/// `UncoveredDistance` checks a cover by sampling the primitive.
#include <cstdint>
#include <vector>

#include "autograsp/collision/shapes.h"

namespace autograsp::collision {

/// Options of CoverShape.
struct CoverOptions {
  /// Capsules: largest excess of a sphere's radius over the capsule's, m, > 0.
  double max_overshoot_m = 0.005;
  /// Boxes and cylinders: largest cell edge, m, > 0.
  double cell_m = 0.02;
  Status Check() const;
};

/// Spheres in the shape's frame O whose union contains the shape. Throws
/// UsageError for a shape or options that fail their Check().
std::vector<Sphere> CoverShape(const Shape& shape, const CoverOptions& options = {});

/// Largest distance by which a sampled point of the shape (its surface and
/// its inside, `samples` points drawn with `seed`) lies outside every sphere,
/// m; 0 when every sample is covered.
double UncoveredDistance(const Shape& shape, const std::vector<Sphere>& spheres, int samples,
                         uint64_t seed);

/// Largest distance a sphere reaches beyond the shape's surface, m, estimated
/// from `directions` sampled points on each sphere.
double CoverOvershoot(const Shape& shape, const std::vector<Sphere>& spheres, int directions,
                      uint64_t seed);

/// A point drawn on the shape's surface (inside = false) or in its volume
/// (true), uniform in the shape's own parameters (not exactly by area/volume).
Vec3 SamplePoint(const Shape& shape, bool inside, double u0, double u1, double u2, double u3);

}  // namespace autograsp::collision
