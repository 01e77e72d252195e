// The Saff-Kuijlaars spiral against what it is for: points spread evenly
// over the sphere (nearest-neighbour angles close to a hexagonal packing's
// spacing, far more even than random points), and the fast nearest-point
// lookup against a scan of all points.
#include "autograsp/planning/sphere_directions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "autograsp/common/check.h"

namespace autograsp::planning {
namespace {

/// Each point's angle to its nearest other point, rad.
std::vector<double> NearestNeighbourAngles(const std::vector<Vec3>& p) {
  std::vector<double> out(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    double best = -2;
    for (size_t j = 0; j < p.size(); ++j)
      if (j != i) best = std::max(best, p[i].dot(p[j]));
    out[i] = std::acos(std::min(1.0, best));
  }
  return out;
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

TEST(SaffKuijlaarsSpiral, UnitPointsFromPoleToPole) {
  const std::vector<Vec3> p = SaffKuijlaarsSpiral(512);
  ASSERT_EQ(p.size(), 512u);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(p[k].norm(), 1, 1e-12);
    if (k > 0) {
      EXPECT_GT(p[k].z(), p[k - 1].z());
    }
  }
  EXPECT_NEAR(p.front().z(), -1, 1e-15);
  EXPECT_NEAR(p.back().z(), 1, 1e-15);
  EXPECT_THROW(SaffKuijlaarsSpiral(1), UsageError);
}

TEST(SaffKuijlaarsSpiral, NearestNeighboursAreAsEvenAsAHexagonalPacking) {
  const int n = 512;
  // N points in a hexagonal packing of the sphere's area are sqrt(8 pi / (sqrt(3) N)) apart.
  const double hex = std::sqrt(8 * M_PI / (std::sqrt(3.0) * n));
  const std::vector<double> spiral = NearestNeighbourAngles(SaffKuijlaarsSpiral(n));
  EXPECT_NEAR(Mean(spiral) / hex, 1, 0.1);  // 0.93
  // The construction's known weak spot: each pole and the point after it
  // are about half a spacing apart (0.53); every other point's nearest
  // neighbour is 0.74 to 0.96 spacings away.
  const auto [min_s, max_s] = std::minmax_element(spiral.begin() + 2, spiral.end() - 2);
  EXPECT_GT(*min_s / hex, 0.7);
  EXPECT_LT(*max_s / hex, 1.05);
  EXPECT_GT(spiral[0] / hex, 0.5);
  // Random points: the same mean spacing at best, and some nearly on top of each other.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<Vec3> random(n);
  for (Vec3& v : random) v = Vec3(g(rng), g(rng), g(rng)).normalized();
  const std::vector<double> rand_nn = NearestNeighbourAngles(random);
  EXPECT_LT(*std::min_element(rand_nn.begin(), rand_nn.end()) / hex, 0.3);
  EXPECT_LT(Mean(rand_nn), Mean(spiral));
}

TEST(SphereDirections, NearestIsTheScansAnswer) {
  for (int n : {16, 100, 512}) {
    const SphereDirections dirs(n);
    // The covering radius of n points is at least that of a hexagonal
    // packing's cells, and the spiral's is not much more.
    const double hex = std::sqrt(8 * M_PI / (std::sqrt(3.0) * n));
    EXPECT_GT(dirs.covering_radius_rad(), hex / std::sqrt(3.0)) << n;
    EXPECT_LT(dirs.covering_radius_rad(), 1.5 * hex) << n;
    std::mt19937 rng(n);
    std::normal_distribution<double> g;
    for (int t = 0; t < 100000; ++t) {
      const Vec3 d(g(rng), g(rng), g(rng));
      ASSERT_EQ(dirs.Nearest(3.7 * d), dirs.NearestByScan(d.normalized()))
          << n << " " << d.transpose();
    }
    // The poles and the spiral's own points.
    EXPECT_EQ(dirs.Nearest(Vec3(0, 0, -1)), 0);
    EXPECT_EQ(dirs.Nearest(Vec3(0, 0, 1)), n - 1);
    for (int k = 0; k < n; ++k) ASSERT_EQ(dirs.Nearest(dirs.point(k)), k);
  }
  const SphereDirections dirs(64);
  EXPECT_THROW(dirs.Nearest(Vec3::Zero()), UsageError);
  EXPECT_THROW(dirs.Nearest(Vec3(NAN, 0, 1)), UsageError);
}

}  // namespace
}  // namespace autograsp::planning
