#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "autograsp/collision/shapes.h"
#include "autograsp/common/rng.h"

namespace autograsp::collision {
namespace {

/// Brute force over both segments: n + 1 equally spaced points on each,
/// every pair. An upper bound on the true distance, above it by at most half
/// the sum of the two sample spacings (the distance is 1-Lipschitz in each
/// point, and each closest point is within half a spacing of a sample).
double BruteForce(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Vec3 a = a0 + (a1 - a0) * (static_cast<double>(i) / n);
    for (int j = 0; j <= n; ++j) {
      best = std::min(best, (a - (b0 + (b1 - b0) * (static_cast<double>(j) / n))).norm());
    }
  }
  return best;
}

/// The brute-force bound's slack for n intervals per segment.
double Slack(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, int n) {
  return 0.5 * ((a1 - a0).norm() + (b1 - b0).norm()) / n + 1e-12;
}

Vec3 RandomPoint(Rng& rng) { return {rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)}; }

TEST(SegmentSegmentDistanceTest, ClosedForms) {
  // Skew perpendicular segments, one along x at z = 0, one along y at z = 0.3.
  EXPECT_NEAR(SegmentSegmentDistance({-1, 0, 0}, {1, 0, 0}, {0.2, -1, 0.3}, {0.2, 1, 0.3}), 0.3,
              1e-15);
  // Crossing in a plane: distance 0.
  EXPECT_NEAR(SegmentSegmentDistance({-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}), 0.0, 1e-15);
  // The lines cross but the segments stop short: endpoint (1, 0, 0) to (2, y, 0).
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {2, -1, 0}, {2, 1, 0}), 1.0, 1e-15);
  // Touching at an endpoint (an L).
  EXPECT_EQ(SegmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}), 0.0);
  // Parallel, overlapping in projection: the lines' distance.
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {2, 0, 0}, {1, 0.4, 0}, {3, 0.4, 0}), 0.4, 1e-15);
  // Parallel, antiparallel order, overlapping.
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {2, 0, 0}, {3, 0, 0.5}, {1, 0, 0.5}), 0.5, 1e-15);
  // Parallel, disjoint in projection: 3-4-5 between the near ends.
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {4, 4, 0}, {6, 4, 0}), 5.0, 1e-14);
  // Collinear, disjoint and overlapping.
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {3, 0, 0}), 0.5, 1e-15);
  EXPECT_EQ(SegmentSegmentDistance({0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {3, 0, 0}), 0.0);
  // Zero-length segments: point to segment, point to point.
  EXPECT_NEAR(SegmentSegmentDistance({0.5, 0.3, 0}, {0.5, 0.3, 0}, {0, 0, 0}, {1, 0, 0}), 0.3,
              1e-15);
  EXPECT_NEAR(SegmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {1.3, 0.4, 0}, {1.3, 0.4, 0}), 0.5,
              1e-15);
  EXPECT_NEAR(SegmentSegmentDistance({1, 2, 3}, {1, 2, 3}, {1, 2, 5}, {1, 2, 5}), 2.0, 1e-15);
  // Symmetric in the two segments and in each one's direction.
  const Vec3 a0(0.1, 0.2, 0.3), a1(-0.4, 0.9, 0.2), b0(0.5, -0.3, 0.8), b1(0.2, 0.6, -0.7);
  const double d = SegmentSegmentDistance(a0, a1, b0, b1);
  EXPECT_NEAR(SegmentSegmentDistance(b0, b1, a0, a1), d, 1e-15);
  EXPECT_NEAR(SegmentSegmentDistance(a1, a0, b1, b0), d, 1e-15);
}

