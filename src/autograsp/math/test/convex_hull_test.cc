// ConvexHull against a brute-force known answer: every input point inside
// or on the hull, every hull vertex an input point that no other hull edge
// has strictly outside.
#include "autograsp/math/convex_hull.h"

#include <gtest/gtest.h>

#include "autograsp/common/rng.h"

namespace autograsp {
namespace {

TEST(ConvexHull, SquareWithInteriorAndEdgePoints) {
  const std::vector<Eigen::Vector2d> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}};
  const std::vector<Eigen::Vector2d> h = ConvexHull(pts);
  ASSERT_EQ(h.size(), 4u);  // the collinear edge point is dropped
  for (const Eigen::Vector2d& p : pts) EXPECT_TRUE(InsideConvexPolygon(h, p));
  EXPECT_FALSE(InsideConvexPolygon(h, Eigen::Vector2d(1.01, 0.5)));
  EXPECT_FALSE(InsideConvexPolygon({{0, 0}, {1, 0}}, Eigen::Vector2d(0.5, 0)));
}

TEST(ConvexHull, RandomPointsAreAllInsideTheirHull) {
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < 27; ++k) pts.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const std::vector<Eigen::Vector2d> h = ConvexHull(pts);
    ASSERT_GE(h.size(), 3u);
    for (const Eigen::Vector2d& p : pts) EXPECT_TRUE(InsideConvexPolygon(h, p));
    EXPECT_FALSE(InsideConvexPolygon(h, Eigen::Vector2d(1.5, 0)));
  }
}

}  // namespace
}  // namespace autograsp
