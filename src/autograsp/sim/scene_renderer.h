#pragma once
/// Renders any MJCF scene headless (OSMesa) with free bodies placed by the
/// caller: for perception experiments on scenes other than SimWorld's
/// pick-and-place robot (e.g. models/scenes/mug_stereo.xml). No physics is
/// stepped; SetFreeBodyPose + Render only run MuJoCo's forward kinematics.
/// Images and camera frames leave in OpenCV's optical convention (z forward,
/// x right, y down; row 0 at the top). Camera truth is ground truth: EVAL ONLY
/// (docs/design.md, the rule of honesty). Metres, radians.
#include <array>
#include <memory>
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/sensor_types.h"
#include "autograsp/sim/ground_truth.h"

namespace autograsp::sim {

/// One loaded MJCF model, its data and an offscreen renderer. Not thread-safe.
class SceneRenderer {
 public:
  /// Loads the MJCF file at `mjcf_path` for images of width x height px
  /// (must fit <visual><global offwidth offheight>). Errors: NotFound /
  /// InvalidInput if MuJoCo cannot load the file (its message included),
  /// InvalidInput for a size <= 0 or larger than the offscreen buffer.
  /// The OSMesa context is created on the first Render.
  static Result<std::unique_ptr<SceneRenderer>> Create(const std::string& mjcf_path, int width,
                                                       int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Sets the pose X_WB (body frame in world W) of `body`, whose first joint
  /// must be a free joint. Errors: NotFound for an unknown body,
  /// InvalidInput if it has no free joint or X_WB is not finite.
  Status SetFreeBodyPose(const std::string& body, const Pose& X_WB);
  /// Sets the mount X_PB of `body`, a body without joints, in its parent
  /// body's frame P (e.g. a camera head's true mount when it differs from the
  /// one the model file gives). Errors: NotFound for an unknown body,
  /// InvalidInput if the body has joints, is the world, or X_PB is not finite.
  Status SetBodyMount(const std::string& body, const Pose& X_PB);
  /// The mount X_PB of a body without joints in its parent's frame (as
  /// loaded, or as last set by SetBodyMount). Errors as SetBodyMount.
  Result<Pose> BodyMount(const std::string& body) const;

  /// Sets the colour of geom `geom` (RGBA, each in [0, 1]) for the next
  /// Render. Errors: NotFound for an unknown geom; InvalidInput out of range.
  Status SetGeomRgba(const std::string& geom, const std::array<double, 4>& rgba);
  /// Sets the MJCF size parameters of primitive geom `geom` (box half-sizes,
  /// cylinder radius and half-length, sphere radius; unused entries ignored),
  /// m, for the next Render; the bounding radius follows. Errors: NotFound
  /// for an unknown geom; InvalidInput for a mesh geom or a size not positive
  /// and finite.
  Status SetGeomSize(const std::string& geom, const Vec3& size_m);
  /// Sets light `light` (index in MJCF order): diffuse intensity (grey, in
  /// [0, 1]) and direction in W (normalized here). Errors: NotFound for an
  /// unknown index; InvalidInput out of range or a zero direction.
  Status SetLight(int light, double diffuse, const Vec3& dir_W);
  /// Sets the headlight's ambient and diffuse intensities (grey, in [0, 1]).
  /// Errors: InvalidInput out of range.
  Status SetHeadlight(double ambient, double diffuse);
  /// Scales every light's diffuse and ambient colour and the headlight's by
  /// `factor` (>= 0, finite) relative to the values the model was loaded with
  /// (overrides SetLight/SetHeadlight intensities). Errors: InvalidInput for
  /// a bad factor.
  Status ScaleLights(double factor);

  /// Renders fixed camera `camera`, stamped 0: RGB, and with_depth the depth
  /// along the optical axis (m; 0 where nothing is within the far plane).
  /// Errors: NotFound for an unknown camera; SensorFailure if rendering fails.
  Result<robot::CameraImage> Render(const std::string& camera, bool with_depth = false);

  /// The camera's pose in W (optical frame) and pinhole intrinsics
  /// (fy = (height / 2) / tan(fovy / 2), fx = fy, principal point at the
  /// image centre). Errors: NotFound for an unknown camera.
  Result<CameraTruth> Camera(const std::string& camera) const;
  /// The scene's cameras, in MJCF order (unnamed ones left out).
  std::vector<std::string> CameraNames() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  SceneRenderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0, height_ = 0;
};

}  // namespace autograsp::sim
