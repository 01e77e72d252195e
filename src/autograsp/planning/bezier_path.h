#pragma once
/// The smooth hand path of paper 000 ("Grab a Mug - Object Detection and Grasp
/// Motion Planning with the Nao Robot", section IV-D): the planner's waypoints
/// become a C1 piecewise cubic Bezier curve by the method of DeRose et al.,
/// the Catmull-Rom spline written as Bezier segments (DeRose and Barsky,
/// "Geometric continuity, shape parameters, and geometric constructions for
/// Catmull-Rom splines"). With waypoints P_0 .. P_(n-1), segment i (from P_i to
/// P_(i+1), 0 <= i < n - 1) has the control points
///   B_0 = P_i,
///   B_1 = P_i + (P_(i+1) - P_(i-1)) / 6,
///   B_2 = P_(i+1) - (P_(i+2) - P_i) / 6,
///   B_3 = P_(i+1),
/// so the curve passes through every waypoint with the tangent
/// (P_(i+1) - P_(i-1)) / 2 per unit parameter at P_i on both sides (C1).
/// The missing neighbours P_(-1) and P_n are made by BezierEnds:
///   kReflect (default): P_(-1) = 2 P_0 - P_1 and P_n = 2 P_(n-1) - P_(n-2),
///     so the end tangents are the end chords (P_1 - P_0, P_(n-1) - P_(n-2));
///   kDuplicate: P_(-1) = P_0 and P_n = P_(n-1), half the end chord.
/// Either way the first inner control point lies on the first chord, so
/// collinear waypoints give a straight path.
///
/// The lower-arm direction is interpolated along the same parameter by the
/// same construction on the waypoints' direction vectors, then normalized.
/// Create refuses directions for which that vector could pass through zero
/// (see Create).
///
/// Parameter u runs from 0 to n - 1, u = i at waypoint i; arc length s from 0
/// to length_m(). Positions in the waypoints' frame (S for ReachAStar's
/// waypoints), m. One waypoint gives a point path (no segments, length 0,
/// every evaluation at that waypoint); none is an error.
#include <array>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/reach_astar.h"

namespace autograsp::planning {

/// How the missing neighbours of the end waypoints are made (file comment).
enum class BezierEnds {
  kReflect,    ///< P_(-1) = 2 P_0 - P_1: end tangent = end chord
  kDuplicate,  ///< P_(-1) = P_0: end tangent = half the end chord
};

/// A C1 cubic Bezier path through waypoints with an interpolated direction.
/// A small copyable value; evaluation does not allocate.
class BezierPath {
 public:
  /// The path through `positions` (m) with `directions` at them (any non-zero
  /// length, normalized here; an empty vector means no directions: Direction()
  /// then returns zero). Errors (kInvalidInput, naming the waypoint): no
  /// positions, directions of a different count, a non-finite or zero vector,
  /// or directions turning so fast that a segment's direction control points
  /// do not all lie in one open hemisphere (about the segment's mean
  /// direction), which is what keeps the interpolated vector away from zero
  /// (the Bezier curve lies in its control points' convex hull). Neighbouring
  /// directions within about 60 degrees always pass.
  static Result<BezierPath> Create(const std::vector<Vec3>& positions,
                                   const std::vector<Vec3>& directions,
                                   BezierEnds ends = BezierEnds::kReflect);
  /// The path through a plan's waypoints (cell centres, d(x)).
  static Result<BezierPath> FromPlan(const ReachPlan& plan, BezierEnds ends = BezierEnds::kReflect);

  int num_waypoints() const { return num_waypoints_; }
  int num_segments() const { return static_cast<int>(segments_.size()); }
  /// The parameter's end, n - 1 (0 for a point path).
  double max_parameter() const { return num_segments(); }
  /// Total arc length, m.
  double length_m() const { return cumulative_m_.empty() ? 0.0 : cumulative_m_.back(); }

  /// Position at parameter u (clamped to [0, n - 1]), m.
  Vec3 Position(double u) const;
  /// dPosition/du at u (clamped), m per unit parameter; at a waypoint the
  /// later segment's (equal to the earlier one's: C1). Zero for a point path.
  Vec3 Derivative(double u) const;
  /// Unit lower-arm direction at u (clamped); zero without directions.
  Vec3 Direction(double u) const;

  /// Arc length from the start to parameter u (clamped), m.
  double ArcLengthAt(double u) const;
  /// The parameter at arc length s (clamped to [0, length_m()]).
  double ParameterAt(double s_m) const;
  Vec3 PositionAtArcLength(double s_m) const { return Position(ParameterAt(s_m)); }
  Vec3 DirectionAtArcLength(double s_m) const { return Direction(ParameterAt(s_m)); }

  /// Segment i's control points B_0 .. B_3 of the position, m.
  const std::array<Vec3, 4>& control_points(int i) const { return segments_[i]; }

 private:
  /// Segment index and local parameter t in [0, 1] of u (clamped).
  int Locate(double u, double* t) const;
  /// Arc length of segment i from t = a to t = b, m (Gauss-Legendre).
  double SegmentLength(int i, double a, double b) const;

  int num_waypoints_ = 0;
  Vec3 point_ = Vec3::Zero();      ///< the single waypoint of a point path
  Vec3 point_dir_ = Vec3::Zero();  ///< its direction
  std::vector<std::array<Vec3, 4>> segments_;
  std::vector<std::array<Vec3, 4>> dir_segments_;  ///< empty without directions
  /// Arc length at the boundaries of kSubdivisions equal pieces of each segment
  /// in parameter, from 0; num_segments * kSubdivisions + 1 entries.
  std::vector<double> cumulative_m_;
  static constexpr int kSubdivisions = 16;
};

}  // namespace autograsp::planning
