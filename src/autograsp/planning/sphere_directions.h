#pragma once
/// Directions on the unit sphere: the spiral points of Saff and Kuijlaars
/// ("Distributing many points on a sphere", The Mathematical Intelligencer,
/// 1997), which paper 000 ("Grab a Mug") rounds every lower-arm direction of
/// its reachability map to (512 of them), and the nearest of them to a given
/// direction.
#include <vector>

#include "autograsp/math/pose.h"

namespace autograsp::planning {

/// The n >= 2 spiral points, unit vectors: for k = 0 .. n-1,
///   h_k = -1 + 2 k / (n - 1),  theta_k = acos(h_k),
///   phi_0 = phi_(n-1) = 0,  phi_k = phi_(k-1) + 3.6 / sqrt(n (1 - h_k^2))  (mod 2 pi),
/// point k = (sin theta_k cos phi_k, sin theta_k sin phi_k, h_k): from the south
/// pole (k = 0) up to the north pole, z increasing with k. n < 2 throws UsageError.
std::vector<Vec3> SaffKuijlaarsSpiral(int n);

/// The nearest of a spiral's points to any direction, exactly (the same index
/// a scan of all points gives, ties to the lower index), in a few dozen dot
/// products: the points are sorted by z, and the nearest one lies within the
/// spiral's covering radius R (the largest angle from any direction to its
/// nearest point), so only the points with |z_k - z| <= R are scanned.
class SphereDirections {
 public:
  /// The spiral of n >= 2 points (n = 512 for the reachability map).
  explicit SphereDirections(int n);

  int size() const { return static_cast<int>(points_.size()); }
  const std::vector<Vec3>& points() const { return points_; }
  const Vec3& point(int i) const { return points_[i]; }
  /// An upper bound of the covering radius, rad: measured over a dense set of
  /// probe directions, with a margin for the gaps between probes.
  double covering_radius_rad() const { return covering_radius_; }

  /// Index of the point nearest to `d` (any non-zero length; normalized
  /// here). A zero or non-finite `d` throws UsageError.
  int Nearest(const Vec3& d) const;
  /// The same by scanning all points (the reference Nearest is tested against).
  int NearestByScan(const Vec3& d) const;

 private:
  std::vector<Vec3> points_;
  double covering_radius_ = 0;
  double chord_band_ = 0;  ///< |z_k - z| bound scanned, from the covering radius
};

}  // namespace autograsp::planning
