#pragma once
/// A trial's replay: what the simulated world did, kept while it ran
/// (SimWorld::StartReplay) and written afterwards as an animated glTF 2.0
/// scene (trial.glb) and as a video (trial.mp4). EVAL ONLY: it is the
/// simulator's truth, for people to look at, never for the autonomy stack.
///
/// The replay owns a copy of the world's model as it was when the replay was
/// taken (with the trial's drawn sizes and instance errors), so it outlives
/// the world. MuJoCo stays out of this header (pimpl).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"

namespace autograsp::sim {

/// A named span of sim time (a behavior-tree action, a trial stage), for the
/// video's caption.
struct ReplayStage {
  std::string name;
  double start_s = 0;  ///< sim time, s
  double end_s = 0;    ///< sim time, s
};

/// How the video looks.
struct ReplayVideoOptions {
  /// A camera of the model by its MJCF name, or empty for a free viewpoint
  /// looking at `look_at_W`.
  std::string camera;
  /// Free view's target point, m, world frame; unset: the model's centre
  /// (MuJoCo's statistic, which its viewer looks at).
  std::optional<Vec3> look_at_W;
  double distance_m = 0;       ///< free view: eye to target, m; 0: the model's extent
  double azimuth_deg = 150;    ///< free view: about world z, deg (MuJoCo's convention)
  double elevation_deg = -30;  ///< free view: below the horizon < 0, deg
  /// Frame size, pixels; at most the model's offscreen buffer (640 x 480 in
  /// the scenes we ship). Even numbers (H.264 with 4:2:0 chroma).
  int width = 640, height = 480;
  int crf = 23;                   ///< H.264 constant rate factor, 0 (lossless) to 51
  std::string ffmpeg = "ffmpeg";  ///< the encoder program (PATH lookup)
  Status Check() const;
};

/// Counts of what a glTF file holds (for the command line and tests).
struct ReplayGltfStats {
  int nodes = 0;      ///< body and geom nodes
  int meshes = 0;     ///< one per drawn geom
  int animated = 0;   ///< bodies that move (one translation and one rotation channel each)
  int keyframes = 0;  ///< samples per channel
  size_t bytes = 0;   ///< file size
};

class TrialReplay {
 public:
  struct Impl;
  explicit TrialReplay(std::unique_ptr<Impl> impl);
  ~TrialReplay();
  TrialReplay(const TrialReplay&) = delete;
  TrialReplay& operator=(const TrialReplay&) = delete;

  /// Kept states, first at the moment the replay started.
  int frames() const;
  /// Sample rate, Hz.
  double rate_hz() const;
  /// Sim time of frame 0 and of the last frame, s.
  double start_s() const;
  double end_s() const;
  /// The world pose of body `name` (an MJCF body) at frame `frame`; throws
  /// UsageError for an unknown body or frame. (Tests compare it with the
  /// world's truth.)
  Pose BodyPose(const std::string& name, int frame) const;

  /// Writes the whole trial as one binary glTF 2.0 file: a node per MJCF body
  /// (named as the body) with the drawn geoms (MuJoCo's visible groups 0-2)
  /// as child meshes, coloured by their rgba or material, and one animation
  /// ("trial") with a translation and a rotation channel for every body that
  /// moves, keyed at the replay's sample times (s from frame 0). MuJoCo's z-up
  /// world hangs under a root node "world" that turns it to glTF's y-up.
  /// Written atomically. kInvalidInput for a path that cannot be written.
  Result<ReplayGltfStats> WriteGltf(const std::string& path) const;

  /// Renders every frame (headless) and encodes them with the `ffmpeg`
  /// program as H.264 at the replay's rate, the current stage's name and the
  /// sim time burned in. Written atomically. kInvalidInput for bad options;
  /// kNotFound when the encoder program is missing; kSensorFailure when the
  /// renderer cannot be set up; kInternal when the encoder fails.
  Status WriteVideo(const std::string& path, const ReplayVideoOptions& options,
                    const std::vector<ReplayStage>& stages) const;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace autograsp::sim
