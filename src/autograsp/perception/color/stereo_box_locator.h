#pragma once
/// The perceive stage of the pick-and-place (paper 002, Sec. 3.1-3.2, plus the
/// box fit of box_localizer.h): HSV blobs of every item in both stereo images
/// (HSV computed once per image), the paper's triangulation of the two blob
/// centroids (eq. 5) as the starting point, detection of items partly hidden
/// by a nearer one, and the known box fitted to both blobs.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/color/box_localizer.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// The HSV range of a colour name: "red", "green" or "blue"; else kInvalidInput.
Result<HsvRange> DefaultRangeForColor(const std::string& color);

/// Where camera 1's ray through raw pixel `px1` meets the plane `height_m`
/// above the table (table frame z = height_m), in camera 1, m; nullopt when
/// the ray is parallel to the plane or meets it behind the camera.
std::optional<Vec3> RayOnTablePlane(const StereoCalibration& calib, const Eigen::Vector2d& px1,
                                    double height_m);

/// The fit's view of a blob: its centroid and its outline's normalized moments.
BlobObservation ObserveBlob(const ColorBlob& blob);

/// An item to locate: a box of known extents resting on the table.
struct StereoBoxItem {
  std::string name;
  HsvRange range;
  Vec3 size_m = Vec3::Zero();  ///< full extents x, y, z (z = height), m
};

/// One located item.
struct StereoBoxLocation {
  Vec3 p_C1 = Vec3::Zero();                  ///< box centre in camera 1, m
  std::array<bool, 2> hidden{false, false};  ///< blob touches a nearer item's in camera 1 / 2
  ColorBlob blob1, blob2;                    ///< the blobs, for drawing
};

/// Locates every item of `items` (same order in the result). An item whose
/// two centroids are off the same epipolar line (one camera sees it cut by
/// a nearer item) starts from camera 1's ray on the table plane instead when
/// the calibration has the table frame; its blob must then touch a nearer
/// item's blob in exactly one camera, which its fit leaves out. Errors:
/// kNotFound naming the item and the camera whose image lacks it; kFailed when
/// triangulation (and that fallback) or the box fit fails; kInvalidInput for
/// bad images.
Result<std::vector<StereoBoxLocation>> LocateStereoBoxes(const StereoCalibration& calib,
                                                         const robot::CameraImage& image1,
                                                         const robot::CameraImage& image2,
                                                         const std::vector<StereoBoxItem>& items);

}  // namespace autograsp::perception
