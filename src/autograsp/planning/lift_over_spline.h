#pragma once
/// The obstacle-avoidance spline of paper 002 ("Deep learning-based 3D path
/// planning for a 7-DOF manipulator", section 3.4, eq. 8-15): the carried
/// object's reference point moves from its start over an obstacle onto a
/// target pad in t_opr = duration_s, vertical coordinate cubic and horizontal
/// coordinates quadratic on each half [0, t_opr/2) and [t_opr/2, t_opr].
///
/// Frames. All positions are in the table frame T (metres): z is the table
/// normal, up; x, y lie in the table plane. The paper's table frame has y up;
/// its (x, y, z) maps to ours as paper x -> our x, paper z -> our y, paper y
/// (up) -> our z. So the paper's cubic "y(t)" is our z(t), and its quadratics
/// x(t), z(t) are our x(t), y(t).
///
/// Reference points. Every p_* is the centre of the item (centre of its
/// bounding box: what the paper's HSV + stereo pipeline measures), and h_* is
/// the item's full height along z. So the top of an item is p.z + h / 2 and the
/// carried object's bottom is z(t) - h_object / 2.
///
/// Reading of eq. 10-12 (vertical, in our z):
///  - eq. 10: z(0) = p_object.z.
///  - eq. 11: z(t_opr/2) = p_obstacle.z + K1 (h_object + h_obstacle). With
///    centre points the object's bottom then clears the obstacle's top by
///    (K1 - 1/2)(h_object + h_obstacle): K1 = 1/2 is exactly touching, which is
///    why the paper requires K1 >= 1/2. (midpoint_clearance_m().)
///  - eq. 12: the paper writes h_trg + K2 h_obj in eq. 12 but y_trg + K2 h_obj
///    in its text. In the paper's frame the table surface is y = 0, so a pad
///    of thickness h_trg lying on it has its top at y = h_trg; we read eq. 12 as
///    "pad top + K2 h_object": z(t_opr) = p_target.z + h_target / 2 + K2 h_object.
///    The object's bottom then ends (K2 - 1/2) h_object above the pad's top:
///    K2 = 1/2 sets it down exactly on the pad. This equals eq. 12 literally for
///    a pad resting on the table, and the text's version up to h_target / 2.
///  - horizontal via points are the items' centres: (x, y) of p_object at 0,
///    of p_obstacle at t_opr/2, of p_target at t_opr.
///
/// Counting unknowns and equations (h = t_opr / 2, pieces 1 and 2 of eq. 8-9):
///  - eq. 9 defines P(t_opr/2) by piece 2 only, so eq. 11 and eq. 15 read
///    literally constrain piece 2 only, and piece 1 is under-determined. We
///    close it with continuity at the midpoint: piece 1 also reaches the eq. 11
///    via point, and its vertical slope is also zero there.
///  - vertical z: 8 unknowns (alpha, beta, gamma, delta per piece); equations
///    z(0), z'(0) (10, 13); z(h-) = z(h+) = z_mid (11 + C0); z'(h-) = z'(h+) = 0
///    (15 + C1); z(t_opr), z'(t_opr) (12, 14): 8. Unique: each piece is the cubic
///    Hermite z_a + (z_b - z_a)(3 tau^2 - 2 tau^3). z is C1; z'' jumps at h.
///  - horizontal x (and y): 6 unknowns (a, b, c per piece); equations x(0),
///    x'(0), x(h-) = x(h+) = x_obst, x(t_opr), x'(t_opr): 6. Unique, but then
///    x' jumps at h by 2 (x_obj - 2 x_obst + x_trg) / h, which is zero only when
///    the obstacle is horizontally midway between object and target. Asking for
///    C1 as well would be a 7th equation (over-determined). Two closures:
///      kPaperViaPoint (default): the 6 equations above; passes exactly over
///        the obstacle centre at h; velocity jump midpoint_velocity_jump().
///      kC1Midpoint: keep x(0), x'(0), x(t_opr), x'(t_opr) and add C0 + C1 at h,
///        dropping x(h) = x_obst. Then x(h) = (x_obj + x_trg) / 2 and the
///        horizontal path is the straight line object -> target with a
///        bang-bang acceleration profile; the vertical peak (eq. 11 height) is
///        over the horizontal midpoint, not the obstacle: check MinClearance().
///
/// Time t is in seconds from the start of the spline, clamped to [0, t_opr].
#include <Eigen/Core>
#include <array>
#include <limits>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/polynomial.h"

