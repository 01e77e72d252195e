#pragma once
/// The grid of a reachability map as planners see it (paper 000, "Grab a Mug",
/// section IV-B): a cube at the shoulder split into equal sub-cubes, each with
/// the set of lower-arm directions the hand can have there. Frames: S is the
/// shoulder frame of the arm the map was built for (its origin at the shoulder
/// joints, axes those of the torso at the arm's zero); every position and
/// direction here is in S. A lower-arm direction is the unit vector from the
/// elbow to the wrist.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "autograsp/math/pose.h"

namespace autograsp::planning {

/// A set of direction indices below kMaxDirections, as bits.
struct DirectionSet {
  static constexpr int kMaxDirections = 512;
  std::array<uint64_t, kMaxDirections / 64> bits{};

  bool test(int i) const { return (bits[i >> 6] >> (i & 63)) & 1u; }
  void set(int i) { bits[i >> 6] |= uint64_t{1} << (i & 63); }
  int count() const {
    int n = 0;
    for (uint64_t w : bits) n += __builtin_popcountll(w);
    return n;
  }
  bool empty() const {
    for (uint64_t w : bits)
      if (w) return false;
    return true;
  }
  /// Bitwise or (the union of two shoulder poses' directions, say).
  DirectionSet& operator|=(const DirectionSet& o) {
    for (size_t w = 0; w < bits.size(); ++w) bits[w] |= o.bits[w];
    return *this;
  }
};

/// Cell (i, j, k), 0 <= i < nx, 0 <= j < ny, 0 <= k < nz, is the cube
/// [origin_S + cell_m * (i, j, k), origin_S + cell_m * (i + 1, j + 1, k + 1)];
/// its index is i + nx * (j + ny * k).
struct ReachGrid {
  int nx = 0, ny = 0, nz = 0;
  double cell_m = 0.02;             ///< edge of a sub-cube, m
  Vec3 origin_S = Vec3::Zero();     ///< the corner of cell (0, 0, 0) in S, m
  std::vector<DirectionSet> cells;  ///< per cell, nx * ny * nz of them
  /// The direction each bit of a DirectionSet stands for: unit vectors in S
  /// (the Saff-Kuijlaars spiral points, sphere_directions.h).
  std::vector<Vec3> directions_S;

  int num_cells() const { return nx * ny * nz; }
  int Index(int i, int j, int k) const { return i + nx * (j + ny * k); }
  bool Contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
  }
  /// The centre of cell (i, j, k) in S, m.
  Vec3 Centre_S(int i, int j, int k) const {
    return origin_S + cell_m * Vec3(i + 0.5, j + 0.5, k + 0.5);
  }
  /// The cell holding p_S (in S, m) as (i, j, k); false if p_S is outside the
  /// grid or not finite.
  bool CellOf(const Vec3& p_S, std::array<int, 3>* ijk) const {
    const Vec3 u = (p_S - origin_S) / cell_m;
    if (!u.allFinite()) return false;
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor(u[a]);
      const int n = a == 0 ? nx : a == 1 ? ny : nz;
      if (f < 0 || f >= n) return false;
      (*ijk)[a] = static_cast<int>(f);
    }
    return true;
  }
};

}  // namespace autograsp::planning
