#include "autograsp/collision/sphere_cover.h"

#include <gtest/gtest.h>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"

namespace autograsp::collision {
namespace {

TEST(SphereCoverTest, EveryKindIsCoveredAndOvershootIsBounded) {
  Rng rng(11);
  const CoverOptions options;
  for (int trial = 0; trial < 60; ++trial) {
    Shape s;
    s.kind = static_cast<ShapeKind>(trial % 4);
    s.box_size_m = Vec3(rng.Uniform(0.005, 0.3), rng.Uniform(0.005, 0.3), rng.Uniform(0.005, 0.3));
    s.radius_m = rng.Uniform(0.005, 0.12);
    s.length_m = rng.Uniform(0.005, 0.4);
    const std::vector<Sphere> cover = CoverShape(s, options);
    ASSERT_FALSE(cover.empty());
    // Covered up to rounding on a sphere's surface.
    EXPECT_LE(UncoveredDistance(s, cover, 20000, trial), 1e-12) << ShapeKindName(s.kind);
    const double overshoot = CoverOvershoot(s, cover, 200, trial);
    switch (s.kind) {
      case ShapeKind::kSphere:
        EXPECT_LT(overshoot, 1e-12);
        break;
      case ShapeKind::kCapsule:
        EXPECT_LE(overshoot, options.max_overshoot_m + 1e-12);
        break;
      case ShapeKind::kBox:
        // A cell's circumscribed sphere reaches at most its half diagonal out.
        EXPECT_LE(overshoot, 0.5 * std::sqrt(3.0) * options.cell_m + 1e-9);
        break;
      case ShapeKind::kCylinder:
        // A kept cell at the rim may have its centre up to half a diagonal
        // outside the cylinder, and its sphere reaches half a diagonal more.
        EXPECT_LE(overshoot, std::sqrt(3.0) * options.cell_m + 1e-9);
        break;
    }
  }
}

TEST(SphereCoverTest, CapsuleSpacingFollowsTheOvershoot) {
  Shape s;
  s.kind = ShapeKind::kCapsule;
  s.radius_m = 0.06;
  s.length_m = 0.283;
  CoverOptions o;
  o.max_overshoot_m = 0.005;               // spacing 2 sqrt(0.065^2 - 0.06^2) = 0.05 m
  EXPECT_EQ(CoverShape(s, o).size(), 7u);  // ceil(0.283 / 0.05) = 6 gaps
  o.max_overshoot_m = 0.001;
  EXPECT_GT(CoverShape(s, o).size(), 7u);
}

TEST(SphereCoverTest, DroppingASphereLeavesAHole) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.box_size_m = Vec3(0.1, 0.1, 0.1);
  std::vector<Sphere> cover = CoverShape(s);
  ASSERT_GT(cover.size(), 1u);
  cover.erase(cover.begin());
  EXPECT_GT(UncoveredDistance(s, cover, 20000, 3), 0.0);  // the check can fail
}

TEST(SphereCoverTest, BadInputThrows) {
  Shape s;
  s.kind = ShapeKind::kSphere;
  s.radius_m = -1;
  EXPECT_THROW(CoverShape(s), UsageError);
  s.radius_m = 0.1;
  CoverOptions o;
  o.cell_m = 0;
  EXPECT_THROW(CoverShape(s, o), UsageError);
}

}  // namespace
}  // namespace autograsp::collision