namespace autograsp::planning {

/// How the horizontal quadratics are closed at the midpoint (see file comment).
enum class HorizontalClosure {
  kPaperViaPoint,  ///< passes over the obstacle centre at t_opr/2; x' may jump there
  kC1Midpoint,     ///< C1 everywhere; horizontal midpoint is (p_object + p_target)/2
};

/// Options of LiftOverSpline::Create.
struct LiftOverSplineOptions {
  /// Spacing multiplier over the obstacle (eq. 11), >= 0.5 (paper); 0.5 = touching.
  double k1 = 0.6;
  /// Spacing multiplier over the target (eq. 12), >= 0.5 (paper); 0.5 = set down.
  double k2 = 0.6;
  /// Total operation time t_opr, s; must be set > 0.
  double duration_s = 0.0;
  /// Closure of the horizontal quadratics at t_opr/2.
  HorizontalClosure horizontal = HorizontalClosure::kPaperViaPoint;

  /// kInvalidInput (naming the field and value) unless k1, k2 >= 0.5 and
  /// duration_s > 0, all finite.
  Status Check() const;
};

/// An obstacle as an upright box on the table, for clearance checks: centre
/// p_T_center (m, frame T), half extents along its own x, y (m), full height
/// (m), yaw of its x axis about T's z (rad).
struct ObstacleBox {
  Vec3 p_T_center = Vec3::Zero();
  Eigen::Vector2d half_extents_m = Eigen::Vector2d::Zero();
  double height_m = 0.0;
  double yaw_rad = 0.0;
};

/// The eq. 8-15 spline of the carried object's centre, in frame T. A small
/// copyable value; evaluation is allocation-free.
class LiftOverSpline {
 public:
  /// Builds the spline through the three via points (see file comment for the
  /// reading of eq. 10-12 and the closure). p_* are item centres in T (m), h_*
  /// full heights (m): h_object > 0, h_obstacle >= 0, h_target >= 0.
  /// Errors: kInvalidInput for bad options (options.Check()), non-finite
  /// positions or negative / non-positive heights; the message names the field.
  static Result<LiftOverSpline> Create(const Vec3& p_object, double h_object_m,
                                       const Vec3& p_obstacle, double h_obstacle_m,
                                       const Vec3& p_target, double h_target_m,
                                       const LiftOverSplineOptions& options);

  /// Position of the object's centre p_TO(t), m, frame T; t in s (clamped).
  Vec3 Position(double t) const;
  /// Velocity dp_TO/dt, m/s, frame T. At t = t_opr/2 the second piece is used
  /// (eq. 9); zero for t outside (0, t_opr).
  Vec3 Velocity(double t) const;
  /// Acceleration, m/s^2, frame T (second piece at t_opr/2; zero outside).
  Vec3 Acceleration(double t) const;
  /// Third derivative, m/s^3, frame T: constant on each piece; zero in x, y.
  Vec3 Jerk(double t) const;

  /// t_opr, s.
  double duration_s() const { return duration_s_; }
  /// The via points of eq. 10, 11, 12 (m, frame T), at t = 0, t_opr/2, t_opr.
  /// With kC1Midpoint the middle one's x, y is the path's actual midpoint
  /// (p_object + p_target)/2, not the obstacle's.
  const std::array<Vec3, 3>& via_points() const { return via_points_; }
  /// Height of the carried object, m (for its bottom: z(t) - h / 2).
  double object_height_m() const { return h_object_; }
  /// Designed vertical gap between the object's bottom and the obstacle's top
  /// at t_opr/2: (K1 - 1/2)(h_object + h_obstacle), m; >= 0 for K1 >= 0.5.
  double midpoint_clearance_m() const { return midpoint_clearance_; }
  /// Velocity(t_opr/2+) - Velocity(t_opr/2-), m/s, frame T. z is always 0;
  /// x, y are 2 (p_object - 2 p_obstacle + p_target) / h with kPaperViaPoint
  /// and 0 with kC1Midpoint.
  Vec3 midpoint_velocity_jump() const;
  /// The options it was built with.
  const LiftOverSplineOptions& options() const { return options_; }

  /// Minimum over `num_samples` uniform samples of t in [0, t_opr] (both ends
  /// included) of the vertical gap, m, between the object's bottom
  /// (z(t) - h_object / 2) and the obstacle's top (centre z + height / 2),
  /// taken only at samples where the object's footprint (a disc of radius
  /// object_radius_m about its centre) overlaps the obstacle's footprint
  /// rectangle. Negative means the boxes intersect. +infinity if the path
  /// never passes over the obstacle. num_samples >= 2 (else UsageError).
  double MinClearance(const ObstacleBox& obstacle, double object_radius_m,
                      int num_samples = 2001) const;

 private:
  LiftOverSpline() = default;
  /// Piece index (0 or 1) and local time u (s) for a clamped t.
  int Piece(double t, double* u) const;

  double duration_s_ = 0;
  double h_object_ = 0;
  double midpoint_clearance_ = 0;
  LiftOverSplineOptions options_;
  std::array<Vec3, 3> via_points_;
  /// poly_[piece][axis] in local time u = t - piece * t_opr / 2.
  std::array<std::array<internal::Cubic, 3>, 2> poly_;
};

}  // namespace autograsp::planning
