#include "autograsp/planning/bezier_path.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace autograsp::planning {
namespace {

std::string VecText(const Vec3& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

Vec3 Bezier(const std::array<Vec3, 4>& b, double t) {
  const double s = 1 - t;
  return s * s * s * b[0] + 3 * s * s * t * b[1] + 3 * s * t * t * b[2] + t * t * t * b[3];
}

Vec3 BezierDerivative(const std::array<Vec3, 4>& b, double t) {
  const double s = 1 - t;
  return 3 * (s * s * (b[1] - b[0]) + 2 * s * t * (b[2] - b[1]) + t * t * (b[3] - b[2]));
}

/// The DeRose-Barsky control points of the segment P_i -> P_(i+1) of the
/// sequence p extended by `ends` (file comment of bezier_path.h).
std::vector<std::array<Vec3, 4>> CatmullRomSegments(const std::vector<Vec3>& p, BezierEnds ends) {
  const int n = static_cast<int>(p.size());
  const auto at = [&](int i) -> Vec3 {
    if (i < 0) return ends == BezierEnds::kReflect ? Vec3(2 * p[0] - p[1]) : p[0];
    if (i >= n) return ends == BezierEnds::kReflect ? Vec3(2 * p[n - 1] - p[n - 2]) : p[n - 1];
    return p[i];
  };
  std::vector<std::array<Vec3, 4>> segments;
  segments.reserve(n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    segments.push_back(
        {p[i], p[i] + (at(i + 1) - at(i - 1)) / 6, p[i + 1] - (at(i + 2) - at(i)) / 6, p[i + 1]});
  }
  return segments;
}

// Gauss-Legendre, 5 points on [-1, 1].
constexpr double kGlX[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                            0.9061798459386640};
constexpr double kGlW[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                            0.2369268850561891, 0.2369268850561891};

}  // namespace

Result<BezierPath> BezierPath::Create(const std::vector<Vec3>& positions,
                                      const std::vector<Vec3>& directions, BezierEnds ends) {
  if (positions.empty()) return InvalidInput("BezierPath: no waypoints");
  if (!directions.empty() && directions.size() != positions.size()) {
    return InvalidInput("BezierPath: " + std::to_string(directions.size()) + " directions for " +
                        std::to_string(positions.size()) + " waypoints");
  }
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!positions[i].allFinite()) {
      return InvalidInput("BezierPath: waypoint " + std::to_string(i) +
                          " is not finite: " + VecText(positions[i]));
    }
  }
  std::vector<Vec3> dirs(directions.size());
  for (size_t i = 0; i < directions.size(); ++i) {
    const double norm = directions[i].norm();
    if (!directions[i].allFinite() || !(norm > 1e-12)) {
      return InvalidInput("BezierPath: direction " + std::to_string(i) +
                          " must be finite and non-zero, got " + VecText(directions[i]));
    }
    dirs[i] = directions[i] / norm;
  }

  BezierPath path;
  path.num_waypoints_ = static_cast<int>(positions.size());
  if (positions.size() == 1) {
    path.point_ = positions[0];
    if (!dirs.empty()) path.point_dir_ = dirs[0];
    path.cumulative_m_ = {0.0};
    return path;
  }
  path.segments_ = CatmullRomSegments(positions, ends);
  if (!dirs.empty()) {
    path.dir_segments_ = CatmullRomSegments(dirs, ends);
    for (size_t i = 0; i < path.dir_segments_.size(); ++i) {
      const Vec3 mean = dirs[i] + dirs[i + 1];
      bool ok = mean.norm() > 1e-9;
      for (const Vec3& b : path.dir_segments_[i]) ok = ok && b.dot(mean) > 0;
      if (!ok) {
        return InvalidInput(
            "BezierPath: the directions at waypoints " + std::to_string(i) + " and " +
            std::to_string(i + 1) + " turn by " +
            std::to_string(std::acos(std::clamp(dirs[i].dot(dirs[i + 1]), -1.0, 1.0)) * 180 /
                           3.14159265358979323846) +
            " deg: the interpolated direction could pass through zero");
      }
    }
  }
  const int K = kSubdivisions;
  path.cumulative_m_.reserve(path.segments_.size() * K + 1);
  path.cumulative_m_.push_back(0.0);
  for (int i = 0; i < path.num_segments(); ++i) {
    for (int p = 0; p < K; ++p) {
      path.cumulative_m_.push_back(
          path.cumulative_m_.back() +
          path.SegmentLength(i, static_cast<double>(p) / K, static_cast<double>(p + 1) / K));
    }
  }
  return path;
}

