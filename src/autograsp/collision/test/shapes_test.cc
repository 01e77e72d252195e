#include "autograsp/collision/shapes.h"

#include <gtest/gtest.h>

#include <limits>

#include "autograsp/collision/sphere_cover.h"
#include "autograsp/common/rng.h"

namespace autograsp::collision {
namespace {

Shape Box(double x, double y, double z) {
  return MakeBox("b", Pose::Identity(), Vec3(x, y, z)).shape;
}
Shape Cylinder(double h, double r) { return MakeCylinder("c", Pose::Identity(), h, r).shape; }
Shape Capsule(double l, double r) { return MakeCapsule("k", Pose::Identity(), l, r).shape; }

TEST(SignedDistanceTest, BoxClosedForms) {
  const Shape b = Box(0.2, 0.4, 0.6);                                  // half sides 0.1, 0.2, 0.3
  EXPECT_NEAR(SignedDistanceLocal(b, Vec3(0.5, 0, 0)), 0.4, 1e-12);    // face
  EXPECT_NEAR(SignedDistanceLocal(b, Vec3(0.4, 0.6, 0)), 0.5, 1e-12);  // edge: 3-4-5
  EXPECT_NEAR(SignedDistanceLocal(b, Vec3(0.2, 0.3, 0.4)), std::sqrt(0.03), 1e-12);  // corner
  EXPECT_NEAR(SignedDistanceLocal(b, Vec3(0, 0, 0)), -0.1, 1e-12);  // depth to nearest face
  EXPECT_NEAR(SignedDistanceLocal(b, Vec3(0.05, 0.15, 0)), -0.05, 1e-12);
}

TEST(SignedDistanceTest, CylinderCapsuleSphereClosedForms) {
  const Shape c = Cylinder(0.4, 0.1);                                   // half height 0.2
  EXPECT_NEAR(SignedDistanceLocal(c, Vec3(0.3, 0, 0.1)), 0.2, 1e-12);   // side
  EXPECT_NEAR(SignedDistanceLocal(c, Vec3(0, 0.05, 0.5)), 0.3, 1e-12);  // top
  EXPECT_NEAR(SignedDistanceLocal(c, Vec3(0.4, 0, 0.6)), 0.5, 1e-12);   // rim: 3-4-5
  EXPECT_NEAR(SignedDistanceLocal(c, Vec3(0, 0, 0.15)), -0.05, 1e-12);  // inside, near top
  const Shape k = Capsule(0.4, 0.1);
  EXPECT_NEAR(SignedDistanceLocal(k, Vec3(0.3, 0, 0.1)), 0.2, 1e-12);
  EXPECT_NEAR(SignedDistanceLocal(k, Vec3(0, 0, 0.5)), 0.2, 1e-12);    // beyond a cap
  EXPECT_NEAR(SignedDistanceLocal(k, Vec3(0.3, 0, 0.6)), 0.4, 1e-12);  // 3-4-5 from the cap centre
  const Shape s = MakeSphere("s", Vec3::Zero(), 0.1).shape;
  EXPECT_NEAR(SignedDistanceLocal(s, Vec3(0, 0.3, 0.4)), 0.4, 1e-12);
  EXPECT_NEAR(PointSegmentDistance(Vec3(1, 1, 0), Vec3(0, 0, 0), Vec3(2, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(PointSegmentDistance(Vec3(3, 1, 0), Vec3(0, 0, 0), Vec3(2, 0, 0)), std::sqrt(2.0),
              1e-12);
}

/// Outside a shape, the signed distance is the distance to its nearest
/// surface point: compare with the nearest of many sampled surface points.
TEST(SignedDistanceTest, AgreesWithBruteForceOverSurfaceSamples) {
  Rng rng(5);
  for (const Shape& s : {Box(0.1, 0.2, 0.05), Cylinder(0.15, 0.06), Capsule(0.2, 0.04)}) {
    std::vector<Vec3> surface;
    for (int i = 0; i < 200000; ++i) {
      surface.push_back(
          SamplePoint(s, false, rng.Uniform(), rng.Uniform(), rng.Uniform(), rng.Uniform()));
    }
    for (int t = 0; t < 30; ++t) {
      const Vec3 p(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3));
      const double d = SignedDistanceLocal(s, p);
      if (d <= 0) continue;
      double brute = std::numeric_limits<double>::infinity();
      for (const Vec3& x : surface) brute = std::min(brute, (p - x).norm());
      EXPECT_NEAR(d, brute, 4e-3) << ShapeKindName(s.kind) << " at " << p.transpose();
      EXPECT_LE(d, brute + 1e-12);  // never more than a surface point's distance
    }
  }
}

TEST(SignedDistanceTest, ObstaclePoseAndChecks) {
  const Obstacle o = MakeBox("shelf", MakePose(RotZ(M_PI / 2), Vec3(1, 0, 0)), Vec3(0.2, 0.4, 0.6));
  // Turned 90 degrees: its 0.4 m side now runs along B x.
  EXPECT_NEAR(SignedDistance(o, Vec3(1.5, 0, 0)), 0.3, 1e-12);
  EXPECT_TRUE(o.Check().ok());
  Obstacle bad = o;
  bad.shape.box_size_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(bad.Check().message().find("obstacle 'shelf'"), std::string::npos)
      << bad.Check().message();
  bad = o;
  bad.X_BO.linear() *= 2;
  EXPECT_NE(bad.Check().message().find("not a rotation"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::collision
