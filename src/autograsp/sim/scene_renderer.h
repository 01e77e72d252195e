#pragma once
/// Renders any MJCF scene headless (OSMesa) with free bodies placed by the
/// caller: for perception experiments on scenes other than SimWorld's
/// pick-and-place robot (e.g. models/scenes/mug_stereo.xml). No physics is
/// stepped; SetFreeBodyPose + Render only run MuJoCo's forward kinematics.
/// Images and camera frames leave in OpenCV's optical convention (z forward,
/// x right, y down; row 0 at the top). Camera truth is ground truth: EVAL ONLY
/// (DESIGN.md, the rule of honesty). Metres, radians.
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

  /// Sets the half-extents (m) of box geom `geom` (and its bounding radius), for
  /// renders of one model at many object sizes. Errors: NotFound for an
  /// unknown geom, InvalidInput if it is not a box or a half-extent is not
  /// finite and > 0.
  Status SetBoxGeomHalfSize(const std::string& geom, const Vec3& half_size_m);

  /// Scales every light's diffuse and ambient colour and the headlight's by
  /// `factor` (>= 0, finite) relative to the values the model was loaded with.
  /// Errors: InvalidInput for a bad factor.
  Status ScaleLights(double factor);

  /// Renders fixed camera `camera` (RGB only; depth_m left empty), stamped 0.
  /// Errors: NotFound for an unknown camera; SensorFailure if rendering fails.
  Result<robot::CameraImage> Render(const std::string& camera);

  /// The camera's pose in W (optical frame) and pinhole intrinsics
  /// (fy = (height / 2) / tan(fovy / 2), fx = fy, principal point at the
  /// image centre). Errors: NotFound for an unknown camera.
  Result<CameraTruth> Camera(const std::string& camera) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  SceneRenderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0, height_ = 0;
};

}  // namespace autograsp::sim
