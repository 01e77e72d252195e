// Global search heuristic (paper 000, Sec. III-C): response patches along
// central rays with the symmetric model, then handle rotation, then refinement.
#include "autograsp/perception/contour/cns_global_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "autograsp/common/timer.h"
#include "autograsp/perception/contour/cns_response.h"
#include "autograsp/perception/contour/cns_search_internal.h"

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

// Indices of the best `count` local maxima of the circular score list
// `scores` (best first), each at least separation_deg from better ones; the
// overall best always first.
std::vector<int> BestYaws(const std::vector<double>& scores, int count, double separation_deg) {
  const int n = static_cast<int>(scores.size());
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a] > scores[b]; });
  std::vector<int> out;
  for (int k : order) {
    if (static_cast<int>(out.size()) >= count) break;
    const bool is_max =
        n < 3 || (scores[k] >= scores[(k + 1) % n] && scores[k] >= scores[(k + n - 1) % n]);
    if (!out.empty() && !is_max) continue;
    const bool near = std::any_of(out.begin(), out.end(), [&](int j) {
      const int d = std::abs(j - k);
      return std::min(d, n - d) * 360.0 / n < separation_deg;
    });
    if (!near) out.push_back(k);
  }
  return out;
}

}  // namespace

bool IsPlausiblePose(const CnsObjectModel& model, const GlobalSearchOptions& options,
                     const Pose& X_LO, const Vec3& up_L) {
  const double cos_tilt = X_LO.linear().col(2).dot(up_L.normalized());
  const double tilt_deg = std::acos(std::clamp(cos_tilt, -1.0, 1.0)) * 180 / M_PI;
  const double distance_m = (X_LO * model.centre_O).norm();
  return tilt_deg <= options.max_tilt_deg && distance_m >= 0.75 * options.min_distance_m &&
         distance_m <= 1.25 * options.max_distance_m;
}

Result<CnsObjectModel> CnsObjectModel::Build(TriangleMesh full,
                                             const std::string& asymmetric_label) {
  auto sym = MeshWithoutLabel(full, asymmetric_label);
  if (!sym.ok()) return sym.status();
  auto full_lut = EdgeLut::Build(full);
  if (!full_lut.ok()) return full_lut.status();
  auto sym_lut = EdgeLut::Build(*sym);
  if (!sym_lut.ok()) return sym_lut.status();
  auto asym = MeshWithOnlyLabel(full, asymmetric_label);
  if (!asym.ok()) return asym.status();
  auto asym_lut = EdgeLut::Build(*asym);
  if (!asym_lut.ok()) return asym_lut.status();
  CnsObjectModel m;
  double sym_radius = 0;
  internal::CentreAndRadius(*sym, &m.centre_O, &sym_radius);
  for (const auto& v : full.vertices) m.radius_m = std::max(m.radius_m, (v - m.centre_O).norm());
  m.full = std::move(full);
  m.symmetric = std::move(sym).value();
  m.full_lut = std::move(full_lut).value();
  m.symmetric_lut = std::move(sym_lut).value();
  m.asymmetric = std::move(asym).value();
  m.asymmetric_lut = std::move(asym_lut).value();
  return m;
}

RasterOptions GlobalSearchOptions::DefaultCoarseRaster() {
  RasterOptions r;
  r.normal_angles = false;  // only unit normals are read
  r.point_spacing_px = 2;   // at quarter resolution: 8 px of the full image
  r.skip_outside_image = false;
  return r;
}

LocalSearchOptions GlobalSearchOptions::DefaultSymmetricRefine() {
  LocalSearchOptions o;
  o.raster.point_spacing_px = 3;
  o.raster.normal_angles = false;
  o.refine_z_rotation = false;
  o.initial_window_px = 16;
  o.max_restarts = 1;
  // Only has to bring the pose into the full refinement's basin: stop at a
  // quarter (not an eighth) of the first steps.
  o.min_step_fraction = 0.25;
  return o;
}

LocalSearchOptions GlobalSearchOptions::DefaultFullRefine() {
  LocalSearchOptions o;
  o.raster.point_spacing_px = 2;
  o.raster.normal_angles = false;
  o.max_restarts = 2;
  return o;
}

