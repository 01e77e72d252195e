#pragma once
/// Rendered images of the red pick-and-place object for the orientation CNN
/// (paper 002, Sec. 3.3): `autograsp dataset orientation` and the fresh test
/// images of `autograsp eval orientation`.
///
/// The world: models/scenes/orientation_dataset.xml, a camera with the right
/// hand camera's intrinsics (fovy 60 deg, 640x480) looking down at a table
/// with the red box. Per sample (all drawn from the sample's seed): the box's
/// size (each extent of the nominal 0.10 x 0.035 x 0.05 m times U[1-j, 1+j]),
/// its yaw on the table (U[0, pi)), the distance from the camera centre to the
/// box's top face along the optical axis, where the top face's centre appears
/// in the image (uniform in a centred window), a tilt of the table plane
/// against the image plane (an oblique camera), a light intensity scale and a
/// Gaussian pixel noise sigma. Every box corner stays inside the image.
///
/// The label is ground truth (scenes/ is edge code beside sim/): the image-frame angle of the
/// box's x axis at its top face's centre, from projecting that centre and two
/// points 1 mm either side along x through the true camera; rad in [0, pi),
/// 0 = +u, towards +v (OrientationEstimator's convention).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::sim {
class SceneRenderer;
}

namespace autograsp::sim::scenarios {

/// The conditions of the rendered orientation images.
struct OrientationSceneOptions {
  std::string root_dir = DataRoot();  ///< resolves `scene`
  std::string scene = "models/scenes/orientation_dataset.xml";
  /// Camera in the scene; empty: the scene's only camera (an error if it has
  /// several). The shipped scene's camera has the hand camera's intrinsics.
  std::string camera;
  std::string object_body = "object", object_geom = "object_geom", table_body = "table";
  int width = 640, height = 480;                 ///< image size, px
  Vec3 object_size_m = Vec3(0.10, 0.035, 0.05);  ///< nominal box extents (x major), m
  double size_jitter = 0.20;                     ///< each extent times U[1 - j, 1 + j], [0, 0.5)
  /// Camera centre to the box's top face along the optical axis, m (the
  /// pick-and-place task inspects from 0.30 m), 0 < min <= max.
  double min_distance_m = 0.22, max_distance_m = 0.42;
  /// The top face's centre appears at the principal point plus
  /// (U[-f, f] * width, U[-f, f] * height), f = max_offset_fraction in [0, 0.5).
  double max_offset_fraction = 0.2;
  double max_tilt_deg = 8;  ///< table plane against the image plane, U[0, max], deg, [0, 45]
  double min_light_scale = 0.6, max_light_scale = 1.4;  ///< light intensity factor, 0 <= min <= max
  double max_noise_sigma = 6;  ///< pixel noise sigma U[0, max], intensity units, >= 0
  int corner_margin_px = 4;    ///< every box corner at least this far inside the image, px
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// One rendered sample and what made it.
struct OrientationSample {
  robot::CameraImage image;  ///< RGB, noise included
  double angle_rad = 0;      ///< label: image angle of the box's x axis, [0, pi)
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();  ///< top face's centre in the image, px
  Eigen::Vector4i bbox_px = Eigen::Vector4i::Zero();  ///< (x, y, w, h) of the projected corners, px
  Vec3 size_m = Vec3::Zero();                         ///< box extents, m
  double distance_m = 0;   ///< camera to top face along the optical axis, m
  double tilt_deg = 0;     ///< table tilt, deg
  double light_scale = 1;  ///< light intensity factor
  double noise_sigma = 0;  ///< pixel noise sigma, intensity units
  uint64_t seed = 0;       ///< the sample's seed
};

/// Renders samples of one scene. Not thread-safe.
class OrientationSampleRenderer {
 public:
  /// Loads the scene. Errors: InvalidInput for bad options; NotFound /
  /// InvalidInput if the scene does not load or lacks the named bodies/camera.
  static Result<std::unique_ptr<OrientationSampleRenderer>> Create(
      const OrientationSceneOptions& options);
  ~OrientationSampleRenderer();
  /// Renders the sample of `seed` (the same seed gives the same sample).
  /// Errors: SensorFailure if rendering fails; Internal if no placement keeps
  /// the box in the image.
  Result<OrientationSample> Render(uint64_t seed);

 private:
  OrientationSampleRenderer() = default;
  OrientationSceneOptions options_;
  std::unique_ptr<sim::SceneRenderer> renderer_;
};

/// The seed of sample `index` of a set generated with `seed` (SplitMix64 of
/// both): data sets and eval runs with different seeds share no sample seed
/// unless the (seed, index) pairs collide in 64 bits.
uint64_t OrientationSampleSeed(uint64_t seed, int index);

/// Options of GenerateOrientationDataset.
struct OrientationDatasetOptions {
  int num_samples = 1000;      ///< >= 1
  uint64_t seed = 1;           ///< sample i uses OrientationSampleSeed(seed, i)
  std::string out_dir;         ///< created; images/ and labels.csv go here
  double val_fraction = 0.1;   ///< share of samples in split "val", [0, 1)
  double test_fraction = 0.1;  ///< share in "test"; the rest are "train"
  /// Stored image: the rendered image cropped to the box's projected bounding
  /// box plus this margin (px, >= 8: more than the mask clean-up kernels), so
  /// the preprocessing sees what it sees in the whole image.
  int roi_margin_px = 16;
  OrientationSceneOptions scene;
  Status Check() const;
};

/// Renders `num_samples` samples and writes DIR/images/NNNNNN.png (RGB crops)
/// and DIR/labels.csv with the header
///   file,split,angle_deg,roi_u,roi_v,image_width,image_height,center_u_px,center_v_px,
///   distance_m,tilt_deg,size_x_m,size_y_m,size_z_m,light_scale,noise_sigma,seed
/// (file relative to DIR; roi_u/roi_v the crop's top-left corner in the full
/// image, px; split train/val/test, drawn from `seed`). `progress(done, total)`
/// after each sample. Errors: InvalidInput for bad options, as Create/Render,
/// and Internal if a file cannot be written.
Status GenerateOrientationDataset(const OrientationDatasetOptions& options,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace autograsp::sim::scenarios
