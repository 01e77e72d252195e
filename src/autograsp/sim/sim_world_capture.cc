// SimWorld::Capture: rendering through OSMesa, row flip, metric depth, noise.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "autograsp/common/timer.h"
#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {

Result<robot::CameraImage> SimWorld::Impl::Capture(int index, bool with_depth) {
  Impl& w = *this;
  const std::string& camera = w.camera_names[index];
  if (w.options.frame_drop_probability > 0 && w.fault_rng.Uniform() < w.options.frame_drop_probability) {
    return SensorFailure("camera " + camera + ": frame lost (injected fault, t = " +
                         std::to_string(w.d->time) + " s)");
  }
  const int width = w.scene.image_width, height = w.scene.image_height;
  w.EnsureForward();
  const size_t npix = static_cast<size_t>(width) * height;
  w.rgb_buffer.resize(npix * 3);
  w.depth_buffer.resize(npix);
  if (!w.renderer) {
    WallTimer setup;
    auto r = internal::OffscreenRenderer::Create(w.m, width, height);
    if (!r.ok()) return r.status();
    w.renderer = std::move(r).value();
    // The first draw compiles shaders and uploads the scene (~100 ms with
    // llvmpipe): do it here so that frame timings measure steady state.
    AG_RETURN_IF_ERROR(w.renderer->Render(w.m, w.d, w.camera_ids[index], w.rgb_buffer.data(),
                                          w.depth_buffer.data()));
    w.stats.setup_ms = setup.ElapsedMs();
  }
  WallTimer timer;
  // The image-latency fault: the world as it was image_latency_s ago.
  const bool latent = w.options.faults.image_latency_s > 0;
  const double exposed_s = latent ? w.PrepareLatentFrame() : w.d->time;
  AG_RETURN_IF_ERROR(w.renderer->Render(w.m, latent ? w.scratch : w.d, w.camera_ids[index],
                                        w.rgb_buffer.data(),
                                        with_depth ? w.depth_buffer.data() : nullptr));

  robot::CameraImage img;
  img.camera = camera;
  img.stamp_s = exposed_s;
  img.width = width;
  img.height = height;
  img.rgb.resize(npix * 3);
  // OpenGL rows are bottom-up; CameraImage rows are top-down.
  const size_t row_bytes = static_cast<size_t>(width) * 3;
  for (int r = 0; r < height; ++r) {
    std::memcpy(img.rgb.data() + r * row_bytes, w.rgb_buffer.data() + (height - 1 - r) * row_bytes,
                row_bytes);
  }
  const double sigma = w.options.noise.pixel_sigma;
  if (sigma > 0) {
    for (uint8_t& v : img.rgb) {
      const double x = std::round(v + w.noise_rng.Normal(sigma));
      v = static_cast<uint8_t>(std::clamp(x, 0.0, 255.0));
    }
  }
  if (with_depth) {
    // Window depth d in [0, 1] to distance along the optical axis:
    // z = n f / (f - d (f - n)), with MuJoCo's near/far planes n, f.
    const double n = w.m->vis.map.znear * w.m->stat.extent;
    const double f = w.m->vis.map.zfar * w.m->stat.extent;
    const double depth_sigma = w.options.noise.depth_sigma_m;
    img.depth_m.resize(npix);
    for (int r = 0; r < height; ++r) {
      const float* src = w.depth_buffer.data() + static_cast<size_t>(height - 1 - r) * width;
      float* dst = img.depth_m.data() + static_cast<size_t>(r) * width;
      for (int c = 0; c < width; ++c) {
        const double dw = src[c];
        if (dw >= 1.0) {
          dst[c] = 0.0f;  // nothing within the far plane: no return
          continue;
        }
        double z = n * f / (f - dw * (f - n));
        if (depth_sigma > 0) z = std::max(0.0, z + w.noise_rng.Normal(depth_sigma));
        dst[c] = static_cast<float>(z);
      }
    }
  }
  const double ms = timer.ElapsedMs();
  w.stats.last_ms = ms;
  w.stats.mean_ms = (w.stats.mean_ms * w.stats.frames + ms) / (w.stats.frames + 1);
  ++w.stats.frames;
  return img;
}

}  // namespace autograsp::sim
