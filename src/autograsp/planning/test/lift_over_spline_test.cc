#include "autograsp/planning/lift_over_spline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autograsp::planning {
namespace {

// A layout like the paper's Fig. 3, in T (z up), with item centres: the
// obstacle is NOT horizontally midway, so the kPaperViaPoint velocity jump is
// non-zero and the tests see the general case.
const Vec3 kObject(0.10, -0.20, 0.05);    // 10 cm tall object resting on the table
const Vec3 kObstacle(0.18, 0.02, 0.075);  // 15 cm tall obstacle
const Vec3 kTarget(0.30, 0.25, 0.005);    // 1 cm thick pad
constexpr double kHObject = 0.10, kHObstacle = 0.15, kHTarget = 0.01;
constexpr double kT = 4.0;

LiftOverSpline Make(double k1, double k2, HorizontalClosure closure) {
  LiftOverSplineOptions o;
  o.k1 = k1;
  o.k2 = k2;
  o.duration_s = kT;
  o.horizontal = closure;
  auto r = LiftOverSpline::Create(kObject, kHObject, kObstacle, kHObstacle, kTarget, kHTarget, o);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.value();
}

// Left limit at t = T/2 (piece 1); 1e-12 s before the join moves < 1e-12 m.
constexpr double kEps = 1e-12;

TEST(LiftOverSplineTest, MeetsBoundaryConditionsEq10To15) {
  const double k1 = 0.7, k2 = 0.55;
  const LiftOverSpline s = Make(k1, k2, HorizontalClosure::kPaperViaPoint);
  const double h = kT / 2;
  // eq. 10
  EXPECT_LT((s.Position(0) - kObject).norm(), 1e-9);
  // eq. 11, from both pieces (our z is the paper's y).
  const Vec3 mid(kObstacle.x(), kObstacle.y(), kObstacle.z() + k1 * (kHObject + kHObstacle));
  EXPECT_LT((s.Position(h) - mid).norm(), 1e-9);
  EXPECT_LT((s.Position(h - kEps) - mid).norm(), 1e-9);
  // eq. 12, read as pad top + K2 h_obj.
  const Vec3 end(kTarget.x(), kTarget.y(), kTarget.z() + kHTarget / 2 + k2 * kHObject);
  EXPECT_LT((s.Position(kT) - end).norm(), 1e-9);
  // eq. 13, 14: evaluated just inside the ends (Velocity() is 0 outside).
  EXPECT_LT(s.Velocity(kEps).norm(), 1e-9);
  EXPECT_LT(s.Velocity(kT - kEps).norm(), 1e-9);
  // eq. 15: vertical velocity zero at the midpoint, from both pieces.
  EXPECT_LT(std::abs(s.Velocity(h).z()), 1e-9);
  EXPECT_LT(std::abs(s.Velocity(h - kEps).z()), 1e-9);
  // ...while x, y velocities there are free (non-zero here).
  EXPECT_GT(s.Velocity(h).head<2>().norm(), 1e-3);
  // Via points as stored.
  EXPECT_LT((s.via_points()[1] - mid).norm(), 1e-12);
  EXPECT_LT((s.via_points()[2] - end).norm(), 1e-12);
}

TEST(LiftOverSplineTest, AnalyticDerivativesMatchFiniteDifferences) {
  const LiftOverSpline s = Make(0.6, 0.6, HorizontalClosure::kPaperViaPoint);
  const double d = 1e-5;
  for (double t : {0.3, 1.1, 1.9, 2.2, 3.0, 3.7}) {
    const Vec3 v_fd = (s.Position(t + d) - s.Position(t - d)) / (2 * d);
    const Vec3 a_fd = (s.Velocity(t + d) - s.Velocity(t - d)) / (2 * d);
    EXPECT_LT((v_fd - s.Velocity(t)).norm(), 1e-8) << "t=" << t;
    EXPECT_LT((a_fd - s.Acceleration(t)).norm(), 1e-7) << "t=" << t;
  }
}

TEST(LiftOverSplineTest, VerticalCubicHorizontalQuadraticOnEachHalf) {
  const LiftOverSpline s = Make(0.6, 0.6, HorizontalClosure::kPaperViaPoint);
  const double h = kT / 2, d = 0.05;
  // Central third difference; exact for cubics up to rounding.
  auto jerk_fd = [&](double t) {
    return ((s.Position(t + 2 * d) - 2 * s.Position(t + d) + 2 * s.Position(t - d) -
             s.Position(t - 2 * d)) /
            (2 * d * d * d))
        .eval();
  };
  const double z_mid = s.via_points()[1].z();
  for (int piece = 0; piece < 2; ++piece) {
    // Rest-to-rest Hermite a + (b - a)(3 tau^2 - 2 tau^3): z''' = -12 (b - a) / h^3.
    const double za = piece == 0 ? kObject.z() : z_mid;
    const double zb = piece == 0 ? z_mid : s.via_points()[2].z();
    const double expected = -12 * (zb - za) / (h * h * h);
    for (double f : {0.2, 0.4, 0.6, 0.8}) {
      const double t = piece * h + f * h;
      const Vec3 j = jerk_fd(t);
      EXPECT_LT(std::abs(j.x()), 1e-6) << "x is quadratic, t=" << t;
      EXPECT_LT(std::abs(j.y()), 1e-6) << "y is quadratic, t=" << t;
      EXPECT_NEAR(j.z(), expected, 1e-6) << "z is cubic, t=" << t;
      EXPECT_NEAR(s.Jerk(t).z(), expected, 1e-9);
    }
    EXPECT_GT(std::abs(expected), 1e-3);  // really cubic, not lower degree
  }
}

TEST(LiftOverSplineTest, PaperClosureVelocityJumpMatchesCount) {
  const LiftOverSpline s = Make(0.6, 0.6, HorizontalClosure::kPaperViaPoint);
  const double h = kT / 2;
  const Vec3 jump = s.Velocity(h) - s.Velocity(h - kEps);
  const Eigen::Vector2d expected =
      2 * (kObject.head<2>() - 2 * kObstacle.head<2>() + kTarget.head<2>()) / h;
  EXPECT_LT((jump.head<2>() - expected).norm(), 1e-9);
  EXPECT_LT(std::abs(jump.z()), 1e-9);
  EXPECT_LT((s.midpoint_velocity_jump() - jump).norm(), 1e-9);

  // An obstacle horizontally midway gives C1 with the paper's closure too.
  LiftOverSplineOptions o;
  o.duration_s = kT;
  Vec3 p_mid = (kObject + kTarget) / 2;
  p_mid.z() = kObstacle.z();
  auto r = LiftOverSpline::Create(kObject, kHObject, p_mid, kHObstacle, kTarget, kHTarget, o);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->midpoint_velocity_jump().norm(), 1e-12);
}

