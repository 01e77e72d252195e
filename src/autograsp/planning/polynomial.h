#pragma once
/// Helper of planning/: a polynomial of degree <= 3 in a local time u
/// (seconds since the start of its piece), and the quintic minimum-jerk time
/// scaling shared by the Cartesian segments. Installed because
/// lift_over_spline.h holds Cubic pieces; namespace internal: not part of the
/// stable API (docs/api.md).
#include <algorithm>

namespace autograsp::planning::internal {

/// c0 + c1 u + c2 u^2 + c3 u^3, u in s. Units of c_k: [value] / s^k.
struct Cubic {
  double c0 = 0, c1 = 0, c2 = 0, c3 = 0;

  double Value(double u) const { return c0 + u * (c1 + u * (c2 + u * c3)); }
  double D1(double u) const { return c1 + u * (2 * c2 + 3 * c3 * u); }
  double D2(double u) const { return 2 * c2 + 6 * c3 * u; }
  double D3() const { return 6 * c3; }
};

/// Minimum-jerk (quintic) scaling s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on
/// tau = t / T in [0, 1] (clamped), with ds/dt and d2s/dt2 in 1/s and 1/s^2.
/// s, ds and d2s are zero at both ends except s(1) = 1.
struct QuinticScaling {
  double s = 0, ds = 0, dds = 0;
};

inline QuinticScaling EvalQuinticScaling(double t, double duration_s) {
  QuinticScaling q;
  if (duration_s <= 0) {
    q.s = 1;
    return q;
  }
  const double tau = std::clamp(t / duration_s, 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  q.s = t3 * (10 - 15 * tau + 6 * t2);
  q.ds = 30 * t2 * (1 - 2 * tau + t2) / duration_s;
  q.dds = 60 * tau * (1 - 3 * tau + 2 * t2) / (duration_s * duration_s);
  if (t <= 0 || t >= duration_s) q.ds = q.dds = 0;
  return q;
}

/// Peak of ds/dt for the quintic scaling over `duration_s`: 15 / (8 T).
inline double QuinticPeakRate(double duration_s) { return 15.0 / (8.0 * duration_s); }

}  // namespace autograsp::planning::internal
