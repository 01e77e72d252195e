// Local pose search (paper 000, Sec. III-B): round-robin DOFs with 8x8 image-translation blocks.
#include "autograsp/perception/contour/cns_local_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "autograsp/common/timer.h"
#include "autograsp/perception/contour/cns_response.h"
#include "autograsp/perception/contour/cns_search_internal.h"

namespace autograsp::perception {
namespace {

struct View {
  const CameraIntrinsics* K = nullptr;
  const CnsImage* cns = nullptr;
  Pose X_CL = Pose::Identity();  // left camera frame in this camera
};

struct Search {
  const TriangleMesh* mesh = nullptr;
  const EdgeLut* lut = nullptr;
  std::array<View, 2> views;
  RasterOptions raster;
  bool use_simd = true;
  int evaluations = 0;

  // The contour of X_LO in view `c`; empty if no point is inside the image.
  Result<Contour> ContourIn(int c, const Pose& X_LO) const {
    const View& v = views[c];
    return internal::ResponseContour(*mesh, *lut, *v.K, v.X_CL * X_LO, raster);
  }

  Result<double> Score(const Pose& X_LO) {
    ++evaluations;
    double sum = 0;
    for (int c = 0; c < 2; ++c) {
      auto contour = ContourIn(c, X_LO);
      if (!contour.ok()) return contour.status();
      if (contour->size() > 0) sum += ContourResponse(*views[c].cns, *contour, 0, 0);
    }
    return 0.5 * sum;
  }