RasterOptions GlobalSearchOptions::DefaultVerifyRaster() {
  RasterOptions r;
  r.normal_angles = false;
  r.point_spacing_px = 2;
  r.remove_hidden = true;
  // Points outside the image count, as zeros: a mug mostly outside the image
  // must not score high on its few visible points.
  r.skip_outside_image = false;
  return r;
}

VerifyRefineOptions GlobalSearchOptions::DefaultVerifyRefine() { return VerifyRefineOptions{}; }

Status GlobalSearchOptions::Check() const {
  const auto patch_ok = [](int p) { return p >= 16 && p <= 256 && p % 16 == 0; };
  if (!patch_ok(patch_width_px) || !patch_ok(patch_height_px)) {
    return InvalidInput("GlobalSearchOptions.patch_width_px/patch_height_px must be 16, 32, ..., " +
                        std::string("256, got ") + std::to_string(patch_width_px) + " x " +
                        std::to_string(patch_height_px));
  }
  if (coarse_scale != 1 && coarse_scale != 2 && coarse_scale != 4) {
    return InvalidInput("GlobalSearchOptions.coarse_scale must be 1, 2 or 4, got " +
                        std::to_string(coarse_scale));
  }
  if (!(min_distance_m > 0) || !(max_distance_m >= min_distance_m) ||
      !std::isfinite(max_distance_m)) {
    return InvalidInput(
        "GlobalSearchOptions: need 0 < min_distance_m <= max_distance_m (finite), got " +
        std::to_string(min_distance_m) + ", " + std::to_string(max_distance_m));
  }
  if (distance_bisections < 0 || distance_bisections > 8) {
    return InvalidInput("GlobalSearchOptions.distance_bisections must be in [0, 8], got " +
                        std::to_string(distance_bisections));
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
    return InvalidInput(
        "GlobalSearchOptions.max_full_candidates must be in [1, max_candidates], got " +
        std::to_string(max_full_candidates));
  }
  if (!(candidate_separation_m >= 0) || !std::isfinite(candidate_separation_m)) {
    return InvalidInput("GlobalSearchOptions.candidate_separation_m must be finite and >= 0");
  }
  if (!(min_coarse_score >= 0) || !std::isfinite(min_coarse_score)) {
    return InvalidInput("GlobalSearchOptions.min_coarse_score must be finite and >= 0");
  }
  AG_RETURN_IF_ERROR(verify_score.Check());
  if (!(max_tilt_deg > 0 && max_tilt_deg <= 180)) {
    return InvalidInput("GlobalSearchOptions.max_tilt_deg must be in (0, 180]");
  }
  if (right_checks < 0 || right_checks > 64) {
    return InvalidInput("GlobalSearchOptions.right_checks must be in [0, 64], got " +
                        std::to_string(right_checks));
  }
  if (yaw_verify_hypotheses < 1 || yaw_verify_hypotheses > yaw_hypotheses) {
    return InvalidInput("GlobalSearchOptions.yaw_verify_hypotheses must be in [1, yaw_hypotheses]");
  }
  if (!(yaw_verify_separation_deg >= 0) || !(yaw_verify_separation_deg <= 180)) {
    return InvalidInput("GlobalSearchOptions.yaw_verify_separation_deg must be in [0, 180]");
  }
  if (yaw_hypotheses < 1 || yaw_hypotheses > 360) {
    return InvalidInput("GlobalSearchOptions.yaw_hypotheses must be in [1, 360], got " +
                        std::to_string(yaw_hypotheses));
  }
  AG_RETURN_IF_ERROR(coarse_raster.Check());
  AG_RETURN_IF_ERROR(verify_raster.Check());
  AG_RETURN_IF_ERROR(verify_refine.Check());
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
  up_L_ = up_L.normalized();
  const Mat3 R_LO = UprightRotation(up_L);
  const Pose X_RL = rig_.X_LR.inverse();
  const int pw = options_.patch_width_px, ph = options_.patch_height_px;
  const int cols = (rig_.left.width + pw - 1) / pw;
  const double fx = rig_.left.K(0, 0), fy = rig_.left.K(1, 1);
  const double cx = rig_.left.K(0, 2), cy = rig_.left.K(1, 2);
  // The coarse resolution: images, cameras and the shift window.
  const int scale = options_.coarse_scale;
  std::array<CnsImage, 2> scaled;
  std::array<const CnsImage*, 2> cns = {&cns_left, &cns_right};
  std::array<CameraIntrinsics, 2> K = {rig_.left, rig_.right};
  for (int level = 1; level < scale; level *= 2) {
    for (int c = 0; c < 2; ++c) {
      scaled[c] = HalveCnsImage(*cns[c]);
      cns[c] = &scaled[c];
      // Pixel centres: u_half = (u + 0.5) / 2 - 0.5.
      CameraIntrinsics& k = K[c];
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
  // 16x16 blocks where they cost less than 8x8 blocks covering the window:
  // one 16x16 block costs about 2.4 8x8 ones (BM_ContourResponse16x16 against
  // BM_ContourResponse8x8), so a 16x12 window takes one 16x16 block, not four.
  const auto blocks = [](int n, int t) { return (n + t - 1) / t; };
  const int tile = 2.4 * blocks(ww, 16) * blocks(wh, 16) <= blocks(ww, 8) * blocks(wh, 8) ? 16 : 8;
  // Tiles cover the window rounded up to whole tiles; only [0, ww) x [0, wh) counts.
  const int tw = (ww + tile - 1) / tile * tile, th = (wh + tile - 1) / tile * tile;
  const int end = std::min(num_patches(), first + std::max(0, count));
  std::vector<double> window(static_cast<size_t>(tw) * th);
  // The contour at the middle distance (in inverse distance) of each ray is
  // rasterized once per camera; the other distances scale it about the
  // object centre's image by the ratio of its depths (exact for the centre,
  // ignoring the small change of perspective across the object's depth).
  const double inv_ref = 0.5 / options_.min_distance_m + 0.5 / options_.max_distance_m;
  RasterOptions ref_raster = options_.coarse_raster;
  ref_raster.skip_outside_image = false;
  const std::array<Pose, 2> X_CL = {Pose::Identity(), X_RL};
  std::vector<std::pair<double, int>> maxima;  // (left response, shift index)
  for (int p = std::max(0, first); p < end; ++p) {
    // The patch's centre pixel and its ray in the left camera.
    const double u = (p % cols) * pw + 0.5 * pw, v = (p / cols) * ph + 0.5 * ph;
    const Vec3 ray = Vec3((u - cx) / fx, (v - cy) / fy, 1.0).normalized();
    const Pose X_LO_ref = MakePose(R_LO, ray / inv_ref - R_LO * m.centre_O);
    std::array<std::vector<MeshContourPoint>, 2> ref;
    std::array<Vec3, 2> centre_ref;  // object centre in each camera at the reference distance
    std::array<std::vector<int8_t>, 2> ref_normals;  // Contour's int8 normals of ref
    for (int c = 0; c < 2; ++c) {
      auto pts =
          RasterizeContour(m.symmetric, m.symmetric_lut, K[c], X_CL[c] * X_LO_ref, ref_raster);
      if (!pts.ok()) return pts.status();
      ref[c] = std::move(pts).value();
      centre_ref[c] = X_CL[c] * (X_LO_ref * m.centre_O);
      ref_normals[c].resize(2 * ref[c].size());
      for (size_t j = 0; j < ref[c].size(); ++j) {
        const Eigen::Vector2d& nrm = ref[c][j].normal;
        ref_normals[c][2 * j] =
            static_cast<int8_t>(internal::RoundToInt(Contour::kNormalScale * nrm.x()));
        ref_normals[c][2 * j + 1] =
            static_cast<int8_t>(internal::RoundToInt(Contour::kNormalScale * nrm.y()));
      }
    }
    // The best stereo response over the shift window at inverse distance
    // `inv` (1/m) along the ray; pushes the peak.
    const auto score_at = [&](double inv) -> double {
      const Vec3 c_L = ray / inv;
      const Pose X_LO = MakePose(R_LO, c_L - R_LO * m.centre_O);
      ++coarse_contours_;
      // The contour in each camera, scaled from the reference distance.
      std::array<Contour, 2> contours;
      for (int c = 0; c < 2; ++c) {
        const CameraIntrinsics& Kc = K[c];
        const Vec3 q = X_CL[c] * c_L;  // the object centre in this camera
        const Vec3& q0 = centre_ref[c];
        if (!(q.z() > 0) || !(q0.z() > 0)) continue;
        const Eigen::Vector2d img(Kc.K(0, 0) * q.x() / q.z() + Kc.K(0, 2),
                                  Kc.K(1, 1) * q.y() / q.z() + Kc.K(1, 2));
        const Eigen::Vector2d img0(Kc.K(0, 0) * q0.x() / q0.z() + Kc.K(0, 2),
                                   Kc.K(1, 1) * q0.y() / q0.z() + Kc.K(1, 2));
        const double ratio = q0.z() / q.z();
        // Points outside the image stay (as zeros, shifted or not): a
        // hypothesis hanging out of the image must not score on its few
        // visible points (unless coarse_raster.skip_outside_image says so).
        const std::vector<MeshContourPoint>& r = ref[c];
        Contour& out = contours[c];
        out.u.resize(r.size());
        out.v.resize(r.size());
        out.normal.resize(2 * r.size());
        size_t n = 0;
        const bool keep_outside = !options_.coarse_raster.skip_outside_image;
        for (size_t j = 0; j < r.size(); ++j) {
          const Eigen::Vector2d px = img + (r[j].px - img0) * ratio;
          const bool inside = px.x() >= 0 && px.y() >= 0 && px.x() < Kc.width && px.y() < Kc.height;
          if (!inside && (!keep_outside || !(std::abs(px.x()) < Contour::kMaxCoordinate) ||
                          !(std::abs(px.y()) < Contour::kMaxCoordinate))) {
            continue;
          }
          out.u[n] = internal::RoundToInt(px.x());
          out.v[n] = internal::RoundToInt(px.y());
          out.normal[2 * n] = ref_normals[c][2 * j];
          out.normal[2 * n + 1] = ref_normals[c][2 * j + 1];
          ++n;
        }
        out.u.resize(n);
        out.v.resize(n);
        out.normal.resize(2 * n);
      }
      // Every shift in the left image (tile x tile blocks); with
      // right_checks > 0 the right image only at the left's best local maxima.
      const int full_cameras = options_.right_checks > 0 ? 1 : 2;
      std::fill(window.begin(), window.end(), 0.0);
      for (int c = 0; c < full_cameras; ++c) {
        if (contours[c].size() == 0) continue;
        const double weight = full_cameras == 2 ? 0.5 : 1.0;
        internal::AddResponseWindow(*cns[c], contours[c], -ww / 2, -wh / 2, tw, th, tile, weight,
                                    options_.use_simd, window.data());
      }
      int best_x = 0, best_y = 0;
      double best_score = -1;
      if (full_cameras == 2) {
        for (int y = 0; y < wh; ++y) {
          for (int x = 0; x < ww; ++x) {
            const double r = window[static_cast<size_t>(y) * tw + x];
            if (r > best_score) {
              best_score = r;
              best_x = x;
              best_y = y;
            }
          }
        }
      } else {
        // The left window's best local maxima (3x3), then their stereo score.
        maxima.clear();
        for (int y = 0; y < wh; ++y) {
          for (int x = 0; x < ww; ++x) {
            const double r = window[static_cast<size_t>(y) * tw + x];
            bool is_max = true;
            for (int dy = -1; dy <= 1 && is_max; ++dy) {
              for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if ((dx || dy) && xx >= 0 && yy >= 0 && xx < ww && yy < wh &&
                    window[static_cast<size_t>(yy) * tw + xx] > r) {
                  is_max = false;
                  break;
                }
              }
            }
            if (is_max) maxima.push_back({r, y * ww + x});
          }
        }
        const size_t keep = std::min(maxima.size(), static_cast<size_t>(options_.right_checks));
        std::partial_sort(maxima.begin(), maxima.begin() + keep, maxima.end(),
                          [](const auto& a, const auto& b) { return a.first > b.first; });
        for (size_t j = 0; j < keep; ++j) {
          const int x = maxima[j].second % ww, y = maxima[j].second / ww;
          const double right = contours[1].size() > 0
                                   ? ContourResponse(*cns[1], contours[1], x - ww / 2, y - wh / 2)
                                   : 0.0;
          const double stereo = 0.5 * (maxima[j].first + right);
          if (stereo > best_score) {
            best_score = stereo;
            best_x = x;
            best_y = y;
          }
        }
      }
      const double du = scale * (best_x - ww / 2), dv = scale * (best_y - wh / 2);
      peaks_.push_back({internal::ShiftInImage(X_LO, m.centre_O, rig_.left, du, dv), best_score});
      return best_score;
    };
    // The distance grid, even in inverse distance, then each local maximum
    // over the grid bisected distance_bisections times: the neighbours half
    // a step away on either side, the best of the three kept.
    const int steps = options_.distance_steps;
    const double inv_near = 1 / options_.min_distance_m, inv_far = 1 / options_.max_distance_m;
    const double grid_step = steps == 1 ? 0 : (inv_far - inv_near) / (steps - 1);
    std::vector<double> grid(steps);
    for (int k = 0; k < steps; ++k) {
      grid[k] = score_at(steps == 1 ? 0.5 * (inv_near + inv_far) : inv_near + k * grid_step);
    }
    for (int k = 0; k < steps && steps > 1; ++k) {
      if ((k > 0 && grid[k - 1] > grid[k]) || (k + 1 < steps && grid[k + 1] > grid[k])) continue;
      double inv = inv_near + k * grid_step, best = grid[k], half = 0.5 * grid_step;
      for (int b = 0; b < options_.distance_bisections; ++b, half *= 0.5) {
        double next = inv;
        for (double cand : {inv - half, inv + half}) {
          // Stay inside the searched range (grid_step may be negative).
          if ((cand - inv_near) * (cand - inv_far) > 0) continue;
          const double sc = score_at(cand);
          if (sc > best) best = sc, next = cand;
        }
        inv = next;
      }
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
    // The body's contour is the same for every rotation: its response sum
    // and point count once per camera; only the handle is rasterized per
    // rotation (the full contour = body + handle: no edge joins them).
    std::array<double, 2> body_sum{0, 0};
    std::array<size_t, 2> body_n{0, 0};
    for (int c = 0; c < 2; ++c) {
      auto raster = RasterizeContour(m.symmetric, m.symmetric_lut, c == 0 ? rig_.left : rig_.right,
                                     X_CL[c] * X_sym, options_.symmetric_refine.raster);
      if (!raster.ok()) return raster.status();
      std::vector<MeshContourPoint> pts = std::move(raster).value();
      RemoveHiddenPoints(body[c], options_.verify_raster.hidden_tolerance_m, &pts);
      auto contour = internal::ToResponseContour(pts);
      if (!contour.ok()) return contour.status();
      body_n[c] = contour->size();
      if (body_n[c] > 0) {
        body_sum[c] = ContourResponse(c == 0 ? cns_left : cns_right, *contour, 0, 0) * body_n[c];
      }
    }
    std::vector<double> yaw_scores(options_.yaw_hypotheses, -1.0);
    for (int k = 0; k < options_.yaw_hypotheses; ++k) {
      const Pose X = RotateAboutZ(X_sym, m.centre_O, 2 * M_PI * k / options_.yaw_hypotheses);
      double score = 0;
      for (int c = 0; c < 2; ++c) {
        auto raster =
            RasterizeContour(m.asymmetric, m.asymmetric_lut, c == 0 ? rig_.left : rig_.right,
                             X_CL[c] * X, options_.symmetric_refine.raster);
        if (!raster.ok()) return raster.status();
        std::vector<MeshContourPoint> pts = std::move(raster).value();
        RemoveHiddenPoints(body[c], options_.verify_raster.hidden_tolerance_m, &pts);
        auto contour = internal::ToResponseContour(pts);
        if (!contour.ok()) return contour.status();
        const size_t n = body_n[c] + contour->size();
        if (n == 0) continue;
        const double handle_sum =
            contour->size() > 0
                ? ContourResponse(c == 0 ? cns_left : cns_right, *contour, 0, 0) * contour->size()
                : 0.0;
        score += 0.5 * (body_sum[c] + handle_sum) / n;
      }
      yaw_scores[k] = score;
    }
    const std::vector<int> yaws =
        BestYaws(yaw_scores, options_.yaw_verify_hypotheses, options_.yaw_verify_separation_deg);
    const double yaw_step = 2 * M_PI / options_.yaw_hypotheses;
    const Pose best_yaw = RotateAboutZ(X_sym, m.centre_O, yaws.front() * yaw_step);
    result.yaw_ms += stage.ElapsedMs();
    stage.Reset();
    // Step 4: the full model.
    auto full = RefinePose(m.full, m.full_lut, rig_.left, rig_.right, rig_.X_LR, cns_left,
                           cns_right, best_yaw, options_.full_refine);
    if (!full.ok()) return full.status();
    cand.X_LO = full->X_LO;
    cand.refined_score = full->score;
    // Step 5: verification with hidden-line removal.
    auto verified = VerifiedStereoScore(m, rig_, cns_left, cns_right, cand.X_LO,
                                        options_.verify_raster, options_.verify_score);
    if (!verified.ok()) return verified.status();
    cand.score = *verified;
    // The other handle rotations that step 3 scored nearly as well: each
    // verified at the refined pose turned about its axis (the body's fit is
    // the same); one that verifies higher is refined with the full model.
    // Step 3's score counts the handle behind the body as hidden only
    // approximately (the body's z-buffer, not the handle's own occlusion of
    // the body), so its best rotation is often the wrong side of the body.
    Pose best_alt = cand.X_LO;
    double best_alt_score = cand.score;
    for (size_t j = 1; j < yaws.size(); ++j) {
      const Pose X_alt = RotateAboutZ(cand.X_LO, m.centre_O, (yaws[j] - yaws.front()) * yaw_step);
      auto alt = VerifiedStereoScore(m, rig_, cns_left, cns_right, X_alt, options_.verify_raster,
                                     options_.verify_score);
      if (!alt.ok()) return alt.status();
      if (*alt > best_alt_score) {
        best_alt_score = *alt;
        best_alt = X_alt;
      }
    }
    if (best_alt_score > cand.score) {
      cand.X_LO = best_alt;
      cand.score = best_alt_score;
      auto again = RefinePose(m.full, m.full_lut, rig_.left, rig_.right, rig_.X_LR, cns_left,
                              cns_right, best_alt, options_.full_refine);
      if (!again.ok()) return again.status();
      auto reverified = VerifiedStereoScore(m, rig_, cns_left, cns_right, again->X_LO,
                                            options_.verify_raster, options_.verify_score);
      if (!reverified.ok()) return reverified.status();
      if (*reverified > cand.score) {
        cand.X_LO = again->X_LO;
        cand.score = *reverified;
        cand.refined_score = again->score;
      }
    }
    cand.unrefined_score = cand.score;
    if (options_.verify_refine.max_evaluations > 0) {
      auto polished =
          RefineVerifiedPose(m, rig_, cns_left, cns_right, cand.X_LO, options_.verify_raster,
                             options_.verify_score, options_.verify_refine);
      if (!polished.ok()) return polished.status();
      cand.X_LO = polished->X_LO;
      cand.score = polished->score;
    }
    result.full_ms += stage.ElapsedMs();
    if (!IsPlausiblePose(m, options_, cand.X_LO, up_L_)) {
      continue;  // implausible: not upright or out of the searched range
    }
    result.candidates.push_back(cand);
  }
  if (result.candidates.empty()) {
    return NotFound("CnsGlobalSearch: no refined candidate stayed upright within " +
                    std::to_string(options_.max_tilt_deg) + " deg and in range");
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

Result<StereoRig> StereoRigFromCalibration(const StereoCalibration& c) {
  for (const auto& [name, K] : {std::pair{&c.camera1, &c.cam1}, std::pair{&c.camera2, &c.cam2}}) {
    for (int k = 0; k < 5; ++k) {
      if (K->dist[k] != 0) {
        return InvalidInput("StereoRigFromCalibration: camera '" + *name + "' has distortion " +
                            "coefficient " + std::to_string(k) + " = " +
                            std::to_string(K->dist[k]) +
                            "; the contour detector needs an undistorted pinhole calibration");
      }
    }
  }
  if (c.cam1.width != c.cam2.width || c.cam1.height != c.cam2.height || c.cam1.width <= 0) {
    return InvalidInput(
        "StereoRigFromCalibration: the two cameras' image sizes differ or are empty");
  }
  StereoRig rig;
  rig.left = c.cam1;
  rig.right = c.cam2;
  rig.X_LR = Camera2InCamera1(c);
  return rig;
}

}  // namespace autograsp::perception