TEST(SegmentSegmentDistanceTest, NearlyParallelKeepsItsAccuracy) {
  // b turns by eps against a, 0.2 above it; the exact distance is 0.2 at
  // a's left end for eps >= 0 small (b rises to the right).
  for (double eps : {1e-3, 1e-7, 1e-10, 1e-14, 0.0}) {
    const Vec3 a0(0, 0, 0), a1(1, 0, 0);
    const Vec3 b0(0, 0, 0.2), b1(1, 0, 0.2 + eps);
    EXPECT_NEAR(SegmentSegmentDistance(a0, a1, b0, b1), 0.2, 1e-13) << eps;
    // Crossing at a tiny angle: b goes through a's midpoint.
    const Vec3 c0(0, 0, -eps), c1(1, 0, eps);
    EXPECT_NEAR(SegmentSegmentDistance(a0, a1, c0, c1), 0.0, 1e-13) << eps;
  }
}

/// Many random cases of every kind against the brute force over both segments.
TEST(SegmentSegmentDistanceTest, AgreesWithBruteForceOnRandomCases) {
  Rng rng(20240611);
  constexpr int kN = 400;
  int counted[6] = {0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 600; ++trial) {
    const int kind = trial % 6;
    Vec3 a0 = RandomPoint(rng), a1 = RandomPoint(rng), b0 = RandomPoint(rng), b1 = RandomPoint(rng);
    switch (kind) {
      case 0:  // general
        break;
      case 1: {  // parallel (same or opposite direction), shifted
        const Vec3 u = a1 - a0;
        b1 = b0 + u * rng.Uniform(-1.5, 1.5);
        break;
      }
      case 2: {  // crossing: b passes through a point of a
        const Vec3 x = a0 + (a1 - a0) * rng.Uniform(0.05, 0.95);
        const Vec3 v = RandomPoint(rng);
        const double t = rng.Uniform(0.1, 0.9);
        b0 = x - v * t;
        b1 = x + v * (1 - t);
        break;
      }
      case 3:  // touching: b starts at an endpoint of a or inside it
        b0 = rng.Uniform() < 0.5 ? a1 : a0 + (a1 - a0) * rng.Uniform();
        break;
      case 4:  // a is a point
        a1 = a0;
        break;
      case 5:  // collinear
        b0 = a0 + (a1 - a0) * rng.Uniform(-2, 2);
        b1 = a0 + (a1 - a0) * rng.Uniform(-2, 2);
        break;
    }
    const double d = SegmentSegmentDistance(a0, a1, b0, b1);
    const double brute = BruteForce(a0, a1, b0, b1, kN);
    ASSERT_LE(d, brute + 1e-12) << "trial " << trial << " kind " << kind;
    ASSERT_GE(d, brute - Slack(a0, a1, b0, b1, kN)) << "trial " << trial << " kind " << kind;
    if (kind == 2 || kind == 3) {
      EXPECT_NEAR(d, 0.0, 1e-12) << "trial " << trial;
    }
    ++counted[kind];
  }
  for (int k = 0; k < 6; ++k) EXPECT_EQ(counted[k], 100);
}

TEST(RoundSegmentsCollideTest, ThresholdIsTheSumOfRadii) {
  // A finger along x, 1 cm radius; a vertical cylinder axis 5 cm away.
  const RoundSegment finger{{0, 0, 0}, {0.06, 0, 0}, 0.01};
  RoundSegment cylinder{{0.03, 0.05, -0.1}, {0.03, 0.05, 0.1}, 0.039};
  EXPECT_FALSE(RoundSegmentsCollide(finger, cylinder));  // 0.05 > 0.049
  cylinder.radius_m = 0.041;
  EXPECT_TRUE(RoundSegmentsCollide(finger, cylinder));  // 0.05 < 0.051
  // Beyond the finger's tip: the rounded end counts (distance to the tip).
  const RoundSegment beyond{{0.09, 0, -0.1}, {0.09, 0, 0.1}, 0.025};
  EXPECT_TRUE(RoundSegmentsCollide(finger, beyond));  // 0.03 < 0.035
  const RoundSegment above{{0.03, 0, 0.05}, {0.03, 0, 0.2}, 0.035};
  EXPECT_FALSE(RoundSegmentsCollide(finger, above));  // 0.05 > 0.045
}

}  // namespace
}  // namespace autograsp::collision
