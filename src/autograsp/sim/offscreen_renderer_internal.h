#pragma once
/// Private to sim/: headless MuJoCo rendering through an OSMesa context. Keeps
/// MuJoCo and OSMesa types out of every public header.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::sim::internal {

/// One OSMesa context plus MuJoCo's render context and scene for one model.
/// Not thread-safe; each Render() makes its context current on the calling thread.
class OffscreenRenderer {
 public:
  /// Creates the contexts for images of width x height pixels, which must fit in
  /// the model's offscreen buffer (<visual><global offwidth offheight>).
  /// kSensorFailure if OSMesa or MuJoCo's renderer cannot be set up.
  static Result<std::unique_ptr<OffscreenRenderer>> Create(const mjModel* m, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders fixed camera `camera_id` of the current mjData state into rgb
  /// (width*height*3) and, if depth is non-null, depth (width*height, OpenGL
  /// window depth in [0, 1]). Rows come bottom-up, as OpenGL reads them.
  Status Render(const mjModel* m, mjData* d, int camera_id, unsigned char* rgb, float* depth);
  /// Renders the view of `camera` (any mjvCamera: free, fixed) of the current
  /// mjData state into rgb (width*height*3), with `title` and `text` written
  /// in the top left corner (MuJoCo's overlay font; empty: none). Rows come
  /// bottom-up.
  Status RenderView(const mjModel* m, mjData* d, const mjvCamera& camera, const std::string& title,
                    const std::string& text, unsigned char* rgb);

 private:
  OffscreenRenderer() = default;
  bool MakeCurrent();
  /// Render() and RenderView(): draws `camera`'s view with the overlay text
  /// and reads it back (depth if non-null).
  Status Draw(const mjModel* m, mjData* d, const mjvCamera& camera, const std::string& title,
              const std::string& text, unsigned char* rgb, float* depth);

  struct GlState;
  std::unique_ptr<GlState> gl_;
  int width_ = 0, height_ = 0;
};

}  // namespace autograsp::sim::internal
