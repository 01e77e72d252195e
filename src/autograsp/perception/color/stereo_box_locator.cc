#include "autograsp/perception/color/stereo_box_locator.h"

#include <cmath>
#include <optional>
#include <string>

#include "autograsp/perception/stereo/stereo.h"

namespace autograsp::perception {

Result<HsvRange> DefaultRangeForColor(const std::string& color) {
  if (color == "red") return DefaultRedRange();
  if (color == "green") return DefaultGreenRange();
  if (color == "blue") return DefaultBlueRange();
  if (color == "yellow") return DefaultYellowRange();
  if (color == "magenta") return DefaultMagentaRange();
  return InvalidInput("no HSV range for colour '" + color +
                      "' (known: red, green, blue, yellow, magenta)");
}

std::optional<Vec3> RayOnTablePlane(const StereoCalibration& calib, const Eigen::Vector2d& px1,
                                    double height_m) {
  // The rectified pixel's ray in the rectified camera-1 frame, back into C1.
  const Eigen::Vector2d r = RectifyPixel(calib, 1, px1);
  const double f = calib.P1(0, 0), cx = calib.P1(0, 2), cy = calib.P1(1, 2);
  if (!(f > 0) || !r.allFinite()) return std::nullopt;
  const Vec3 dir_C1 = calib.R1.transpose() * Vec3((r.x() - cx) / f, (r.y() - cy) / f, 1.0);
  // Plane z_T = height_m in C1: n . p = n . (p_T0), n = table z in C1.
  const Vec3 n = calib.X_C1T.linear().col(2);
  const Vec3 p0 = calib.X_C1T * Vec3(0, 0, height_m);
  const double denom = n.dot(dir_C1);
  if (std::fabs(denom) < 1e-9) return std::nullopt;
  const double t = n.dot(p0) / denom;
  if (!(t > 0)) return std::nullopt;
  return Vec3(t * dir_C1);
}

BlobObservation ObserveBlob(const ColorBlob& b) {
  std::vector<Eigen::Vector2d> outline;
  outline.reserve(b.contour_px.size());
  for (const auto& c : b.contour_px) outline.emplace_back(c.x(), c.y());
  BlobObservation o = PolygonObservation(outline);
  o.centroid_px = b.centroid_px;
  return o;
}

Result<std::vector<StereoBoxLocation>> LocateStereoBoxes(const StereoCalibration& calib,
                                                         const robot::CameraImage& img1,
                                                         const robot::CameraImage& img2,
                                                         const std::vector<StereoBoxItem>& items) {
  std::vector<ColorBlobOptions> options(items.size());
  for (size_t i = 0; i < items.size(); ++i) options[i].range = items[i].range;
  const auto blobs1 = FindLargestColorBlobs(img1, options);
  const auto blobs2 = FindLargestColorBlobs(img2, options);
  std::vector<StereoBoxLocation> out(items.size());
  std::vector<Vec3> guesses;
  std::vector<std::string> epipolar_failure(items.size());  ///< non-empty: placed by one ray
  for (size_t i = 0; i < items.size(); ++i) {
    if (!blobs1[i].ok()) {
      return NotFound(items[i].name + " not found in " + img1.camera + ": " +
                      blobs1[i].status().message());
    }
    if (!blobs2[i].ok()) {
      return NotFound(items[i].name + " not found in " + img2.camera + ": " +
                      blobs2[i].status().message());
    }
    out[i].blob1 = *blobs1[i];
    out[i].blob2 = *blobs2[i];
    // The two mask centroids are not quite images of one 3D point (see the box
    // fit below), so the epipolar check allows a few pixels.
    Result<Vec3> p_C1 =
        TriangulateRectified(calib, out[i].blob1.centroid_px, out[i].blob2.centroid_px);
    if (!p_C1.ok()) {
      // Off the epipolar line by more than the tolerance: one camera's blob
      // may be cut by an item in front (a tall obstacle). With the table
      // plane known, start from camera 1's ray on the plane of the box's
      // centre; the rule below must then find the camera it is hidden in.
      std::optional<Vec3> on_plane;
      if (p_C1.status().code() == StatusCode::kNoSolution && calib.has_table) {
        on_plane = RayOnTablePlane(calib, out[i].blob1.centroid_px, items[i].size_m.z() / 2);
      }
      if (!on_plane)
        return Failed("triangulating " + items[i].name + ": " + p_C1.status().message());
      epipolar_failure[i] = "triangulating " + items[i].name + ": " + p_C1.status().message();
      p_C1 = *on_plane;
    }
    guesses.push_back(*p_C1);
  }
  // An item whose blob touches a nearer item's blob in a camera is partly
  // hidden there: that camera is left out of its fit, which then leans on the
  // table plane (the item rests on it) for depth.
  for (size_t i = 0; i < items.size(); ++i) {
    for (size_t j = i + 1; j < items.size(); ++j) {
      for (int cam = 0; cam < 2; ++cam) {
        const ColorBlob& bi = cam == 0 ? out[i].blob1 : out[i].blob2;
        const ColorBlob& bj = cam == 0 ? out[j].blob1 : out[j].blob2;
        if (!BlobsTouch(bi, bj)) continue;
        const double zi = cam == 0 ? guesses[i].z() : (calib.R_21 * guesses[i] + calib.t_21_m).z();
        const double zj = cam == 0 ? guesses[j].z() : (calib.R_21 * guesses[j] + calib.t_21_m).z();
        out[zi > zj ? i : j].hidden[cam] = true;
      }
    }
  }
  // The mask centroids are not images of one 3D point (each camera sees other
  // faces; perspective): fit the item's known box to both blobs.
  for (size_t i = 0; i < items.size(); ++i) {
    // An item the two centroids do not agree on must be hidden in exactly
    // one camera; otherwise the mismatch stands.
    if (!epipolar_failure[i].empty() && out[i].hidden[0] == out[i].hidden[1]) {
      return Failed(epipolar_failure[i] +
                    " (and it touches no nearer item's blob in exactly one camera)");
    }
  }
  for (size_t i = 0; i < items.size(); ++i) {
    BoxLocalizerOptions fit_options;
    if (out[i].hidden[0] != out[i].hidden[1]) {
      fit_options.camera1_weight = out[i].hidden[0] ? 0.0 : 1.0;
      fit_options.camera2_weight = out[i].hidden[1] ? 0.0 : 1.0;
      fit_options.support_plane_weight_px_per_m = 2000;
    }
    Result<BoxFit> fit =
        RefineBoxCentre(calib, items[i].size_m, guesses[i], ObserveBlob(out[i].blob1),
                        ObserveBlob(out[i].blob2), fit_options);
    if (!fit.ok()) return Failed("locating " + items[i].name + ": " + fit.status().message());
    out[i].p_C1 = fit->p_C1;
  }
  return out;
}

}  // namespace autograsp::perception
