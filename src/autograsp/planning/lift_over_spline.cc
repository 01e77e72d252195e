#include "autograsp/planning/lift_over_spline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "autograsp/common/check.h"

namespace autograsp::planning {
namespace {

using internal::Cubic;

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// Cubic Hermite on [0, h] from a to b with zero slope at both ends:
/// a + (b - a)(3 tau^2 - 2 tau^3), tau = u / h.
Cubic RestToRest(double a, double b, double h) {
  Cubic c;
  c.c0 = a;
  c.c2 = 3 * (b - a) / (h * h);
  c.c3 = -2 * (b - a) / (h * h * h);
  return c;
}

/// Piece 1 quadratic on [0, h] from rest at a to value m at u = h.
Cubic QuadFromRest(double a, double m, double h) {
  Cubic c;
  c.c0 = a;
  c.c2 = (m - a) / (h * h);
  return c;
}

/// Piece 2 quadratic on [0, h] from value m at u = 0 to rest at b at u = h:
/// b + (m - b)(1 - u / h)^2.
Cubic QuadToRest(double m, double b, double h) {
  Cubic c;
  c.c0 = m;
  c.c1 = -2 * (m - b) / h;
  c.c2 = (m - b) / (h * h);
  return c;
}

Status CheckHeight(const char* name, double h, bool allow_zero) {
  if (!std::isfinite(h) || h < 0 || (!allow_zero && h == 0)) {
    return InvalidInput(std::string("LiftOverSpline: ") + name + " must be " +
                        (allow_zero ? ">= 0" : "> 0") + " m, got " + Num(h));
  }
  return Status::Ok();
}

}  // namespace

Status LiftOverSplineOptions::Check() const {
  if (!std::isfinite(k1) || k1 < 0.5) {
    return InvalidInput(
        "LiftOverSplineOptions: k1 must be >= 0.5 (paper eq. 11: below 0.5 the "
        "object's bottom would be lower than the obstacle's top), got " +
        Num(k1));
  }
  if (!std::isfinite(k2) || k2 < 0.5) {
    return InvalidInput(
        "LiftOverSplineOptions: k2 must be >= 0.5 (paper eq. 12: below 0.5 the "
        "object would end inside the target pad), got " +
        Num(k2));
  }
  if (!std::isfinite(duration_s) || duration_s <= 0) {
    return InvalidInput("LiftOverSplineOptions: duration_s must be > 0 s, got " + Num(duration_s));
  }
  return Status::Ok();
}

Result<LiftOverSpline> LiftOverSpline::Create(const Vec3& p_object, double h_object_m,
                                              const Vec3& p_obstacle, double h_obstacle_m,
                                              const Vec3& p_target, double h_target_m,
                                              const LiftOverSplineOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!p_object.allFinite() || !p_obstacle.allFinite() || !p_target.allFinite()) {
    return InvalidInput("LiftOverSpline: p_object, p_obstacle and p_target must be finite");
  }
  AG_RETURN_IF_ERROR(CheckHeight("h_object_m", h_object_m, /*allow_zero=*/false));
  AG_RETURN_IF_ERROR(CheckHeight("h_obstacle_m", h_obstacle_m, /*allow_zero=*/true));
  AG_RETURN_IF_ERROR(CheckHeight("h_target_m", h_target_m, /*allow_zero=*/true));

  LiftOverSpline s;
  s.options_ = options;
  s.duration_s_ = options.duration_s;
  s.h_object_ = h_object_m;
  s.midpoint_clearance_ = (options.k1 - 0.5) * (h_object_m + h_obstacle_m);

  const double h = options.duration_s / 2;
  const Vec3 p0 = p_object;  // eq. 10
  // eq. 11 (vertical): obstacle centre + K1 (h_obj + h_obst).
  Vec3 pm(p_obstacle.x(), p_obstacle.y(),
          p_obstacle.z() + options.k1 * (h_object_m + h_obstacle_m));
  // eq. 12 (vertical): pad top + K2 h_obj.
  const Vec3 p1(p_target.x(), p_target.y(),
                p_target.z() + h_target_m / 2 + options.k2 * h_object_m);
  if (options.horizontal == HorizontalClosure::kC1Midpoint) {
    pm.head<2>() = (p0.head<2>() + p1.head<2>()) / 2;
  }
  s.via_points_ = {p0, pm, p1};

