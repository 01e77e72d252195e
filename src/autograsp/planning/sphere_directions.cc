#include "autograsp/planning/sphere_directions.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "autograsp/common/check.h"

namespace autograsp::planning {

std::vector<Vec3> SaffKuijlaarsSpiral(int n) {
  if (n < 2) throw UsageError("SaffKuijlaarsSpiral: n must be >= 2, got " + std::to_string(n));
  std::vector<Vec3> points(n);
  double phi = 0;
  for (int k = 0; k < n; ++k) {
    const double h = -1 + 2.0 * k / (n - 1);
    const double s = std::sqrt(std::max(0.0, 1 - h * h));
    if (k == 0 || k == n - 1) {
      phi = 0;
    } else {
      phi = std::fmod(phi + 3.6 / std::sqrt(n * (1 - h * h)), 2 * M_PI);
    }
    points[k] = Vec3(s * std::cos(phi), s * std::sin(phi), h);
  }
  return points;
}

SphereDirections::SphereDirections(int n) : points_(SaffKuijlaarsSpiral(n)) {
  // Probe directions: a denser spiral. Every direction lies within
  // probe_spacing of some probe (a spiral of m points covers the sphere to
  // well under 2 sqrt(4 pi / m)), so the covering radius is at most the
  // largest probe-to-nearest-point angle plus that.
  const int m = std::max(20000, 100 * n);
  const std::vector<Vec3> probes = SaffKuijlaarsSpiral(m);
  const double probe_spacing = 2 * std::sqrt(4 * M_PI / m);
  double worst_cos = 1;
  for (const Vec3& p : probes) worst_cos = std::min(worst_cos, p.dot(points_[NearestByScan(p)]));
  covering_radius_ = std::acos(std::clamp(worst_cos, -1.0, 1.0)) + probe_spacing;
  // |z_k - z| is at most the chord, which is at most the angle.
  chord_band_ = std::min(2.0, covering_radius_);
}

int SphereDirections::NearestByScan(const Vec3& d) const {
  int best = 0;
  double best_dot = -2;
  for (int k = 0; k < size(); ++k) {
    const double c = points_[k].dot(d);
    if (c > best_dot) {
      best_dot = c;
      best = k;
    }
  }
  return best;
}

int SphereDirections::Nearest(const Vec3& d) const {
  const double norm = d.norm();
  if (!(norm > 0) || !std::isfinite(norm))
    throw UsageError("SphereDirections::Nearest: the direction must be finite and non-zero");
  const Vec3 u = d / norm;
  // h_k = -1 + 2 k / (n - 1) increases with k: the band is a range of k.
  const int n = size();
  const double scale = (n - 1) / 2.0;
  const int lo = std::max(0, static_cast<int>(std::floor((u.z() - chord_band_ + 1) * scale)));
  const int hi = std::min(n - 1, static_cast<int>(std::ceil((u.z() + chord_band_ + 1) * scale)));
  int best = lo;
  double best_dot = -2;
  for (int k = lo; k <= hi; ++k) {
    const double c = points_[k].dot(u);
    if (c > best_dot) {
      best_dot = c;
      best = k;
    }
  }
  return best;
}

}  // namespace autograsp::planning
