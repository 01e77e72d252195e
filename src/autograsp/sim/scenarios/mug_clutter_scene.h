#pragma once
/// The cluttered-table world of the mug detection experiment (paper 000,
/// Sec. V-A): models/scenes/mug_clutter.xml rendered as a parallel stereo
/// pair like Nao's head (640x480). Each seed draws a scene: whether the mug
/// is there, its upright pose and colour; distractors (boxes, cylinders,
/// spheres, flat sheets, pencils) of random size, colour and pose, none in
/// front of the mug but, with occlusion_probability, one short box or
/// cylinder between the cameras and the mug that hides part of it; the
/// lights' intensity and direction and the table's colour; then the camera
/// model: Gaussian lens blur and Gaussian pixel noise. Each scene is also a
/// new robot instance: the head's true mount differs from the scene file's
/// (nominal) one by a seeded error (3 mm, 0.5 deg per axis by default). EVAL
/// ONLY: the scene and camera truth are ground truth. The detector gets its
/// stereo rig from a calibration file (head_calibration.h) and "up" from the
/// head's nominal mount (nominal_up_L), as a robot knows it from its
/// kinematics.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/sensor_types.h"
#include "autograsp/sim/ground_truth.h"
#include "autograsp/sim/sim_options.h"

namespace autograsp::sim {
class SceneRenderer;
}

namespace autograsp::sim::scenarios {

/// What a cluttered scene may contain, and the camera model.
struct ClutterSceneOptions {
  std::string root_dir = DataRoot();                    ///< relative paths start here
  std::string scene = "models/scenes/mug_clutter.xml";  ///< cameras "left"/"right", body "mug"
  double mug_probability = 0.8;                         ///< share of scenes with the mug, [0, 1]
  int min_distractors = 4, max_distractors = 10;        ///< per scene, 0 <= min <= max <= 14
  double occlusion_probability = 0.3;                   ///< an occluder in front of the mug, [0, 1]
  /// Least difference of luma (BT.601, colours in [0, 1]) between the mug's
  /// and the table's colour, [0, 0.5]: a grey-level detector cannot see a mug
  /// the table's brightness. Distractors' colours are not constrained.
  double min_luma_contrast = 0.12;
  double pixel_noise_sigma = 2;  ///< Gaussian noise per RGB channel, levels, [0, 50]
  /// The lens' blur (point spread) as a Gaussian, px, [0, 5]; 0: MuJoCo's
  /// aliased one-pixel-sharp edges, which no real camera gives.
  double optics_blur_sigma_px = 0.8;
  bool vary_lighting = true;    ///< random light intensities and direction
  double mug_height_m = 0.095;  ///< for the mug centre (0, 0, h/2) in O, m, > 0
  std::string head_body = "head";  ///< the cameras' mount: no joints, parent the world
  /// Per scene, the head's true mount = nominal * error (rotation, then
  /// translation, in the head frame), each axis N(0, sigma); 0 for none.
  /// Defaults: the robot-instance errors' camera-mount sigmas (3 mm, 0.5 deg).
  double head_mount_position_sigma_m = InstanceErrorOptions{}.camera_position_sigma_m;  ///< m, [0, 0.1]
  double head_mount_rotation_sigma_rad = InstanceErrorOptions{}.camera_rotation_sigma_rad;  ///< rad, [0, 0.2]
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// One rendered stereo pair and its truth.
struct ClutterPair {
  robot::CameraImage left, right;  ///< what the detector gets (blurred, noisy)
  bool has_mug = false;
  bool occluded = false;         ///< the deliberate occluder was placed
  int distractors = 0;           ///< distractors in the scene (occluder included)
  Pose X_WO = Pose::Identity();  ///< the mug's pose in W (if has_mug)
  Pose X_LO = Pose::Identity();  ///< the mug's pose in the left camera (if has_mug)
  /// Share of the mug's pixels in the left image that nothing hides (if has_mug).
  double visible_fraction = 0;
};

/// The world, loaded once; Render draws and renders one scene per seed.
class MugClutterScene {
 public:
  /// Errors: InvalidInput for bad options; those of SceneRenderer::Create;
  /// NotFound if the scene lacks the cameras or bodies.
  static Result<std::unique_ptr<MugClutterScene>> Create(const ClutterSceneOptions& options);
  ~MugClutterScene();
  /// The scene of `seed` (see the file comment). Errors: SensorFailure if
  /// rendering fails; Internal if no mug position fits both images.
  Result<ClutterPair> Render(uint64_t seed);
  /// The scene of the last Render again, with the mug moved to X_WO (or
  /// hidden if X_WO is empty): a frame of a sequence, for tracking. New
  /// noise from noise_seed; visible_fraction is not computed (left 0),
  /// occluded and distractors are copied. Errors: FailedPrecondition-like
  /// InvalidInput before any Render; SensorFailure if rendering fails.
  Result<ClutterPair> RenderFrame(const std::optional<Pose>& X_WO, uint64_t noise_seed);
  /// The table normal in the left camera frame as the head's nominal mount
  /// (the scene file's) gives it: what the robot knows from its kinematics,
  /// the paper's "up". The true head of a scene differs by its mount error.
  const Vec3& nominal_up_L() const { return nominal_up_L_; }
  /// The left camera as it truly is in the last drawn scene (EVAL ONLY).
  const sim::CameraTruth& left_camera() const { return left_; }
  /// The head's mount error of the last drawn scene: true = nominal * error (EVAL ONLY).
  const Pose& head_mount_error() const { return head_error_; }

 private:
  MugClutterScene() = default;
  /// This scene's head mount error (from `seed`), applied; left_/right_ follow.
  Status DrawHeadMount(uint64_t seed);
  ClutterSceneOptions options_;
  std::unique_ptr<sim::SceneRenderer> renderer_;
  sim::CameraTruth left_, right_;  // true cameras of the last drawn scene
  // The cameras on the nominal head: the scene is laid out for them, so that
  // a scene's objects do not depend on its head mount error.
  sim::CameraTruth nominal_left_, nominal_right_;
  Pose nominal_head_ = Pose::Identity();
  Pose head_error_ = Pose::Identity();
  Vec3 nominal_up_L_ = Vec3::UnitZ();
  bool drawn_ = false;
  ClutterPair last_;  // truth of the last Render (images empty)
};

}  // namespace autograsp::sim::scenarios