  // Vertical (our z = paper y): rest-to-rest cubic Hermite on each piece
  // (eq. 8-9 cubic; eq. 10, 11, 12 values; eq. 13, 14, 15 zero slopes).
  s.poly_[0][2] = RestToRest(p0.z(), pm.z(), h);
  s.poly_[1][2] = RestToRest(pm.z(), p1.z(), h);
  // Horizontal (our x, y = paper x, z): quadratics from / to rest (eq. 13, 14)
  // meeting at pm at t = h. With kC1Midpoint pm is the midpoint, where the two
  // quadratics' slopes agree ((x1 - x0) / h), so this is the C1 closure too.
  for (int axis = 0; axis < 2; ++axis) {
    s.poly_[0][axis] = QuadFromRest(p0[axis], pm[axis], h);
    s.poly_[1][axis] = QuadToRest(pm[axis], p1[axis], h);
  }
  return s;
}

int LiftOverSpline::Piece(double t, double* u) const {
  const double h = duration_s_ / 2;
  t = std::clamp(t, 0.0, duration_s_);
  if (t < h) {
    *u = t;
    return 0;
  }
  *u = t - h;
  return 1;
}

Vec3 LiftOverSpline::Position(double t) const {
  double u = 0;
  const int k = Piece(t, &u);
  return Vec3(poly_[k][0].Value(u), poly_[k][1].Value(u), poly_[k][2].Value(u));
}

Vec3 LiftOverSpline::Velocity(double t) const {
  if (t <= 0 || t >= duration_s_) return Vec3::Zero();
  double u = 0;
  const int k = Piece(t, &u);
  return Vec3(poly_[k][0].D1(u), poly_[k][1].D1(u), poly_[k][2].D1(u));
}

Vec3 LiftOverSpline::Acceleration(double t) const {
  if (t < 0 || t > duration_s_) return Vec3::Zero();
  double u = 0;
  const int k = Piece(t, &u);
  return Vec3(poly_[k][0].D2(u), poly_[k][1].D2(u), poly_[k][2].D2(u));
}

Vec3 LiftOverSpline::Jerk(double t) const {
  if (t < 0 || t > duration_s_) return Vec3::Zero();
  double u = 0;
  const int k = Piece(t, &u);
  return Vec3(poly_[k][0].D3(), poly_[k][1].D3(), poly_[k][2].D3());
}

Vec3 LiftOverSpline::midpoint_velocity_jump() const {
  const double h = duration_s_ / 2;
  Vec3 jump;
  for (int axis = 0; axis < 3; ++axis) {
    jump[axis] = poly_[1][axis].D1(0) - poly_[0][axis].D1(h);
  }
  return jump;
}

double LiftOverSpline::MinClearance(const ObstacleBox& obstacle, double object_radius_m,
                                    int num_samples) const {
  if (num_samples < 2) {
    throw UsageError("LiftOverSpline::MinClearance: num_samples must be >= 2, got " +
                     std::to_string(num_samples));
  }
  const double top = obstacle.p_T_center.z() + obstacle.height_m / 2;
  const double c = std::cos(obstacle.yaw_rad), s = std::sin(obstacle.yaw_rad);
  double min_gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_samples; ++i) {
    const double t = duration_s_ * i / (num_samples - 1);
    const Vec3 p = Position(t);
    // Object centre in the obstacle's footprint frame (rotated by -yaw).
    const double dx = p.x() - obstacle.p_T_center.x(), dy = p.y() - obstacle.p_T_center.y();
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    // Distance from the centre to the rectangle (0 inside).
    const double ex = std::max(0.0, std::abs(lx) - obstacle.half_extents_m.x());
    const double ey = std::max(0.0, std::abs(ly) - obstacle.half_extents_m.y());
    if (std::hypot(ex, ey) > object_radius_m) continue;
    min_gap = std::min(min_gap, (p.z() - h_object_ / 2) - top);
  }
  return min_gap;
}

}  // namespace autograsp::planning
