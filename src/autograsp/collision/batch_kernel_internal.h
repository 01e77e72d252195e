#pragma once
/// The batch collision kernel, written once with GCC vector extensions (one
/// configuration per float lane) and compiled twice: with AVX2 + FMA, eight
/// lanes (batch_kernel_avx2.cc, which includes this under a target pragma
/// after every header it needs, so that only the kernel's own functions get
/// the AVX2 target), and for the x86-64 baseline, four lanes in SSE registers
/// (batch_kernel_baseline.cc). The including file defines AG_BATCH_NS (the
/// namespace), AG_BATCH_ENTRY (the entry point's name) and AG_BATCH_LANES (4
/// or 8).
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "autograsp/collision/packed_scene_internal.h"

namespace autograsp::collision {
namespace AG_BATCH_NS {

constexpr int kLanes = AG_BATCH_LANES;
typedef float vf __attribute__((vector_size(4 * AG_BATCH_LANES)));
typedef int vi __attribute__((vector_size(4 * AG_BATCH_LANES)));

inline vf Splat(float x) { return vf{} + x; }
inline vi SplatI(int x) { return vi{} + x; }
inline vf Max0(vf a) { return a > Splat(0) ? a : Splat(0); }
inline vf Abs(vf a) { return a < Splat(0) ? -a : a; }
inline bool Any(vi m) {
  for (int i = 0; i < kLanes; ++i) {
    if (m[i]) return true;
  }
  return false;
}
inline bool All(vi m) {
  for (int i = 0; i < kLanes; ++i) {
    if (!m[i]) return false;
  }
  return true;
}
inline vf Sqrt(vf v) {
#if AG_BATCH_LANES == 8
  return reinterpret_cast<vf>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
#else
  return reinterpret_cast<vf>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#endif
}

/// sin and cos of each lane: reduction by pi/2 in three parts (Cody-Waite),
/// then the Cephes single-precision polynomials on [-pi/4, pi/4]; about 1e-7
/// absolute error for |x| < 100 rad.
inline void SinCos(vf x, vf* s, vf* c) {
  vf jf = x * Splat(0.63661977236758134f);
  jf = jf + (jf >= Splat(0) ? Splat(0.5f) : Splat(-0.5f));
  const vi j = __builtin_convertvector(jf, vi);
  const vf jr = __builtin_convertvector(j, vf);
  const vf y = ((x - jr * Splat(1.5703125f)) - jr * Splat(4.837512969970703125e-4f)) -
               jr * Splat(7.54978995489188216e-8f);
  const vf z = y * y;
  const vf sp =
      ((Splat(-1.9515295891e-4f) * z + Splat(8.3321608736e-3f)) * z + Splat(-1.6666654611e-1f)) *
          z * y +
      y;
  const vf cp = ((Splat(2.443315711809948e-5f) * z + Splat(-1.388731625493765e-3f)) * z +
                 Splat(4.166664568298827e-2f)) *
                    z * z -
                Splat(0.5f) * z + Splat(1.0f);
  const vi quadrant = j & SplatI(3);
  const vi swap = (quadrant & SplatI(1)) != SplatI(0);
  const vf s0 = swap ? cp : sp;
  const vf c0 = swap ? sp : cp;
  *s = ((quadrant & SplatI(2)) != SplatI(0)) ? -s0 : s0;
  *c = (((quadrant + SplatI(1)) & SplatI(2)) != SplatI(0)) ? -c0 : c0;
}

/// Lanes whose sphere (centre x, y, z in B, radius r) meets obstacle o.
inline vi SphereMeets(const PackedObstacle& o, vf x, vf y, vf z, float r) {
  const vf dx = x - Splat(o.c_B[0]), dy = y - Splat(o.c_B[1]), dz = z - Splat(o.c_B[2]);
  const vf px = Splat(o.R_OB[0]) * dx + Splat(o.R_OB[1]) * dy + Splat(o.R_OB[2]) * dz;
  const vf py = Splat(o.R_OB[3]) * dx + Splat(o.R_OB[4]) * dy + Splat(o.R_OB[5]) * dz;
  const vf pz = Splat(o.R_OB[6]) * dx + Splat(o.R_OB[7]) * dy + Splat(o.R_OB[8]) * dz;
  switch (o.kind) {
    case kPackedBox: {
      const vf qx = Max0(Abs(px) - Splat(o.half[0]));
      const vf qy = Max0(Abs(py) - Splat(o.half[1]));
      const vf qz = Max0(Abs(pz) - Splat(o.half[2]));
      return qx * qx + qy * qy + qz * qz < Splat(r * r);
    }
    case kPackedCylinder: {
      const vf dr = Max0(Sqrt(px * px + py * py) - Splat(o.half[0]));
      const vf dh = Max0(Abs(pz) - Splat(o.half[1]));
      return dr * dr + dh * dh < Splat(r * r);
    }
    case kPackedSphere: {
      const float R = o.half[0] + r;
      return px * px + py * py + pz * pz < Splat(R * R);
    }
    case kPackedCapsule: {
      const vf h = Splat(o.half[1]);
      const vf zc = pz > h ? h : (pz < -h ? -h : pz);
      const vf ez = pz - zc;
      const float R = o.half[0] + r;
      return px * px + py * py + ez * ez < Splat(R * R);
    }
  }
  return SplatI(0);
}

inline void Run(const PackedScene& S, const double* q, int n, uint8_t* out) {
  const int dof = S.dof;
  const int nlinks = dof + 1;
  const int nspheres = S.sphere_begin.back();
  // Scratch kept per thread: planners call with a handful of states at a time.
  const int ngroups = S.group_begin.back();
  // Scratch kept per thread (planners call with a handful of states at a
  // time), in one float buffer aligned here by hand: a std::vector of the
  // vector type would be allocated by code compiled for the baseline target,
  // which does not align it for AVX.
  thread_local std::vector<float> scratch;
  const size_t vectors = 3 * static_cast<size_t>(nspheres + nlinks + ngroups) + dof;
  scratch.resize((vectors + 1) * kLanes);
  const uintptr_t raw = reinterpret_cast<uintptr_t>(scratch.data());
  vf* next = reinterpret_cast<vf*>((raw + sizeof(vf) - 1) & ~(uintptr_t{sizeof(vf)} - 1));
  auto take = [&next](size_t count) {
    vf* out = next;
    next += count;
    return out;
  };
  vf* wx = take(nspheres);
  vf* wy = take(nspheres);
  vf* wz = take(nspheres);
  vf* lx = take(nlinks);
  vf* ly = take(nlinks);
  vf* lz = take(nlinks);
  vf* gx = take(ngroups);
  vf* gy = take(ngroups);
  vf* gz = take(ngroups);
  vf* qv = take(dof);
  // Link 0 (fixed in B): its spheres and bounds as splats, made when a self
  // pair first needs them in this call.
  bool root_ready = false;
  auto ready_root = [&]() {
    if (root_ready) return;
    root_ready = true;
    for (int s = 0; s < S.sphere_begin[1]; ++s) {
      wx[s] = Splat(S.sx[s]);
      wy[s] = Splat(S.sy[s]);
      wz[s] = Splat(S.sz[s]);
    }
    for (int g = 0; g < S.group_begin[1]; ++g) {
      gx[g] = Splat(S.gx[g]);
      gy[g] = Splat(S.gy[g]);
      gz[g] = Splat(S.gz[g]);
    }
  };
  lx[0] = Splat(S.bx[0]);
  ly[0] = Splat(S.by[0]);
  lz[0] = Splat(S.bz[0]);
  vi lane;
  for (int l = 0; l < kLanes; ++l) lane[l] = l;
  for (int first = 0; first < n; first += kLanes) {
    const int m = std::min(kLanes, n - first);
    vi hit = SplatI(0);
    for (int j = 0; j < dof; ++j) {
      for (int l = 0; l < kLanes; ++l) {
        const double v = q[static_cast<size_t>(first + std::min(l, m - 1)) * dof + j];
        if (!std::isfinite(v)) {
          hit[l] = -1;
          qv[j][l] = 0;
        } else {
          qv[j][l] = static_cast<float>(v - S.ref[j]);
        }
      }
    }
    const vi done_pad = lane >= SplatI(m);
    vf R[9] = {Splat(1), Splat(0), Splat(0), Splat(0), Splat(1),
               Splat(0), Splat(0), Splat(0), Splat(1)};
    vf t[3] = {Splat(0), Splat(0), Splat(0)};
    for (int k = 1; k <= dof && !All(hit | done_pad); ++k) {
      const float* X = &S.X_prev[(k - 1) * 12];
      vf A[9], tn[3];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          A[r * 3 + c] = R[r * 3] * X[c] + R[r * 3 + 1] * X[3 + c] + R[r * 3 + 2] * X[6 + c];
        tn[r] = R[r * 3] * X[9] + R[r * 3 + 1] * X[10] + R[r * 3 + 2] * X[11] + t[r];
      }
      const float ax = S.axis[(k - 1) * 3], ay = S.axis[(k - 1) * 3 + 1],
                  az = S.axis[(k - 1) * 3 + 2];
      const vf x = qv[k - 1];
      if (S.slide[k - 1]) {
        for (int r = 0; r < 3; ++r) {
          t[r] = tn[r] + (A[r * 3] * ax + A[r * 3 + 1] * ay + A[r * 3 + 2] * az) * x;
          for (int c = 0; c < 3; ++c) R[r * 3 + c] = A[r * 3 + c];
        }
      } else {
        vf sn, cs;
        SinCos(x, &sn, &cs);
        const vf v = Splat(1) - cs;
        // Rodrigues: M = cos I + (1 - cos) a a^T + sin [a]x.
        vf M[9];
        M[0] = cs + v * (ax * ax);
        M[1] = v * (ax * ay) - sn * az;
        M[2] = v * (ax * az) + sn * ay;
        M[3] = v * (ay * ax) + sn * az;
        M[4] = cs + v * (ay * ay);
        M[5] = v * (ay * az) - sn * ax;
        M[6] = v * (az * ax) - sn * ay;
        M[7] = v * (az * ay) + sn * ax;
        M[8] = cs + v * (az * az);
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c)
            R[r * 3 + c] = A[r * 3] * M[c] + A[r * 3 + 1] * M[3 + c] + A[r * 3 + 2] * M[6 + c];
          t[r] = tn[r];
        }
      }
      const int b0 = S.sphere_begin[k], b1 = S.sphere_begin[k + 1];
      if (b0 == b1) continue;
      for (int s = b0; s < b1; ++s) {
        wx[s] = R[0] * S.sx[s] + R[1] * S.sy[s] + R[2] * S.sz[s] + t[0];
        wy[s] = R[3] * S.sx[s] + R[4] * S.sy[s] + R[5] * S.sz[s] + t[1];
        wz[s] = R[6] * S.sx[s] + R[7] * S.sy[s] + R[8] * S.sz[s] + t[2];
      }
      lx[k] = R[0] * S.bx[k] + R[1] * S.by[k] + R[2] * S.bz[k] + t[0];
      ly[k] = R[3] * S.bx[k] + R[4] * S.by[k] + R[5] * S.bz[k] + t[1];
      lz[k] = R[6] * S.bx[k] + R[7] * S.by[k] + R[8] * S.bz[k] + t[2];
      const int g0 = S.group_begin[k], g1 = S.group_begin[k + 1];
      for (int g = g0; g < g1; ++g) {
        gx[g] = R[0] * S.gx[g] + R[1] * S.gy[g] + R[2] * S.gz[g] + t[0];
        gy[g] = R[3] * S.gx[g] + R[4] * S.gy[g] + R[5] * S.gz[g] + t[1];
        gz[g] = R[6] * S.gx[g] + R[7] * S.gy[g] + R[8] * S.gz[g] + t[2];
      }
      // Lanes still open whose spheres (x, y, z, r) come within reach of each other.
      auto near = [&](vf x0, vf y0, vf z0, vf x1, vf y1, vf z1, float reach) {
        const vf dx = x0 - x1, dy = y0 - y1, dz = z0 - z1;
        return (dx * dx + dy * dy + dz * dz < Splat(reach * reach)) & ~(hit | done_pad);
      };
      for (const PackedObstacle& o : S.obstacles) {
        const vf ox = Splat(o.c_B[0]), oy = Splat(o.c_B[1]), oz = Splat(o.c_B[2]);
        if (!Any(near(lx[k], ly[k], lz[k], ox, oy, oz, S.br[k] + o.bound_m))) continue;
        for (int g = g0; g < g1; ++g) {
          const vi open = near(gx[g], gy[g], gz[g], ox, oy, oz, S.gr[g] + o.bound_m);
          if (!Any(open)) continue;
          for (int s = S.group_sphere[g]; s < S.group_sphere[g + 1]; ++s)
            hit |= open & SphereMeets(o, wx[s], wy[s], wz[s], S.sr[s]);
        }
      }
      for (int a : S.partners[k]) {
        if (!Any(near(lx[k], ly[k], lz[k], lx[a], ly[a], lz[a], S.br[k] + S.br[a]))) continue;
        if (a == 0) ready_root();
        for (int g = g0; g < g1; ++g) {
          for (int h = S.group_begin[a]; h < S.group_begin[a + 1]; ++h) {
            const vi open = near(gx[g], gy[g], gz[g], gx[h], gy[h], gz[h], S.gr[g] + S.gr[h]);
            if (!Any(open)) continue;
            for (int s = S.group_sphere[g]; s < S.group_sphere[g + 1]; ++s) {
              for (int u = S.group_sphere[h]; u < S.group_sphere[h + 1]; ++u) {
                const vf ex = wx[s] - wx[u], ey = wy[s] - wy[u], ez = wz[s] - wz[u];
                const float rr = S.sr[s] + S.sr[u];
                hit |= open & (ex * ex + ey * ey + ez * ez < Splat(rr * rr));
              }
            }
          }
        }
      }
    }
    for (int l = 0; l < m; ++l) out[first + l] = hit[l] != 0 ? 1 : 0;
  }
}

}  // namespace AG_BATCH_NS

void AG_BATCH_ENTRY(const PackedScene& scene, const double* q, int n, uint8_t* out) {
  AG_BATCH_NS::Run(scene, q, n, out);
}

}  // namespace autograsp::collision