  // The response windows of both images: the responses of the contour
  // shifted by -w/2 + [0, w) px in u and v, index dy * w + dx, w a multiple
  // of 8, tiled with 16x16 (or 8x8) blocks; all 0 for a camera without
  // contour points in its image.
  Result<std::array<std::vector<double>, 2>> Window(const Pose& X_LO, int w) {
    ++evaluations;
    std::array<std::vector<double>, 2> window;
    const int tile = w % 16 == 0 ? 16 : 8;
    for (int c = 0; c < 2; ++c) {
      window[c].assign(static_cast<size_t>(w) * w, 0.0);
      auto contour = ContourIn(c, X_LO);
      if (!contour.ok()) return contour.status();
      if (contour->size() == 0) continue;
      internal::AddResponseWindow(*views[c].cns, *contour, -w / 2, -w / 2, w, w, tile, 1.0,
                                  use_simd, window[c].data());
    }
    return window;
  }
};

// The stereo window: the mean of both images' windows at equal shifts (exact
// for a parallel rig: a rotation about the left camera centre moves the
// object's image by about the same amount in both cameras).
std::vector<double> Combine(const std::array<std::vector<double>, 2>& win, int w) {
  std::vector<double> out(static_cast<size_t>(w) * w);
  for (size_t i = 0; i < out.size(); ++i) out[i] = 0.5 * (win[0][i] + win[1][i]);
  return out;
}

// The maximum of window `b` (w x w, shifts -w/2 + [0, w)) refined to sub-pixel
// accuracy by a parabola along u and along v: the shift (du, dv), px.
void WindowPeak(const std::vector<double>& b, int w, int best_i, double* du, double* dv);

// Vertex offset of a parabola through (-1, a), (0, b), (1, c) with b the maximum; 0 if flat.
double ParabolaPeak(double a, double b, double c) {
  const double den = a - 2 * b + c;
  if (!(den < 0)) return 0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

void WindowPeak(const std::vector<double>& b, int w, int best_i, double* du, double* dv) {
  const int mx = best_i % w, my = best_i / w;
  *du = mx - w / 2;
  *dv = my - w / 2;
  if (mx > 0 && mx < w - 1) *du += ParabolaPeak(b[best_i - 1], b[best_i], b[best_i + 1]);
  if (my > 0 && my < w - 1) *dv += ParabolaPeak(b[best_i - w], b[best_i], b[best_i + w]);
}

int ArgMax(const std::vector<double>& b) {
  return static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
}

using internal::ShiftInImage;

enum Dof { kDepth = 0, kRotX = 1, kRotY = 2, kRotZ = 3 };

Pose ApplyDof(const Pose& X_LO, const Vec3& c_O, int dof, double step) {
  if (dof == kDepth) {
    const Vec3 dir = (X_LO * c_O).normalized();
    return Translation(dir * step) * X_LO;
  }
  const Mat3 R = dof == kRotX ? RotX(step) : dof == kRotY ? RotY(step) : RotZ(step);
  return X_LO * Translation(c_O) * Pose(R) * Translation(-c_O);
}

Status CheckView(const CameraIntrinsics& K, const CnsImage& cns, const char* name) {
  if (!(K.K(0, 0) > 0) || !(K.K(1, 1) > 0) || !std::isfinite(K.K(0, 0)) ||
      !std::isfinite(K.K(1, 1))) {
    return InvalidInput(std::string("RefinePose: ") + name + " camera: fx and fy must be > 0");
  }
  if (K.width != cns.width || K.height != cns.height || cns.width <= 0 || cns.height <= 0) {
    return InvalidInput(std::string("RefinePose: ") + name + " camera is " +
                        std::to_string(K.width) + "x" + std::to_string(K.height) +
                        " but its CNS image is " + std::to_string(cns.width) + "x" +
                        std::to_string(cns.height) + " (both must match and be non-empty)");
  }
  return Status::Ok();
}

Status CheckInputs(const TriangleMesh& mesh, const EdgeLut& lut, const CameraIntrinsics& left,
                   const CameraIntrinsics& right, const Pose& X_LR, const CnsImage& cns_left,
                   const CnsImage& cns_right, const Pose& X_LO) {
  if (mesh.vertices.empty()) return InvalidInput("RefinePose: the mesh has no vertices");
  if (!lut.Matches(mesh))
    return InvalidInput("RefinePose: the edge LUT was built for another mesh");
  AG_RETURN_IF_ERROR(CheckView(left, cns_left, "left"));
  AG_RETURN_IF_ERROR(CheckView(right, cns_right, "right"));
  if (!IsFinite(X_LR)) return InvalidInput("RefinePose: X_LR is not finite");
  if (!IsFinite(X_LO)) return InvalidInput("RefinePose: the initial X_LO is not finite");
  return Status::Ok();
}

Search MakeSearch(const TriangleMesh& mesh, const EdgeLut& lut, const CameraIntrinsics& left,
                  const CameraIntrinsics& right, const Pose& X_LR, const CnsImage& cns_left,
                  const CnsImage& cns_right, const RasterOptions& raster, bool use_simd) {
  Search s;
  s.mesh = &mesh;
  s.lut = &lut;
  s.views[0] = {&left, &cns_left, Pose::Identity()};
  s.views[1] = {&right, &cns_right, X_LR.inverse()};
  s.raster = raster;
  s.use_simd = use_simd;
  return s;
}

}  // namespace

Status LocalSearchOptions::Check() const {
  if (max_rounds < 1 || max_rounds > 10000) {
    return InvalidInput("LocalSearchOptions.max_rounds must be in [1, 10000], got " +
                        std::to_string(max_rounds));
  }
  if (!(target_step_px > 0) || !(target_step_px <= 50)) {
    return InvalidInput("LocalSearchOptions.target_step_px must be in (0, 50] px, got " +
                        std::to_string(target_step_px));
  }
  if (!(min_step_fraction > 0) || !(min_step_fraction <= 1)) {
    return InvalidInput("LocalSearchOptions.min_step_fraction must be in (0, 1], got " +
                        std::to_string(min_step_fraction));
  }
  if (block_px < 8 || block_px > 64 || block_px % 8 != 0) {
    return InvalidInput("LocalSearchOptions.block_px must be 8, 16, ..., 64, got " +
                        std::to_string(block_px));
  }
  if (initial_window_px < 0 || initial_window_px > 128 || initial_window_px % 8 != 0) {
    return InvalidInput("LocalSearchOptions.initial_window_px must be 0 or 8, 16, ..., 128, got " +
                        std::to_string(initial_window_px));
  }
  if (!(max_step_growth >= 1) || !(max_step_growth <= 64)) {
    return InvalidInput("LocalSearchOptions.max_step_growth must be in [1, 64], got " +
                        std::to_string(max_step_growth));
  }
  if (max_restarts < 0 || max_restarts > 100) {
    return InvalidInput("LocalSearchOptions.max_restarts must be in [0, 100], got " +
                        std::to_string(max_restarts));
  }
  if (!(restart_min_gain >= 0) || !std::isfinite(restart_min_gain)) {
    return InvalidInput("LocalSearchOptions.restart_min_gain must be finite and >= 0");
  }
  AG_RETURN_IF_ERROR(raster.Check());
  if (!raster.skip_outside_image) {
    return InvalidInput(
        "LocalSearchOptions.raster.skip_outside_image must be true (responses are looked up "
        "inside the image)");
  }
  return Status::Ok();
}

Result<double> StereoContourScore(const TriangleMesh& mesh, const EdgeLut& lut,
                                  const CameraIntrinsics& left, const CameraIntrinsics& right,
                                  const Pose& X_LR, const CnsImage& cns_left,
                                  const CnsImage& cns_right, const Pose& X_LO,
                                  const RasterOptions& raster) {
  AG_RETURN_IF_ERROR(raster.Check());
  AG_RETURN_IF_ERROR(CheckInputs(mesh, lut, left, right, X_LR, cns_left, cns_right, X_LO));
  Search s = MakeSearch(mesh, lut, left, right, X_LR, cns_left, cns_right, raster, true);
  return s.Score(X_LO);
}

Result<LocalSearchResult> RefinePose(const TriangleMesh& mesh, const EdgeLut& lut,
                                     const CameraIntrinsics& left, const CameraIntrinsics& right,
                                     const Pose& X_LR, const CnsImage& cns_left,
                                     const CnsImage& cns_right, const Pose& X_LO_initial,
                                     const LocalSearchOptions& options) {
  WallTimer timer;
  AG_RETURN_IF_ERROR(options.Check());
  AG_RETURN_IF_ERROR(CheckInputs(mesh, lut, left, right, X_LR, cns_left, cns_right, X_LO_initial));
  Search s = MakeSearch(mesh, lut, left, right, X_LR, cns_left, cns_right, options.raster,
                        options.use_simd);

  // Object centre (bounding-box centre, frame O) and radius about it.
  Vec3 c_O;
  double radius = 0;
  internal::CentreAndRadius(mesh, &c_O, &radius);
  const double depth = (X_LO_initial * c_O).z();
  if (!(depth > 0)) {
    return InvalidInput(
        "RefinePose: the initial object centre is not in front of the left camera "
        "(z_L = " +
        std::to_string(depth) + " m)");
  }
  // Steps moving the contour by ~target_step_px: an outline point at radius r
  // moves by f r dz / z^2 for a depth change dz and by f r da / z for a rotation da.
  const double f = left.K(0, 0);
  const double px = options.target_step_px;
  std::vector<int> dofs = {kDepth, kRotX, kRotY};
  if (options.refine_z_rotation) dofs.push_back(kRotZ);
  std::array<double, 4> base_step{};
  base_step[kDepth] = px * depth * depth / (f * radius);
  base_step[kRotX] = base_step[kRotY] = base_step[kRotZ] = px * depth / (f * radius);
  std::array<double, 4> scale{1, 1, 1, 1};

  LocalSearchResult result;
  Pose X = X_LO_initial;
  auto s0 = s.Score(X);
  if (!s0.ok()) return s0.status();
  double score = *s0;
  result.initial_score = score;

  // Coarse image translation first (as after the global search's 64 x 48
  // response patches): the best shift within the initial window.
  if (options.initial_window_px > 0) {
    auto win = s.Window(X, options.initial_window_px);
    if (!win.ok()) return win.status();
    const auto b = Combine(*win, options.initial_window_px);
    double du = 0, dv = 0;
    WindowPeak(b, options.initial_window_px, ArgMax(b), &du, &dv);
    const Pose X_new = ShiftInImage(X, c_O, left, du, dv);
    auto s_new = s.Score(X_new);
    if (!s_new.ok()) return s_new.status();
    if (*s_new > score) {
      X = X_new;
      score = *s_new;
    }
  }
  int restarts = 0;
  double score_at_restart = -1;
  for (int round = 0; round < options.max_rounds; ++round) {
    bool any_active = false;
    for (int dof : dofs) {
      if (scale[dof] < options.min_step_fraction) continue;
      any_active = true;
      const double step = scale[dof] * base_step[dof];
      const std::array<Pose, 3> cand = {X, ApplyDof(X, c_O, dof, step),
                                        ApplyDof(X, c_O, dof, -step)};
      int best_c = 0, best_i = 0;
      double best = -1;
      std::array<std::vector<double>, 3> blocks;
      for (int c = 0; c < 3; ++c) {
        auto win = s.Window(cand[c], options.block_px);
        if (!win.ok()) return win.status();
        blocks[c] = Combine(*win, options.block_px);
        const int i = ArgMax(blocks[c]);
        if (blocks[c][i] > best) {
          best = blocks[c][i];
          best_c = c;
          best_i = i;
        }
      }
      double du = 0, dv = 0;
      WindowPeak(blocks[best_c], options.block_px, best_i, &du, &dv);
      // Sub-step refinement along the DOF: a parabola through the three
      // candidates' responses at the best shift when the unchanged DOF wins.
      Pose base = cand[best_c];
      if (best_c == 0) {
        const double t = ParabolaPeak(blocks[2][best_i], blocks[0][best_i], blocks[1][best_i]);
        if (t != 0) base = ApplyDof(X, c_O, dof, t * step);
      }
      const Pose X_new = ShiftInImage(base, c_O, left, du, dv);
      if (!((X_new * c_O).z() > 0)) {
        scale[dof] *= 0.5;
        continue;
      }
      auto s_new = s.Score(X_new);
      if (!s_new.ok()) return s_new.status();
      if (*s_new > score) {
        X = X_new;
        score = *s_new;
        ++result.accepted_steps;
        // A DOF step that won may grow back; when the unchanged DOF won, only
        // a (near) zero image shift says that the step overshoots.
        if (best_c != 0) {
          scale[dof] = std::min(options.max_step_growth, 2 * scale[dof]);
        } else if (std::hypot(du, dv) < 0.5) {
          scale[dof] *= 0.5;
        }
      } else {
        scale[dof] *= 0.5;
      }
    }
    result.rounds = round + 1;
    if (!any_active) {
      // Converged at this step size: restart with full steps while a restart
      // still improves the score (escapes shallow local maxima).
      if (restarts < options.max_restarts && score > score_at_restart + options.restart_min_gain) {
        ++restarts;
        score_at_restart = score;
        scale = {1, 1, 1, 1};
        continue;
      }
      result.converged = true;
      break;
    }
  }
  if (!result.converged) {
    result.converged = std::all_of(dofs.begin(), dofs.end(),
                                   [&](int d) { return scale[d] < options.min_step_fraction; });
  }
  result.X_LO = X;
  result.score = score;
  result.evaluations = s.evaluations;
  result.elapsed_ms = timer.ElapsedMs();
  return result;
}

}  // namespace autograsp::perception
