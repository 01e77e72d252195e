// Global search heuristic (paper 000, Sec. III-C): response patches along
// central rays with the symmetric model, then handle rotation, then refinement.
#include "autograsp/perception/cns_global_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "autograsp/common/timer.h"
#include "autograsp/perception/cns_response.h"
#include "autograsp/perception/cns_search_internal.h"

namespace autograsp::perception {
namespace {

Status CheckCamera(const CameraIntrinsics& K, const char* name) {
  if (!(K.K(0, 0) > 0) || !(K.K(1, 1) > 0) || !std::isfinite(K.K(0, 0)) ||
      !std::isfinite(K.K(1, 1))) {
    return InvalidInput(std::string("CnsGlobalSearch: ") + name + " camera: fx, fy must be > 0");
  }
  if (K.width <= 0 || K.height <= 0) {
    return InvalidInput(std::string("CnsGlobalSearch: ") + name +
                        " camera: the image size must be set");
  }
  return Status::Ok();
}

Status CheckPair(const StereoRig& rig, const CnsImage& l, const CnsImage& r) {
  if (l.width != rig.left.width || l.height != rig.left.height || r.width != rig.right.width ||
      r.height != rig.right.height) {
    return InvalidInput("CnsGlobalSearch: CNS images " + std::to_string(l.width) + "x" +
                        std::to_string(l.height) + " and " + std::to_string(r.width) + "x" +
                        std::to_string(r.height) + " do not match the rig's cameras " +
                        std::to_string(rig.left.width) + "x" + std::to_string(rig.left.height));
  }
  return Status::Ok();
}

// An orientation R_LO with z_O along up_L (x_O any perpendicular, fixed).
Mat3 UprightRotation(const Vec3& up_L) {
  const Vec3 z = up_L.normalized();
  Vec3 x = Vec3::UnitX() - z * z.x();
  if (x.norm() < 1e-3) x = Vec3::UnitY() - z * z.y();
  x.normalize();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Pose RotateAboutZ(const Pose& X_LO, const Vec3& c_O, double angle) {
  return X_LO * Translation(c_O) * Pose(RotZ(angle)) * Translation(-c_O);
}

}  // namespace

Result<CnsObjectModel> CnsObjectModel::Build(TriangleMesh full,
                                             const std::string& asymmetric_label) {
  auto sym = MeshWithoutLabel(full, asymmetric_label);
  if (!sym.ok()) return sym.status();
  auto full_lut = EdgeLut::Build(full);
  if (!full_lut.ok()) return full_lut.status();
  auto sym_lut = EdgeLut::Build(*sym);
  if (!sym_lut.ok()) return sym_lut.status();
  CnsObjectModel m;
  double sym_radius = 0;
  internal::CentreAndRadius(*sym, &m.centre_O, &sym_radius);
  for (const auto& v : full.vertices) m.radius_m = std::max(m.radius_m, (v - m.centre_O).norm());
  m.full = std::move(full);
  m.symmetric = std::move(sym).value();
  m.full_lut = std::move(full_lut).value();
  m.symmetric_lut = std::move(sym_lut).value();
  return m;
}

RasterOptions GlobalSearchOptions::DefaultCoarseRaster() {
  RasterOptions r;
  r.point_spacing_px = 4;  // at half resolution: 8 px of the full image
  return r;
}

LocalSearchOptions GlobalSearchOptions::DefaultSymmetricRefine() {
  LocalSearchOptions o;
  o.raster.point_spacing_px = 3;
  o.refine_z_rotation = false;
  o.initial_window_px = 16;
  o.max_restarts = 1;
  return o;
}

LocalSearchOptions GlobalSearchOptions::DefaultFullRefine() {
  LocalSearchOptions o;
  o.raster.point_spacing_px = 2;
  o.max_restarts = 2;
  return o;
}

RasterOptions GlobalSearchOptions::DefaultVerifyRaster() {
  RasterOptions r;
  r.point_spacing_px = 2;
  r.remove_hidden = true;
  // Points outside the image count, as zeros: a mug mostly outside the image
  // must not score high on its few visible points.
  r.skip_outside_image = false;
  return r;
}

Status GlobalSearchOptions::Check() const {
  const auto patch_ok = [](int p) { return p >= 16 && p <= 256 && p % 16 == 0; };
  if (!patch_ok(patch_width_px) || !patch_ok(patch_height_px)) {
    return InvalidInput("GlobalSearchOptions.patch_width_px/patch_height_px must be 16, 32, ..., " +
                        std::string("256, got ") + std::to_string(patch_width_px) + " x " +
                        std::to_string(patch_height_px));
  }
  if (coarse_scale != 1 && coarse_scale != 2) {
    return InvalidInput("GlobalSearchOptions.coarse_scale must be 1 or 2, got " +
                        std::to_string(coarse_scale));
  }
  if (!(min_distance_m > 0) || !(max_distance_m >= min_distance_m) ||
      !std::isfinite(max_distance_m)) {
    return InvalidInput(
        "GlobalSearchOptions: need 0 < min_distance_m <= max_distance_m (finite), got " +
        std::to_string(min_distance_m) + ", " + std::to_string(max_distance_m));
  }
  if (distance_steps < 1 || distance_steps > 64) {
    return InvalidInput("GlobalSearchOptions.distance_steps must be in [1, 64], got " +
                        std::to_string(distance_steps));
  }
  if (max_candidates < 1 || max_candidates > 64) {
    return InvalidInput("GlobalSearchOptions.max_candidates must be in [1, 64], got " +
                        std::to_string(max_candidates));
  }
  if (max_full_candidates < 1 || max_full_candidates > max_candidates) {
    return InvalidInput("GlobalSearchOptions.max_full_candidates must be in [1, max_candidates], got " +
                        std::to_string(max_full_candidates));
  }
  if (!(candidate_separation_m >= 0) || !std::isfinite(candidate_separation_m)) {
    return InvalidInput("GlobalSearchOptions.candidate_separation_m must be finite and >= 0");
  }
  if (!(min_coarse_score >= 0) || !std::isfinite(min_coarse_score)) {
    return InvalidInput("GlobalSearchOptions.min_coarse_score must be finite and >= 0");
  }
  if (yaw_hypotheses < 1 || yaw_hypotheses > 360) {
    return InvalidInput("GlobalSearchOptions.yaw_hypotheses must be in [1, 360], got " +
                        std::to_string(yaw_hypotheses));
  }
  AG_RETURN_IF_ERROR(coarse_raster.Check());
  AG_RETURN_IF_ERROR(verify_raster.Check());
  if (!coarse_raster.skip_outside_image) {
    return InvalidInput("GlobalSearchOptions.coarse_raster.skip_outside_image must be true");
  }
  if (symmetric_refine.refine_z_rotation) {
    return InvalidInput(
        "GlobalSearchOptions.symmetric_refine.refine_z_rotation must be false (the symmetric "
        "model has no handle angle)");
  }
  AG_RETURN_IF_ERROR(symmetric_refine.Check());
  return full_refine.Check();
}

Result<CnsGlobalSearch> CnsGlobalSearch::Create(const CnsObjectModel* model, const StereoRig& rig,
                                                const GlobalSearchOptions& options) {
  if (model == nullptr) return InvalidInput("CnsGlobalSearch: no object model");
  AG_RETURN_IF_ERROR(options.Check());
  AG_RETURN_IF_ERROR(CheckCamera(rig.left, "left"));
  AG_RETURN_IF_ERROR(CheckCamera(rig.right, "right"));
  if (!IsFinite(rig.X_LR)) return InvalidInput("CnsGlobalSearch: X_LR is not finite");
  CnsGlobalSearch s;
  s.model_ = model;
  s.rig_ = rig;
  s.options_ = options;
  return s;
}

int CnsGlobalSearch::num_patches() const {
  const int cols = (rig_.left.width + options_.patch_width_px - 1) / options_.patch_width_px;
  const int rows = (rig_.left.height + options_.patch_height_px - 1) / options_.patch_height_px;
  return cols * rows;
}

void CnsGlobalSearch::Reset() {
  peaks_.clear();
  patches_searched_ = 0;
  coarse_contours_ = 0;
  coarse_ms_ = 0;
}

Status CnsGlobalSearch::SearchPatches(const CnsImage& cns_left, const CnsImage& cns_right,
                                      const Vec3& up_L, int first, int count) {
  WallTimer timer;
  AG_RETURN_IF_ERROR(CheckPair(rig_, cns_left, cns_right));
  if (!up_L.allFinite() || up_L.norm() < 1e-9) {
    return InvalidInput("CnsGlobalSearch: up_L must be a finite non-zero vector");
  }
  const CnsObjectModel& m = *model_;
  const Mat3 R_LO = UprightRotation(up_L);
  const Pose X_RL = rig_.X_LR.inverse();
  const int pw = options_.patch_width_px, ph = options_.patch_height_px;
  const int cols = (rig_.left.width + pw - 1) / pw;
  const double fx = rig_.left.K(0, 0), fy = rig_.left.K(1, 1);
  const double cx = rig_.left.K(0, 2), cy = rig_.left.K(1, 2);
  // The coarse resolution: images, cameras and the shift window.
  const int scale = options_.coarse_scale;
  CnsImage half_l, half_r;
  std::array<const CnsImage*, 2> cns = {&cns_left, &cns_right};
  std::array<CameraIntrinsics, 2> K = {rig_.left, rig_.right};
  if (scale == 2) {
    half_l = HalveCnsImage(cns_left);
    half_r = HalveCnsImage(cns_right);
    cns = {&half_l, &half_r};
    for (auto& k : K) {
      // Pixel centres: u_half = (u + 0.5) / 2 - 0.5.
      k.K(0, 0) *= 0.5;
      k.K(1, 1) *= 0.5;
      k.K(0, 1) *= 0.5;
      k.K(0, 2) = 0.5 * (k.K(0, 2) + 0.5) - 0.5;
      k.K(1, 2) = 0.5 * (k.K(1, 2) + 0.5) - 0.5;
      k.width /= 2;
      k.height /= 2;
    }
  }
  const int ww = pw / scale, wh = ph / scale;  // shift window, coarse px
  const int tile = (ww % 16 == 0 && wh % 16 == 0) ? 16 : 8;
  const int end = std::min(num_patches(), first + std::max(0, count));
  std::vector<double> window(static_cast<size_t>(ww) * wh);
  for (int p = std::max(0, first); p < end; ++p) {
    // The patch's centre pixel and its ray in the left camera.
    const double u = (p % cols) * pw + 0.5 * pw, v = (p / cols) * ph + 0.5 * ph;
    const Vec3 ray = Vec3((u - cx) / fx, (v - cy) / fy, 1.0).normalized();
    for (int k = 0; k < options_.distance_steps; ++k) {
      const double f = options_.distance_steps == 1 ? 0.5 : k / (options_.distance_steps - 1.0);
      const double inv = (1 - f) / options_.min_distance_m + f / options_.max_distance_m;
      const Vec3 c_L = ray / inv;
      const Pose X_LO = MakePose(R_LO, c_L - R_LO * m.centre_O);
      ++coarse_contours_;
      std::fill(window.begin(), window.end(), 0.0);
      for (int c = 0; c < 2; ++c) {
        auto contour = internal::ResponseContour(m.symmetric, m.symmetric_lut, K[c],
                                                 c == 0 ? X_LO : X_RL * X_LO,
                                                 options_.coarse_raster);
        if (!contour.ok()) return contour.status();
        if (contour->size() == 0) continue;
        // Shifts -ww/2 + [0, ww) x -wh/2 + [0, wh) in tile x tile blocks.
        for (int ty = 0; ty < wh; ty += tile) {
          for (int tx = 0; tx < ww; tx += tile) {
            if (tile == 16) {
              const auto b = ContourResponse16x16(*cns[c], *contour, tx - ww / 2, ty - wh / 2,
                                                  options_.use_simd);
              for (int i = 0; i < 256; ++i) {
                window[static_cast<size_t>(ty + i / 16) * ww + tx + i % 16] += 0.5 * b[i];
              }
            } else {
              const auto b = ContourResponse8x8(*cns[c], *contour, tx - ww / 2, ty - wh / 2,
                                                options_.use_simd);
              for (int i = 0; i < 64; ++i) {
                window[static_cast<size_t>(ty + i / 8) * ww + tx + i % 8] += 0.5 * b[i];
              }
            }
          }
        }
      }
      const int best = static_cast<int>(std::max_element(window.begin(), window.end()) -
                                        window.begin());
      const double du = scale * (best % ww - ww / 2), dv = scale * (best / ww - wh / 2);
      peaks_.push_back(
          {internal::ShiftInImage(X_LO, m.centre_O, rig_.left, du, dv), window[best]});
    }
    ++patches_searched_;
  }
  coarse_ms_ += timer.ElapsedMs();
  return Status::Ok();
}

Result<GlobalSearchResult> CnsGlobalSearch::Refine(const CnsImage& cns_left,
                                                   const CnsImage& cns_right) {
  WallTimer timer;
  AG_RETURN_IF_ERROR(CheckPair(rig_, cns_left, cns_right));
  const CnsObjectModel& m = *model_;
  const Pose X_RL = rig_.X_LR.inverse();
  // Step 2: the best distinct peaks.
  std::vector<Peak> sorted = peaks_;
  std::sort(sorted.begin(), sorted.end(),
            [](const Peak& a, const Peak& b) { return a.score > b.score; });
  std::vector<Peak> chosen;
  for (const Peak& p : sorted) {
    if (p.score < options_.min_coarse_score) break;
    const Vec3 c = p.X_LO * m.centre_O;
    const bool near_better = std::any_of(chosen.begin(), chosen.end(), [&](const Peak& q) {
      return (q.X_LO * m.centre_O - c).norm() < options_.candidate_separation_m;
    });
    if (near_better) continue;
    chosen.push_back(p);
    if (static_cast<int>(chosen.size()) >= options_.max_candidates) break;
  }
  if (chosen.empty()) {
    return NotFound("CnsGlobalSearch: no coarse peak reached " +
                    std::to_string(options_.min_coarse_score) + " in " +
                    std::to_string(patches_searched_) + " patches");
  }
  GlobalSearchResult result;
  // Step 2: the symmetric refinement of every chosen peak.
  std::vector<std::pair<GlobalSearchCandidate, Pose>> symmetric;  // candidate, symmetric pose
  WallTimer stage;
  for (const Peak& p : chosen) {
    GlobalSearchCandidate cand;
    cand.coarse_score = p.score;
    auto sym = RefinePose(m.symmetric, m.symmetric_lut, rig_.left, rig_.right, rig_.X_LR, cns_left,
                          cns_right, p.X_LO, options_.symmetric_refine);
    if (!sym.ok()) return sym.status();
    cand.symmetric_score = sym->score;
    symmetric.emplace_back(cand, sym->X_LO);
  }
  std::stable_sort(symmetric.begin(), symmetric.end(), [](const auto& a, const auto& b) {
    return a.first.symmetric_score > b.first.symmetric_score;
  });
  if (static_cast<int>(symmetric.size()) > options_.max_full_candidates) {
    symmetric.resize(options_.max_full_candidates);
  }
  result.symmetric_ms = stage.ElapsedMs();
  for (auto& [cand, X_sym] : symmetric) {
    stage.Reset();
    // Step 3: the handle's rotation about the (symmetric) z axis. Points
    // hidden behind the symmetric body (a z-buffer of it, the same for every
    // rotation) are left out, so that a handle turned away from the cameras
    // can win over one put on background edges.
    std::array<DepthBuffer, 2> body;
    const std::array<Pose, 2> X_CL = {Pose::Identity(), X_RL};
    for (int c = 0; c < 2; ++c) {
      const CameraIntrinsics& K = c == 0 ? rig_.left : rig_.right;
      const Pose X_CO = X_CL[c] * X_sym;
      const Vec3 p = X_CO * m.centre_O;
      if (!(p.z() > m.radius_m)) continue;  // the camera is inside the bounding sphere
      const double r_px = K.K(0, 0) * m.radius_m / (p.z() - m.radius_m) + 2;
      const double u = K.K(0, 0) * p.x() / p.z() + K.K(0, 2);
      const double v = K.K(1, 1) * p.y() / p.z() + K.K(1, 2);
      const int u0 = std::max(0, static_cast<int>(u - r_px));
      const int v0 = std::max(0, static_cast<int>(v - r_px));
      const int u1 = std::min(K.width - 1, static_cast<int>(u + r_px));
      const int v1 = std::min(K.height - 1, static_cast<int>(v + r_px));
      if (u1 < u0 || v1 < v0) continue;
      auto buf = RenderDepthBuffer(m.symmetric, K, X_CO, u0, v0, u1 - u0 + 1, v1 - v0 + 1,
                                   options_.verify_raster.min_depth_m);
      if (!buf.ok()) return buf.status();
      body[c] = std::move(buf).value();
    }
    Pose best_yaw = X_sym;
    double best_score = -1;
    for (int k = 0; k < options_.yaw_hypotheses; ++k) {
      const Pose X = RotateAboutZ(X_sym, m.centre_O, 2 * M_PI * k / options_.yaw_hypotheses);
      double score = 0;
      for (int c = 0; c < 2; ++c) {
        auto raster = RasterizeContour(m.full, m.full_lut, c == 0 ? rig_.left : rig_.right,
                                       X_CL[c] * X, options_.symmetric_refine.raster);
        if (!raster.ok()) return raster.status();
        std::vector<MeshContourPoint> pts = std::move(raster).value();
        RemoveHiddenPoints(body[c], options_.verify_raster.hidden_tolerance_m, &pts);
        auto contour = internal::ToResponseContour(pts);
        if (!contour.ok()) return contour.status();
        if (contour->size() > 0) {
          score += 0.5 * ContourResponse(c == 0 ? cns_left : cns_right, *contour, 0, 0);
        }
      }
      if (score > best_score) {
        best_score = score;
        best_yaw = X;
      }
    }
    result.yaw_ms += stage.ElapsedMs();
    stage.Reset();
    // Step 4: the full model.
    auto full = RefinePose(m.full, m.full_lut, rig_.left, rig_.right, rig_.X_LR, cns_left,
                           cns_right, best_yaw, options_.full_refine);
    if (!full.ok()) return full.status();
    cand.X_LO = full->X_LO;
    cand.refined_score = full->score;
    // Step 5: verification with hidden-line removal.
    auto verified = StereoContourScore(m.full, m.full_lut, rig_.left, rig_.right, rig_.X_LR,
                                       cns_left, cns_right, cand.X_LO, options_.verify_raster);
    if (!verified.ok()) return verified.status();
    cand.score = *verified;
    result.full_ms += stage.ElapsedMs();
    result.candidates.push_back(cand);
  }
  std::sort(result.candidates.begin(), result.candidates.end(),
            [](const GlobalSearchCandidate& a, const GlobalSearchCandidate& b) {
              return a.score > b.score;
            });
  result.best = result.candidates.front();
  result.patches = patches_searched_;
  result.coarse_contours = coarse_contours_;
  result.coarse_ms = coarse_ms_;
  result.refine_ms = timer.ElapsedMs();
  return result;
}

Result<GlobalSearchResult> GlobalSearch(const CnsObjectModel& model, const StereoRig& rig,
                                        const CnsImage& cns_left, const CnsImage& cns_right,
                                        const Vec3& up_L, const GlobalSearchOptions& options) {
  auto search = CnsGlobalSearch::Create(&model, rig, options);
  if (!search.ok()) return search.status();
  AG_RETURN_IF_ERROR(search->SearchPatches(cns_left, cns_right, up_L, 0, search->num_patches()));
  return search->Refine(cns_left, cns_right);
}

}  // namespace autograsp::perception