TEST(LiftOverSplineTest, C1ClosureIsContinuousAndMeetsEndConditions) {
  const double k1 = 0.6, k2 = 0.6;
  const LiftOverSpline s = Make(k1, k2, HorizontalClosure::kC1Midpoint);
  const double h = kT / 2;
  EXPECT_LT((s.Velocity(h) - s.Velocity(h - kEps)).norm(), 1e-9);
  EXPECT_LT(s.midpoint_velocity_jump().norm(), 1e-12);
  EXPECT_LT((s.Position(0) - kObject).norm(), 1e-9);
  EXPECT_LT(s.Velocity(kEps).norm(), 1e-9);
  EXPECT_LT(s.Velocity(kT - kEps).norm(), 1e-9);
  EXPECT_LT(std::abs(s.Velocity(h).z()), 1e-9);
  // Vertical via heights unchanged (eq. 11, 12); horizontal midpoint moved.
  EXPECT_NEAR(s.Position(h).z(), kObstacle.z() + k1 * (kHObject + kHObstacle), 1e-9);
  EXPECT_NEAR(s.Position(kT).z(), kTarget.z() + kHTarget / 2 + k2 * kHObject, 1e-9);
  EXPECT_LT((s.Position(h).head<2>() - (kObject + kTarget).head<2>() / 2).norm(), 1e-9);
  EXPECT_LT((s.Position(kT).head<2>() - kTarget.head<2>()).norm(), 1e-9);
  // The horizontal path is the straight line object -> target.
  const Eigen::Vector2d dir = (kTarget - kObject).head<2>().normalized();
  for (double t = 0; t <= kT; t += 0.25) {
    const Eigen::Vector2d r = s.Position(t).head<2>() - kObject.head<2>();
    EXPECT_LT(std::abs(r.x() * dir.y() - r.y() * dir.x()), 1e-12);
  }
}

