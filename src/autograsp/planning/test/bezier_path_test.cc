#include "autograsp/planning/bezier_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/rng.h"

namespace autograsp::planning {
namespace {

std::vector<Vec3> RandomWalk(Rng& rng, int n) {
  std::vector<Vec3> p = {Vec3::Zero()};
  while (static_cast<int>(p.size()) < n) {
    Vec3 step;
    for (int a = 0; a < 3; ++a) step[a] = rng.Uniform(-0.02, 0.02);
    p.push_back(p.back() + step);
  }
  return p;
}

/// Unit directions turning by at most ~35 degrees from one to the next.
std::vector<Vec3> RandomDirections(Rng& rng, int n) {
  std::vector<Vec3> d = {Vec3(0.3, -0.2, -0.9).normalized()};
  while (static_cast<int>(d.size()) < n) {
    Vec3 turn;
    for (int a = 0; a < 3; ++a) turn[a] = rng.Uniform(-0.35, 0.35);
    d.push_back((d.back() + turn).normalized());
  }
  return d;
}

/// The length of the path by a dense polyline (an independent estimate).
double PolylineLength(const BezierPath& path, int samples) {
  double length = 0;
  Vec3 prev = path.Position(0);
  for (int k = 1; k <= samples; ++k) {
    const Vec3 p = path.Position(path.max_parameter() * k / samples);
    length += (p - prev).norm();
    prev = p;
  }
  return length;
}

TEST(BezierPathTest, PassesThroughEveryWaypointWithItsDirection) {
  Rng rng(31);
  for (BezierEnds ends : {BezierEnds::kReflect, BezierEnds::kDuplicate}) {
    const std::vector<Vec3> p = RandomWalk(rng, 12);
    const std::vector<Vec3> d = RandomDirections(rng, 12);
    std::vector<Vec3> d_scaled = d;
    for (Vec3& v : d_scaled) v *= 2.5;  // any length: normalized
    auto path = BezierPath::Create(p, d_scaled, ends);
    ASSERT_TRUE(path.ok()) << path.status().ToString();
    EXPECT_EQ(path->num_waypoints(), 12);
    EXPECT_EQ(path->num_segments(), 11);
    for (int i = 0; i < 12; ++i) {
      EXPECT_NEAR((path->Position(i) - p[i]).norm(), 0, 1e-15) << i;
      EXPECT_NEAR((path->Direction(i) - d[i]).norm(), 0, 1e-15) << i;
    }
    // Clamped outside [0, n - 1].
    EXPECT_NEAR((path->Position(-3) - p[0]).norm(), 0, 1e-15);
    EXPECT_NEAR((path->Position(40) - p[11]).norm(), 0, 1e-15);
    // The direction stays a unit vector in between.
    for (int k = 0; k <= 1100; ++k) {
      EXPECT_NEAR(path->Direction(k * 0.01).norm(), 1.0, 1e-12);
    }
  }
}

/// C1 at every joint: one-sided finite differences from both sides agree
/// with each other and with the Catmull-Rom tangent (P_(i+1) - P_(i-1)) / 2;
/// the direction vector is continuous with a continuous derivative too.
TEST(BezierPathTest, FirstDerivativeIsContinuousAtTheJoints) {
  Rng rng(32);
  const std::vector<Vec3> p = RandomWalk(rng, 9);
  const std::vector<Vec3> d = RandomDirections(rng, 9);
  auto path = BezierPath::Create(p, d).value();
  const double h = 1e-6;
  for (int i = 1; i + 1 < 9; ++i) {
    const Vec3 left = (path.Position(i) - path.Position(i - h)) / h;
    const Vec3 right = (path.Position(i + h) - path.Position(i)) / h;
    const Vec3 tangent = (p[i + 1] - p[i - 1]) / 2;
    EXPECT_NEAR((left - tangent).norm(), 0, 1e-6) << i;
    EXPECT_NEAR((right - tangent).norm(), 0, 1e-6) << i;
    EXPECT_NEAR((path.Derivative(i) - tangent).norm(), 0, 1e-14) << i;
    EXPECT_NEAR((path.Derivative(i - 1e-12) - tangent).norm(), 0, 1e-9) << i;
    const Vec3 dl = (path.Direction(i) - path.Direction(i - h)) / h;
    const Vec3 dr = (path.Direction(i + h) - path.Direction(i)) / h;
    EXPECT_NEAR((dl - dr).norm(), 0, 1e-4) << i;
  }
  // The positions are not C2 in general: the second difference jumps.
  const Vec3 acc_left = path.Position(3) - 2 * path.Position(3 - 1e-3) + path.Position(3 - 2e-3);
  const Vec3 acc_right = path.Position(3 + 2e-3) - 2 * path.Position(3 + 1e-3) + path.Position(3);
  EXPECT_GT((acc_left - acc_right).norm() / 1e-6, 1e-4);
}

TEST(BezierPathTest, ControlPointsAreDeRoseBarskys) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  auto reflect = BezierPath::Create(p, {}, BezierEnds::kReflect).value();
  // Interior segment 1: P1, P1 + (P2 - P0)/6, P2 - (P3 - P1)/6, P2.
  EXPECT_NEAR((reflect.control_points(1)[1] - Vec3(1 + 1.0 / 6, 1.0 / 6, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((reflect.control_points(1)[2] - Vec3(1, 1 - 1.0 / 6, -1.0 / 6)).norm(), 0, 1e-15);
  // Ends: reflected P_(-1) = (-1, 0, 0) gives P0 + (P1 - P_(-1))/6 = (1/3, 0, 0).
  EXPECT_NEAR((reflect.control_points(0)[1] - Vec3(1.0 / 3, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((reflect.Derivative(0) - Vec3(1, 0, 0)).norm(), 0, 1e-14);  // the end chord
  EXPECT_NEAR((reflect.Derivative(3) - Vec3(0, 0, 1)).norm(), 0, 1e-14);
  auto duplicate = BezierPath::Create(p, {}, BezierEnds::kDuplicate).value();
  EXPECT_NEAR((duplicate.control_points(0)[1] - Vec3(1.0 / 6, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((duplicate.Derivative(0) - Vec3(0.5, 0, 0)).norm(), 0, 1e-14);  // half of it
  EXPECT_NEAR((duplicate.control_points(2)[2] - Vec3(1, 1, 1 - 1.0 / 6)).norm(), 0, 1e-15);
  // Without directions, Direction() is zero.
  EXPECT_EQ(reflect.Direction(1.5), Vec3::Zero());
}

TEST(BezierPathTest, CollinearWaypointsGiveAStraightPath) {
  const Vec3 a(0.1, -0.2, 0.3), u = Vec3(1, 2, -2).normalized();
  const std::vector<double> at = {0, 0.02, 0.03, 0.07, 0.08, 0.1};  // uneven spacing
  std::vector<Vec3> p;
  for (double s : at) p.push_back(a + s * u);
  for (BezierEnds ends : {BezierEnds::kReflect, BezierEnds::kDuplicate}) {
    auto path = BezierPath::Create(p, {}, ends).value();
    for (int k = 0; k <= 500; ++k) {
      const Vec3 q = path.Position(k * 0.01);
      const Vec3 off = (q - a) - (q - a).dot(u) * u;
      EXPECT_LT(off.norm(), 1e-15) << k;
      EXPECT_GE((q - a).dot(u), -1e-15);       // no overshoot before the start
      EXPECT_LE((q - a).dot(u), 0.1 + 1e-15);  // nor beyond the end
    }
    EXPECT_NEAR(path.length_m(), 0.1, 1e-12);
  }
  // Evenly spaced with reflected ends: uniform speed, s = 0.02 u exactly.
  std::vector<Vec3> even;
  for (int i = 0; i < 6; ++i) even.push_back(a + 0.02 * i * u);
  auto path = BezierPath::Create(even, {}).value();
  for (int k = 0; k <= 50; ++k) {
    EXPECT_NEAR(path.ArcLengthAt(k * 0.1), 0.002 * k, 1e-14);
    EXPECT_NEAR(path.ParameterAt(0.002 * k), k * 0.1, 1e-11);
    EXPECT_NEAR((path.PositionAtArcLength(0.002 * k) - (a + 0.002 * k * u)).norm(), 0, 1e-13);
  }
}

TEST(BezierPathTest, TwoWaypointsAndOne) {
  const Vec3 p0(0, 0, 0), p1(0.3, 0.4, 0);
  for (BezierEnds ends : {BezierEnds::kReflect, BezierEnds::kDuplicate}) {
    auto path = BezierPath::Create({p0, p1}, {Vec3::UnitX(), Vec3::UnitY()}, ends).value();
    EXPECT_EQ(path.num_segments(), 1);
    EXPECT_NEAR(path.length_m(), 0.5, 1e-12);
    EXPECT_NEAR((path.Position(0.5) - Vec3(0.15, 0.2, 0)).norm(), 0, 1e-15);  // symmetric
    EXPECT_NEAR((path.PositionAtArcLength(0.25) - Vec3(0.15, 0.2, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((path.Direction(0.5) - Vec3(1, 1, 0).normalized()).norm(), 0, 1e-15);
  }
  // One waypoint: a point path.
  auto point = BezierPath::Create({p1}, {Vec3(0, 0, 2)}).value();
  EXPECT_EQ(point.num_segments(), 0);
  EXPECT_EQ(point.num_waypoints(), 1);
  EXPECT_EQ(point.length_m(), 0);
  EXPECT_EQ(point.max_parameter(), 0);
  EXPECT_EQ(point.Position(0.7), p1);
  EXPECT_EQ(point.PositionAtArcLength(1.0), p1);
  EXPECT_EQ(point.Direction(0), Vec3::UnitZ());
  EXPECT_EQ(point.Derivative(0), Vec3::Zero());
  // Repeated waypoints: zero-length pieces do not break the arc length.
  auto repeated = BezierPath::Create({p0, p0, p1}, {}).value();
  EXPECT_NEAR(repeated.Position(repeated.ParameterAt(0)).norm(), 0, 1e-15);
  EXPECT_NEAR((repeated.PositionAtArcLength(repeated.length_m()) - p1).norm(), 0, 1e-12);
}

TEST(BezierPathTest, ArcLengthAgreesWithADensePolyline) {
  Rng rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Vec3> p = RandomWalk(rng, 3 + trial);
    auto path = BezierPath::Create(p, {}).value();
    const double polyline = PolylineLength(path, 200000);
    EXPECT_NEAR(path.length_m(), polyline, 1e-9 * (1 + polyline)) << trial;
    for (int k = 0; k <= 20; ++k) {
      const double s = path.length_m() * k / 20;
      const double u = path.ParameterAt(s);
      EXPECT_NEAR(path.ArcLengthAt(u), s, 1e-12) << trial << " " << k;
      EXPECT_GE(u, 0);
      EXPECT_LE(u, path.max_parameter());
    }
    // Monotone in u.
    double prev = -1;
    for (int k = 0; k <= 100; ++k) {
      const double s = path.ArcLengthAt(path.max_parameter() * k / 100);
      EXPECT_GE(s, prev);
      prev = s;
    }
  }
}

TEST(BezierPathTest, FromAReachPlan) {
  ReachGrid g;
  g.nx = 6, g.ny = 4, g.nz = 3;
  g.cell_m = 0.02;
  g.directions_S = {Vec3::UnitX(), Vec3(1, 1, 0).normalized(), Vec3::UnitY()};
  g.cells.assign(g.num_cells(), DirectionSet{});
  for (int c = 0; c < g.num_cells(); ++c) g.cells[c].set(c % 3);
  ReachQuery q;
  q.p_hand_S = g.Centre_S(0, 0, 0);
  q.p_grasp_S = g.Centre_S(5, 3, 2);
  auto plan = PlanReach(g, q, {}, ReachAStarOptions{});
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  auto path = BezierPath::FromPlan(plan.value());
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  ASSERT_EQ(path->num_waypoints(), static_cast<int>(plan->waypoints.size()));
  for (int i = 0; i < path->num_waypoints(); ++i) {
    EXPECT_NEAR((path->Position(i) - plan->waypoints[i].p_S).norm(), 0, 1e-15);
    EXPECT_NEAR((path->Direction(i) - plan->waypoints[i].d_S).norm(), 0, 1e-15);
  }
  // Smoothing the corners never lengthens much beyond the polygon here, and
  // never falls below the straight line between the ends.
  EXPECT_GE(path->length_m(), (q.p_grasp_S - q.p_hand_S).norm() - 1e-12);
  EXPECT_LE(path->length_m(), plan->path_length_m * 1.05);
}

TEST(BezierPathTest, ErrorsNameTheProblem) {
  const auto message = [](const Result<BezierPath>& r) { return r.status().message(); };
  EXPECT_NE(message(BezierPath::Create({}, {})).find("no waypoints"), std::string::npos);
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_NE(message(BezierPath::Create(p, {Vec3::UnitX()})).find("1 directions for 3 waypoints"),
            std::string::npos);
  std::vector<Vec3> bad = p;
  bad[1].y() = std::nan("");
  EXPECT_NE(message(BezierPath::Create(bad, {})).find("waypoint 1 is not finite"),
            std::string::npos);
  EXPECT_NE(message(BezierPath::Create(p, {Vec3::UnitX(), Vec3::Zero(), Vec3::UnitX()}))
                .find("direction 1"),
            std::string::npos);
  // Opposite directions: the interpolated vector would go through zero.
  const auto flip = BezierPath::Create(p, {Vec3::UnitX(), Vec3::UnitX(), -Vec3::UnitX()});
  EXPECT_EQ(flip.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(message(flip).find("waypoints 1 and 2 turn by 180"), std::string::npos)
      << message(flip);
  // 60 degrees a step always passes.
  std::vector<Vec3> turning;
  for (int i = 0; i < 3; ++i)
    turning.emplace_back(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0);
  EXPECT_TRUE(BezierPath::Create(p, turning).ok());
}

}  // namespace
}  // namespace autograsp::planning
