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

Status CheckSectors(int sectors, int drop_sectors, const char* who) {
  if (sectors < 1 || sectors > 64 || drop_sectors < 0 || drop_sectors >= sectors) {
    return InvalidInput(std::string(who) +
                        ": need 1 <= sectors <= 64 and 0 <= drop_sectors < sectors");
  }
  return Status::Ok();
}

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

// One camera's sectored score of contour points `pts` (hidden points already
// removed) of an object whose centre is at q_C (camera frame): the
// point-weighted mean response of the best (sectors - drop_sectors) sectors
// of direction around the centre's image; 0 without points or centre behind.
Result<double> SectorScore(const CameraIntrinsics& K, const CnsImage& cns, const Vec3& q_C,
                           const std::vector<MeshContourPoint>& pts, int sectors,
                           int drop_sectors) {
  if (pts.empty() || !(q_C.z() > 0)) return 0.0;
  const double cu = K.K(0, 0) * q_C.x() / q_C.z() + K.K(0, 2);
  const double cv = K.K(1, 1) * q_C.y() / q_C.z() + K.K(1, 2);
  std::vector<std::vector<MeshContourPoint>> by_sector(sectors);
  for (const auto& p : pts) {
    const double a = std::atan2(p.px.y() - cv, p.px.x() - cu) + M_PI;  // [0, 2 pi]
    const int k = std::min(sectors - 1, static_cast<int>(a / (2 * M_PI) * sectors));
    by_sector[k].push_back(p);
  }
  // (mean response, points) per sector; the best `kept` sectors count,
  // weighted by their points.
  std::vector<std::pair<double, size_t>> per_sector;
  for (const auto& sec : by_sector) {
    if (sec.empty()) continue;
    auto contour = internal::ToResponseContour(sec);
    if (!contour.ok()) return contour.status();
    per_sector.push_back({ContourResponse(cns, *contour, 0, 0), sec.size()});
  }
  std::sort(per_sector.begin(), per_sector.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  const size_t use = static_cast<size_t>(sectors - drop_sectors);
  double sum = 0;
  size_t n = 0;
  for (size_t k = 0; k < per_sector.size() && k < use; ++k) {
    sum += per_sector[k].first * per_sector[k].second;
    n += per_sector[k].second;
  }
  return n > 0 ? sum / n : 0.0;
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
  int sectors = 8, drop_sectors = 0;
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
      auto s = SectorScore(K(c), *cns[c], X_CO * model->centre_O, pts, sectors, drop_sectors);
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
                                   const Pose& X_LO, const RasterOptions& raster, int sectors,
                                   int drop_sectors) {
  AG_RETURN_IF_ERROR(CheckSectors(sectors, drop_sectors, "VerifiedStereoScore"));
  AG_RETURN_IF_ERROR(CheckPairSize(rig, cns_left, cns_right, "VerifiedStereoScore"));
  if (!IsFinite(X_LO)) return InvalidInput("VerifiedStereoScore: X_LO is not finite");
  const std::array<Pose, 2> X_CL = {Pose::Identity(), rig.X_LR.inverse()};
  double score = 0;
  for (int c = 0; c < 2; ++c) {
    const CameraIntrinsics& K = c == 0 ? rig.left : rig.right;
    const Pose X_CO = X_CL[c] * X_LO;
    auto pts = RasterizeContour(m.full, m.full_lut, K, X_CO, raster);
    if (!pts.ok()) return pts.status();
    auto s = SectorScore(K, c == 0 ? cns_left : cns_right, X_CO * m.centre_O, *pts, sectors,
                         drop_sectors);
    if (!s.ok()) return s.status();
    score += 0.5 * *s;
  }
  return score;
}

Result<VerifyRefineResult> RefineVerifiedPose(const CnsObjectModel& m, const StereoRig& rig,
                                              const CnsImage& cns_left,
                                              const CnsImage& cns_right, const Pose& X_LO_initial,
                                              const RasterOptions& raster, int sectors,
                                              int drop_sectors,
                                              const VerifyRefineOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  AG_RETURN_IF_ERROR(raster.Check());
  auto s0 = VerifiedStereoScore(m, rig, cns_left, cns_right, X_LO_initial, raster, sectors,
                                drop_sectors);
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
  s.sectors = sectors;
  s.drop_sectors = drop_sectors;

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
  auto exact = VerifiedStereoScore(m, rig, cns_left, cns_right, X, raster, sectors, drop_sectors);
  if (!exact.ok()) return exact.status();
  if (*exact > result.score) {
    result.X_LO = X;
    result.score = *exact;
  }
  return result;
}

}  // namespace autograsp::perception