TEST(LiftOverSplineTest, RejectsSpacingBelowHalfWithMessage) {
  LiftOverSplineOptions o;
  o.duration_s = kT;
  o.k1 = 0.49;
  Status st = o.Check();
  EXPECT_EQ(st.code(), StatusCode::kInvalidInput);
  EXPECT_NE(st.message().find("k1 must be >= 0.5"), std::string::npos) << st.message();
  auto r = LiftOverSpline::Create(kObject, kHObject, kObstacle, kHObstacle, kTarget, kHTarget, o);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("k1"), std::string::npos);

  o.k1 = 0.6;
  o.k2 = 0.3;
  st = o.Check();
  EXPECT_EQ(st.code(), StatusCode::kInvalidInput);
  EXPECT_NE(st.message().find("k2 must be >= 0.5"), std::string::npos) << st.message();

  o.k2 = 0.5;  // the boundary value is allowed
  EXPECT_TRUE(o.Check().ok());
  o.duration_s = 0;
  EXPECT_NE(o.Check().message().find("duration_s"), std::string::npos);
  o.duration_s = kT;
  auto bad_h = LiftOverSpline::Create(kObject, 0.0, kObstacle, kHObstacle, kTarget, kHTarget, o);
  EXPECT_EQ(bad_h.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(bad_h.status().message().find("h_object_m"), std::string::npos);
}

TEST(LiftOverSplineTest, ClearanceAboveObstacleIsGeometric) {
  ObstacleBox box;
  box.p_T_center = kObstacle;
  box.height_m = kHObstacle;
  box.half_extents_m = Eigen::Vector2d(0.01, 0.01);
  for (double k1 : {0.5, 0.6, 0.8, 1.0}) {
    const LiftOverSpline s = Make(k1, 0.6, HorizontalClosure::kPaperViaPoint);
    const double design = (k1 - 0.5) * (kHObject + kHObstacle);
    EXPECT_NEAR(s.midpoint_clearance_m(), design, 1e-12);
    // At t_opr/2: object bottom minus obstacle top.
    const double gap = s.Position(kT / 2).z() - kHObject / 2 - (kObstacle.z() + kHObstacle / 2);
    EXPECT_NEAR(gap, design, 1e-9);
    // Over a 2 cm footprint the sampled minimum is at most the design gap
    // (the apex is over the centre) and close to it.
    const double min_gap = s.MinClearance(box, 0.0);
    ASSERT_TRUE(std::isfinite(min_gap)) << "path passes over the obstacle";
    EXPECT_LE(min_gap, design + 1e-9);
    EXPECT_GT(min_gap, design - 2e-3);
    if (k1 > 0.5) {
      EXPECT_GT(min_gap, 0.0) << "k1=" << k1;
    }
  }
  // A realistic footprint (8 x 8 cm obstacle, object radius 3 cm) at the
  // default K1 = 0.6 still clears it.
  box.half_extents_m = Eigen::Vector2d(0.04, 0.04);
  box.yaw_rad = 0.3;
  const LiftOverSpline s = Make(0.6, 0.6, HorizontalClosure::kPaperViaPoint);
  const double min_gap = s.MinClearance(box, 0.03);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_LT(min_gap, s.midpoint_clearance_m());
  // An obstacle far off the path is never overflown.
  box.p_T_center = Vec3(1.0, 1.0, 0.075);
  EXPECT_TRUE(std::isinf(s.MinClearance(box, 0.03)));
}

}  // namespace
}  // namespace autograsp::planning