Result<BezierPath> BezierPath::FromPlan(const ReachPlan& plan, BezierEnds ends) {
  std::vector<Vec3> p, d;
  p.reserve(plan.waypoints.size());
  d.reserve(plan.waypoints.size());
  for (const ReachWaypoint& w : plan.waypoints) {
    p.push_back(w.p_S);
    d.push_back(w.d_S);
  }
  return Create(p, d, ends);
}

int BezierPath::Locate(double u, double* t) const {
  const int n = num_segments();
  u = std::clamp(std::isnan(u) ? 0.0 : u, 0.0, static_cast<double>(n));
  const int i = std::min(static_cast<int>(std::floor(u)), n - 1);
  *t = u - i;
  return i;
}

Vec3 BezierPath::Position(double u) const {
  if (segments_.empty()) return point_;
  double t;
  const int i = Locate(u, &t);
  return Bezier(segments_[i], t);
}

Vec3 BezierPath::Derivative(double u) const {
  if (segments_.empty()) return Vec3::Zero();
  double t;
  const int i = Locate(u, &t);
  return BezierDerivative(segments_[i], t);
}

Vec3 BezierPath::Direction(double u) const {
  if (segments_.empty()) return point_dir_;
  if (dir_segments_.empty()) return Vec3::Zero();
  double t;
  const int i = Locate(u, &t);
  return Bezier(dir_segments_[i], t).normalized();
}

double BezierPath::SegmentLength(int i, double a, double b) const {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0;
  for (int k = 0; k < 5; ++k)
    sum += kGlW[k] * BezierDerivative(segments_[i], mid + half * kGlX[k]).norm();
  return half * sum;
}

double BezierPath::ArcLengthAt(double u) const {
  if (segments_.empty()) return 0;
  double t;
  const int i = Locate(u, &t);
  const int p = std::min(static_cast<int>(t * kSubdivisions), kSubdivisions - 1);
  return cumulative_m_[i * kSubdivisions + p] +
         SegmentLength(i, static_cast<double>(p) / kSubdivisions, t);
}

double BezierPath::ParameterAt(double s_m) const {
  if (segments_.empty()) return 0;
  const double s = std::clamp(std::isnan(s_m) ? 0.0 : s_m, 0.0, length_m());
  // The piece [cumulative_[j], cumulative_[j + 1]] holding s.
  const auto it = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), s);
  const int j = std::clamp(static_cast<int>(it - cumulative_m_.begin()) - 1, 0,
                           static_cast<int>(cumulative_m_.size()) - 2);
  const int i = j / kSubdivisions;
  const double a = static_cast<double>(j % kSubdivisions) / kSubdivisions;
  const double b = a + 1.0 / kSubdivisions;
  const double s0 = cumulative_m_[j], s1 = cumulative_m_[j + 1];
  if (!(s1 > s0)) return i + a;  // a piece of zero length (repeated waypoints)
  // Newton on s0 + length(a, t) = s, kept inside [a, b], from the linear guess.
  double t = a + (b - a) * (s - s0) / (s1 - s0);
  for (int iter = 0; iter < 12; ++iter) {
    const double f = s0 + SegmentLength(i, a, t) - s;
    if (std::abs(f) < 1e-13) break;
    const double speed = BezierDerivative(segments_[i], t).norm();
    if (!(speed > 1e-12)) break;
    t = std::clamp(t - f / speed, a, b);
  }
  return i + t;
}

}  // namespace autograsp::planning
