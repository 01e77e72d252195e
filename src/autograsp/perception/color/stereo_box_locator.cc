#include "autograsp/perception/color/stereo_box_locator.h"

#include "autograsp/perception/stereo/stereo.h"

namespace autograsp::perception {

Result<HsvRange> DefaultRangeForColor(const std::string& color) {
  if (color == "red") return DefaultRedRange();
  if (color == "green") return DefaultGreenRange();
  if (color == "blue") return DefaultBlueRange();
  return InvalidInput("no HSV range for colour '" + color + "' (known: red, green, blue)");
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
    Result<Vec3> p_C1 = TriangulateRectified(calib, out[i].blob1.centroid_px, out[i].blob2.centroid_px);
    if (!p_C1.ok()) return Failed("triangulating " + items[i].name + ": " + p_C1.status().message());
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
    BoxLocalizerOptions fit_options;
    if (out[i].hidden[0] != out[i].hidden[1]) {
      fit_options.camera1_weight = out[i].hidden[0] ? 0.0 : 1.0;
      fit_options.camera2_weight = out[i].hidden[1] ? 0.0 : 1.0;
      fit_options.support_plane_weight_px_per_m = 2000;
    }
    Result<BoxFit> fit = RefineBoxCentre(calib, items[i].size_m, guesses[i], ObserveBlob(out[i].blob1),
                                         ObserveBlob(out[i].blob2), fit_options);
    if (!fit.ok()) return Failed("locating " + items[i].name + ": " + fit.status().message());
    out[i].p_C1 = fit->p_C1;
  }
  return out;
}

}  // namespace autograsp::perception
