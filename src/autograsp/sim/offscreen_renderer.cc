#include <GL/osmesa.h>

#include <string>

#include "autograsp/sim/offscreen_renderer_internal.h"

namespace autograsp::sim::internal {

struct OffscreenRenderer::GlState {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer;  // OSMesa's own framebuffer (unused: we draw offscreen)
  mjrContext con;
  mjvScene scn;
  mjvOption opt;
  mjvCamera cam;
  bool have_con = false, have_scn = false;
};

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::Create(const mjModel* m, int width,
                                                                     int height) {
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    return SensorFailure(
        "renderer: image " + std::to_string(width) + "x" + std::to_string(height) +
        " exceeds the model's offscreen buffer " + std::to_string(m->vis.global.offwidth) + "x" +
        std::to_string(m->vis.global.offheight) + " (<visual><global offwidth/offheight>)");
  }
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->width_ = width;
  r->height_ = height;
  r->gl_ = std::make_unique<GlState>();
  GlState& g = *r->gl_;
  // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer.
  g.osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!g.osmesa) return SensorFailure("renderer: OSMesaCreateContextExt failed");
  g.osmesa_buffer.resize(static_cast<size_t>(m->vis.global.offwidth) * m->vis.global.offheight * 4);
  if (!r->MakeCurrent()) return SensorFailure("renderer: OSMesaMakeCurrent failed");

  mjv_defaultScene(&g.scn);
  mjv_makeScene(m, &g.scn, 2000);
  g.have_scn = true;
  mjr_defaultContext(&g.con);
  mjr_makeContext(m, &g.con, mjFONTSCALE_100);
  g.have_con = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &g.con);
  if (g.con.currentBuffer != mjFB_OFFSCREEN) {
    return SensorFailure("renderer: MuJoCo offscreen framebuffer unavailable");
  }
  mjv_defaultOption(&g.opt);
  // Sites (frames, grasp markers) are annotations, not things a camera sees.
  for (int i = 0; i < mjNGROUP; ++i) g.opt.sitegroup[i] = 0;
  mjv_defaultCamera(&g.cam);
  g.cam.type = mjCAMERA_FIXED;
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!gl_) return;
  if (gl_->osmesa && MakeCurrent()) {
    if (gl_->have_con) mjr_freeContext(&gl_->con);
  }
  if (gl_->have_scn) mjv_freeScene(&gl_->scn);
  if (gl_->osmesa) OSMesaDestroyContext(gl_->osmesa);
}

bool OffscreenRenderer::MakeCurrent() {
  return OSMesaMakeCurrent(gl_->osmesa, gl_->osmesa_buffer.data(), GL_UNSIGNED_BYTE, width_,
                           height_) == GL_TRUE;
}

Status OffscreenRenderer::Render(const mjModel* m, mjData* d, int camera_id, unsigned char* rgb,
                                 float* depth) {
  mjvCamera cam = gl_->cam;
  cam.fixedcamid = camera_id;
  return Draw(m, d, cam, "", "", rgb, depth);
}

Status OffscreenRenderer::RenderView(const mjModel* m, mjData* d, const mjvCamera& camera,
                                     const std::string& title, const std::string& text,
                                     unsigned char* rgb) {
  return Draw(m, d, camera, title, text, rgb, nullptr);
}

Status OffscreenRenderer::Draw(const mjModel* m, mjData* d, const mjvCamera& camera,
                               const std::string& title, const std::string& text,
                               unsigned char* rgb, float* depth) {
  if (!MakeCurrent()) return SensorFailure("renderer: OSMesaMakeCurrent failed");
  GlState& g = *gl_;
  mjr_setBuffer(mjFB_OFFSCREEN, &g.con);
  mjvCamera cam = camera;  // mjv_updateScene takes it non-const
  mjv_updateScene(m, d, &g.opt, nullptr, &cam, mjCAT_ALL, &g.scn);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &g.scn, &g.con);
  if (!title.empty() || !text.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, title.c_str(), text.c_str(), &g.con);
  }
  mjr_readPixels(rgb, depth, viewport, &g.con);
  const int err = mjr_getError();
  if (err != 0) return SensorFailure("renderer: OpenGL error " + std::to_string(err));
  return Status::Ok();
}

}  // namespace autograsp::sim::internal
