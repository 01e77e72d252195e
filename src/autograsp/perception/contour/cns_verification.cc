// The verification score of the global search (step 5) and the refinement of
// a candidate's pose towards a larger verification score.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/perception/contour/cns_response.h"
#include "autograsp/perception/contour/cns_search_internal.h"

namespace autograsp::perception {
namespace {

Status CheckPairSize(const StereoRig& rig, const CnsImage& l, const CnsImage& r, const char* who) {
  if (l.width != rig.left.width || l.height != rig.left.height || r.width != rig.right.width ||
      r.height != rig.right.height) {
    return InvalidInput(std::string(who) + ": CNS images " + std::to_string(l.width) + "x" +
                        std::to_string(l.height) + " and " + std::to_string(r.width) + "x" +
                        std::to_string(r.height) + " do not match the rig's cameras " +
                        std::to_string(rig.left.width) + "x" + std::to_string(rig.left.height));
  }
  return Status::Ok();
}

// Point-weighted mean response of the best (sectors - drop_sectors) sectors
// of direction around c_px (the object centre's image); 0 without points.
double SectorScore(const std::vector<MeshContourPoint>& pts, const std::vector<double>& resp,
                   const Eigen::Vector2d& c_px, int sectors, int drop_sectors) {
  std::vector<std::pair<double, size_t>> per_sector(sectors, {0.0, 0});  // (sum, points)
  for (size_t i = 0; i < pts.size(); ++i) {
    const double a = std::atan2(pts[i].px.y() - c_px.y(), pts[i].px.x() - c_px.x()) + M_PI;
    const int k = std::min(sectors - 1, static_cast<int>(a / (2 * M_PI) * sectors));
    per_sector[k].first += resp[i];
    ++per_sector[k].second;
  }
  // The best `kept` non-empty sectors by mean response count, weighted by
  // their points.
  std::vector<std::pair<double, size_t>> filled;
  for (const auto& [sum, n] : per_sector) {
    if (n > 0) filled.push_back({sum / n, n});
  }
  std::sort(filled.begin(), filled.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  const size_t use = static_cast<size_t>(sectors - drop_sectors);
  double sum = 0;
  size_t n = 0;
  for (size_t k = 0; k < filled.size() && k < use; ++k) {
    sum += filled[k].first * filled[k].second;
    n += filled[k].second;
  }
  return n > 0 ? sum / n : 0.0;
}

// The best score with the lowest k of the N points left out (k <= max_hidden
// N): mean of the rest minus penalty k / N. "Low" is along up_px, the image
// direction of the object's z axis at its centre.
double HiddenBelowScore(const std::vector<MeshContourPoint>& pts, const std::vector<double>& resp,
                        const Eigen::Vector2d& c_px, const Eigen::Vector2d& up_px,
                        double max_hidden, double penalty) {
  const size_t n = pts.size();
  std::vector<std::pair<double, double>> by_height(n);  // (height along up_px, response)
  for (size_t i = 0; i < n; ++i) by_height[i] = {(pts[i].px - c_px).dot(up_px), resp[i]};
  std::sort(by_height.begin(), by_height.end());
  double rest = 0;
  for (const auto& hr : by_height) rest += hr.second;
  const size_t max_k = static_cast<size_t>(std::floor(max_hidden * static_cast<double>(n)));
  double best = rest / static_cast<double>(n);
  for (size_t k = 1; k <= max_k && k < n; ++k) {
    rest -= by_height[k - 1].second;
    const double s = rest / static_cast<double>(n - k) -
                     penalty * static_cast<double>(k) / static_cast<double>(n);
    best = std::max(best, s);
  }
  return best;
}

// One camera's verification score of contour points `pts` (hidden points
// already removed) of an object at X_CO (camera frame) with centre c_O and
// symmetry axis z_O: the larger of the sector score and the hidden-from-below
// score (VerifyScoreOptions); 0 without points or with the centre behind.
Result<double> CameraScore(const CameraIntrinsics& K, const CnsImage& cns, const Pose& X_CO,
                           const Vec3& c_O, const std::vector<MeshContourPoint>& pts,
                           const VerifyScoreOptions& o) {
  const Vec3 q_C = X_CO * c_O;
  if (pts.empty() || !(q_C.z() > 0)) return 0.0;
  const auto project = [&](const Vec3& p) {
    return Eigen::Vector2d(K.K(0, 0) * p.x() / p.z() + K.K(0, 2),
                           K.K(1, 1) * p.y() / p.z() + K.K(1, 2));
  };
  const Eigen::Vector2d c_px = project(q_C);
  auto contour = internal::ToResponseContour(pts);
  if (!contour.ok()) return contour.status();
  const std::vector<double> resp = ContourPointResponses(cns, *contour, 0, 0);
  double score = SectorScore(pts, resp, c_px, o.sectors, o.drop_sectors);
  if (o.max_hidden_below > 0) {
    // Image "up": from the centre's image towards the image of a point 1 cm
    // up the axis (v grows downwards, so this points to smaller v when the
    // object stands upright in front of a level camera).
    const Vec3 top_C = X_CO * (c_O + Vec3(0, 0, 0.01));
    if (top_C.z() > 0) {
      const Eigen::Vector2d d = project(top_C) - c_px;
      if (d.norm() > 1e-9) {
        score = std::max(score, HiddenBelowScore(pts, resp, c_px, d.normalized(),
                                                 o.max_hidden_below, o.hidden_below_penalty));
      }
    }
  }
  return score;
}

// The verification score with the self-occlusion z-buffers held fixed (made
// at a nearby pose), so that the small pose steps of the refinement cost a
// rasterization each, not a z-buffer each.
struct FixedVisibilityScorer {
  const CnsObjectModel* model = nullptr;
  const StereoRig* rig = nullptr;
  std::array<const CnsImage*, 2> cns{};
  std::array<Pose, 2> X_CL;
  RasterOptions raster;  // remove_hidden off: the buffers below do it
  double hidden_tolerance_m = 0;
  bool remove_hidden = false;
  VerifyScoreOptions score_options;
  std::array<DepthBuffer, 2> buffers;
  std::array<bool, 2> has_buffer{false, false};
  int evaluations = 0;

  const CameraIntrinsics& K(int c) const { return c == 0 ? rig->left : rig->right; }

  // New buffers at X_LO: over the box of its contour points, widened by
  // margin_px on every side (the points of poses nearby stay inside).
  Status Rebuffer(const Pose& X_LO, int margin_px) {
    for (int c = 0; c < 2; ++c) {
      has_buffer[c] = false;
      if (!remove_hidden) continue;
      const Pose X_CO = X_CL[c] * X_LO;
      auto pts = RasterizeContour(model->full, model->full_lut, K(c), X_CO, raster);
      if (!pts.ok()) return pts.status();
      double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
      for (const auto& p : *pts) {
        u0 = std::min(u0, p.px.x()), v0 = std::min(v0, p.px.y());
        u1 = std::max(u1, p.px.x()), v1 = std::max(v1, p.px.y());
      }
      if (!(u0 <= u1)) continue;
      // Within the image widened by its size (as the raster keeps points).
      const double wmax = std::max(K(c).width, K(c).height);
      const int iu0 = static_cast<int>(std::max(-wmax, std::floor(u0) - margin_px));
      const int iv0 = static_cast<int>(std::max(-wmax, std::floor(v0) - margin_px));
      const int iu1 = static_cast<int>(std::min(K(c).width + wmax, std::ceil(u1) + margin_px));
      const int iv1 = static_cast<int>(std::min(K(c).height + wmax, std::ceil(v1) + margin_px));
      if (iu1 < iu0 || iv1 < iv0) continue;
      auto buf = RenderDepthBuffer(model->full, K(c), X_CO, iu0, iv0, iu1 - iu0 + 1, iv1 - iv0 + 1,
                                   raster.min_depth_m);
      if (!buf.ok()) return buf.status();
      buffers[c] = std::move(buf).value();
      has_buffer[c] = true;
    }
    return Status::Ok();
  }

  Result<double> Score(const Pose& X_LO) {
    ++evaluations;
    double score = 0;
    for (int c = 0; c < 2; ++c) {
      const Pose X_CO = X_CL[c] * X_LO;
      auto raster_pts = RasterizeContour(model->full, model->full_lut, K(c), X_CO, raster);
      if (!raster_pts.ok()) return raster_pts.status();
      std::vector<MeshContourPoint> pts = std::move(raster_pts).value();
      if (has_buffer[c]) RemoveHiddenPoints(buffers[c], hidden_tolerance_m, &pts);
      auto s = CameraScore(K(c), *cns[c], X_CO, model->centre_O, pts, score_options);
      if (!s.ok()) return s.status();
      score += 0.5 * *s;
    }
    return score;
  }
};

enum Dof { kShiftU = 0, kShiftV, kDepth, kRotX, kRotY, kRotZ, kNumDofs };

// X_LO moved by `step` in DOF `dof`: image shifts in px (left camera), depth
// along the centre's ray in m, rotations about the object's axes through its
// centre c_O in rad.
Pose Move(const Pose& X_LO, const Vec3& c_O, const CameraIntrinsics& left, int dof, double step) {
  switch (dof) {
    case kShiftU:
      return internal::ShiftInImage(X_LO, c_O, left, step, 0);
    case kShiftV:
      return internal::ShiftInImage(X_LO, c_O, left, 0, step);
    case kDepth:
      return Translation((X_LO * c_O).normalized() * step) * X_LO;
    default: {
      const Mat3 R = dof == kRotX ? RotX(step) : dof == kRotY ? RotY(step) : RotZ(step);
      return X_LO * Translation(c_O) * Pose(R) * Translation(-c_O);
    }
  }
}

}  // namespace

Status VerifyScoreOptions::Check() const {
  if (sectors < 1 || sectors > 64) {
    return InvalidInput("VerifyScoreOptions.sectors must be in [1, 64], got " +
                        std::to_string(sectors));
  }
  if (drop_sectors < 0 || drop_sectors >= sectors) {
    return InvalidInput("VerifyScoreOptions.drop_sectors must be in [0, sectors), got " +
                        std::to_string(drop_sectors));
  }
  if (!(max_hidden_below >= 0 && max_hidden_below <= 0.9)) {
    return InvalidInput("VerifyScoreOptions.max_hidden_below must be in [0, 0.9], got " +
                        std::to_string(max_hidden_below));
  }
  if (!(hidden_below_penalty >= 0 && hidden_below_penalty <= 10)) {
    return InvalidInput("VerifyScoreOptions.hidden_below_penalty must be in [0, 10], got " +
                        std::to_string(hidden_below_penalty));
  }
  return Status::Ok();
}

Status VerifyRefineOptions::Check() const {
  if (max_evaluations < 0 || max_evaluations > 100000) {
    return InvalidInput("VerifyRefineOptions.max_evaluations must be in [0, 100000], got " +
                        std::to_string(max_evaluations));
  }
  if (!(initial_step_px > 0) || !(initial_step_px <= 20)) {
    return InvalidInput("VerifyRefineOptions.initial_step_px must be in (0, 20] px, got " +
                        std::to_string(initial_step_px));
  }
  if (!(min_step_px > 0) || !(min_step_px <= initial_step_px)) {
    return InvalidInput("VerifyRefineOptions.min_step_px must be in (0, initial_step_px], got " +
                        std::to_string(min_step_px));
  }
  if (rounds_per_step < 1 || rounds_per_step > 100) {
    return InvalidInput("VerifyRefineOptions.rounds_per_step must be in [1, 100], got " +
                        std::to_string(rounds_per_step));
  }
  if (buffer_margin_px < 0 || buffer_margin_px > 64) {
    return InvalidInput("VerifyRefineOptions.buffer_margin_px must be in [0, 64], got " +
                        std::to_string(buffer_margin_px));
  }
  return Status::Ok();
}

Result<double> VerifiedStereoScore(const CnsObjectModel& m, const StereoRig& rig,
                                   const CnsImage& cns_left, const CnsImage& cns_right,
                                   const Pose& X_LO, const RasterOptions& raster,
                                   const VerifyScoreOptions& score_options) {
  AG_RETURN_IF_ERROR(score_options.Check());
  AG_RETURN_IF_ERROR(CheckPairSize(rig, cns_left, cns_right, "VerifiedStereoScore"));
  if (!IsFinite(X_LO)) return InvalidInput("VerifiedStereoScore: X_LO is not finite");
  const std::array<Pose, 2> X_CL = {Pose::Identity(), rig.X_LR.inverse()};
  double score = 0;
  for (int c = 0; c < 2; ++c) {
    const CameraIntrinsics& K = c == 0 ? rig.left : rig.right;
    const Pose X_CO = X_CL[c] * X_LO;
    auto pts = RasterizeContour(m.full, m.full_lut, K, X_CO, raster);
    if (!pts.ok()) return pts.status();
    auto s = CameraScore(K, c == 0 ? cns_left : cns_right, X_CO, m.centre_O, *pts, score_options);
    if (!s.ok()) return s.status();
    score += 0.5 * *s;
  }
  return score;
}

Result<VerifyRefineResult> RefineVerifiedPose(const CnsObjectModel& m, const StereoRig& rig,
                                              const CnsImage& cns_left, const CnsImage& cns_right,
                                              const Pose& X_LO_initial, const RasterOptions& raster,
                                              const VerifyScoreOptions& score_options,
                                              const VerifyRefineOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  AG_RETURN_IF_ERROR(raster.Check());
  auto s0 = VerifiedStereoScore(m, rig, cns_left, cns_right, X_LO_initial, raster, score_options);
  if (!s0.ok()) return s0.status();
  VerifyRefineResult result;
  result.X_LO = X_LO_initial;
  result.initial_score = result.score = *s0;
  const double depth = (X_LO_initial * m.centre_O).z();
  if (options.max_evaluations == 0 || !(depth > 0) || !(m.radius_m > 0)) return result;

  FixedVisibilityScorer s;
  s.model = &m;
  s.rig = &rig;
  s.cns = {&cns_left, &cns_right};
  s.X_CL = {Pose::Identity(), rig.X_LR.inverse()};
  s.raster = raster;
  s.raster.remove_hidden = false;
  s.remove_hidden = raster.remove_hidden;
  s.hidden_tolerance_m = raster.hidden_tolerance_m;
  s.score_options = score_options;

  // Steps moving the outline (radius r at depth z) by `px` in the left
  // image: f r dz / z^2 for depth, f r da / z for a rotation.
  const double f = rig.left.K(0, 0);
  std::vector<int> dofs = {kShiftU, kShiftV, kDepth, kRotX, kRotY};
  if (options.refine_z_rotation) dofs.push_back(kRotZ);
  const auto step_of = [&](int dof, double px) {
    if (dof == kShiftU || dof == kShiftV) return px;
    if (dof == kDepth) return px * depth * depth / (f * m.radius_m);
    return px * depth / (f * m.radius_m);
  };

  Pose X = X_LO_initial;
  for (double px = options.initial_step_px;
       px >= options.min_step_px && s.evaluations < options.max_evaluations; px *= 0.5) {
    AG_RETURN_IF_ERROR(s.Rebuffer(X, options.buffer_margin_px));
    auto cur = s.Score(X);
    if (!cur.ok()) return cur.status();
    double score = *cur;
    for (int round = 0; round < options.rounds_per_step; ++round) {
      bool improved = false;
      for (int dof : dofs) {
        for (double sign : {1.0, -1.0}) {
          if (s.evaluations >= options.max_evaluations) break;
          const Pose X_new = Move(X, m.centre_O, rig.left, dof, sign * step_of(dof, px));
          if (!((X_new * m.centre_O).z() > 0)) continue;
          auto sc = s.Score(X_new);
          if (!sc.ok()) return sc.status();
          if (*sc > score) {
            score = *sc;
            X = X_new;
            improved = true;
            break;  // the other sign cannot be better from a moved pose
          }
        }
      }
      if (!improved) break;
    }
  }
  result.evaluations = s.evaluations;
  // The exact score (its own z-buffers) decides: the refined pose is kept
  // only if it verifies higher than the start.
  auto exact = VerifiedStereoScore(m, rig, cns_left, cns_right, X, raster, score_options);
  if (!exact.ok()) return exact.status();
  if (*exact > result.score) {
    result.X_LO = X;
    result.score = *exact;
  }
  return result;
}

}  // namespace autograsp::perception
