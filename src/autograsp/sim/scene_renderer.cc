// SceneRenderer: any MJCF, free-body poses, OSMesa rendering to optical-convention images.
#include "autograsp/sim/scene_renderer.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "autograsp/sim/offscreen_renderer_internal.h"

namespace autograsp::sim {

struct SceneRenderer::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::unique_ptr<internal::OffscreenRenderer> renderer;
  std::vector<unsigned char> rgb_buffer;
  std::vector<float> depth_buffer;
  std::vector<float> light_diffuse0, light_ambient0;  // as loaded, for ScaleLights
  float headlight_diffuse0[3] = {0, 0, 0}, headlight_ambient0[3] = {0, 0, 0};
  bool forward_done = false;
  ~Impl() {
    renderer.reset();
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  void EnsureForward() {
    if (!forward_done) mj_forward(m, d);
    forward_done = true;
  }
};

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::Create(const std::string& mjcf_path,
                                                             int width, int height) {
  if (width <= 0 || height <= 0) {
    return InvalidInput("SceneRenderer: image size must be positive, got " + std::to_string(width) +
                        "x" + std::to_string(height));
  }
  char error[1024] = {0};
  mjModel* m = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (!m) return InvalidInput("SceneRenderer: cannot load " + mjcf_path + ": " + error);
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  r->impl_ = std::make_unique<Impl>();
  r->impl_->m = m;
  r->impl_->d = mj_makeData(m);
  r->impl_->light_diffuse0.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  r->impl_->light_ambient0.assign(m->light_ambient, m->light_ambient + 3 * m->nlight);
  for (int k = 0; k < 3; ++k) {
    r->impl_->headlight_diffuse0[k] = m->vis.headlight.diffuse[k];
    r->impl_->headlight_ambient0[k] = m->vis.headlight.ambient[k];
  }
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    return InvalidInput("SceneRenderer: image " + std::to_string(width) + "x" +
                        std::to_string(height) + " exceeds the offscreen buffer of " + mjcf_path);
  }
  r->width_ = width;
  r->height_ = height;
  return r;
}

SceneRenderer::~SceneRenderer() = default;

Status SceneRenderer::SetFreeBodyPose(const std::string& body, const Pose& X_WB) {
  Impl& w = *impl_;
  const int b = mj_name2id(w.m, mjOBJ_BODY, body.c_str());
  if (b < 0) return NotFound("SceneRenderer: no body named '" + body + "'");
  if (w.m->body_jntnum[b] < 1 || w.m->jnt_type[w.m->body_jntadr[b]] != mjJNT_FREE) {
    return InvalidInput("SceneRenderer: body '" + body + "' has no free joint");
  }
  if (!IsFinite(X_WB)) return InvalidInput("SceneRenderer: pose of '" + body + "' is not finite");
  const int adr = w.m->jnt_qposadr[w.m->body_jntadr[b]];
  const Vec3 p = X_WB.translation();
  const auto q = QuatToWxyz(Quat(X_WB.linear()));
  for (int i = 0; i < 3; ++i) w.d->qpos[adr + i] = p[i];
  for (int i = 0; i < 4; ++i) w.d->qpos[adr + 3 + i] = q[i];
  w.forward_done = false;
  return Status::Ok();
}

namespace {
// The id of `body` if it is a body without joints other than the world.
Result<int> FixedBodyId(const mjModel* m, const std::string& body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body.c_str());
  if (b < 0) return NotFound("SceneRenderer: no body named '" + body + "'");
  if (b == 0) return InvalidInput("SceneRenderer: the world body has no mount");
  if (m->body_jntnum[b] != 0) {
    return InvalidInput("SceneRenderer: body '" + body + "' has joints; its mount is fixed only "
                        "for bodies without joints");
  }
  return b;
}
}  // namespace

Status SceneRenderer::SetBodyMount(const std::string& body, const Pose& X_PB) {
  Impl& w = *impl_;
  Result<int> b = FixedBodyId(w.m, body);
  if (!b.ok()) return b.status();
  if (!IsFinite(X_PB)) return InvalidInput("SceneRenderer: mount of '" + body + "' is not finite");
  const Vec3 p = X_PB.translation();
  const auto q = QuatToWxyz(Quat(X_PB.linear()).normalized());
  for (int i = 0; i < 3; ++i) w.m->body_pos[3 * *b + i] = p[i];
  for (int i = 0; i < 4; ++i) w.m->body_quat[4 * *b + i] = q[i];
  w.forward_done = false;
  return Status::Ok();
}

Result<Pose> SceneRenderer::BodyMount(const std::string& body) const {
  const Impl& w = *impl_;
  Result<int> b = FixedBodyId(w.m, body);
  if (!b.ok()) return b.status();
  const double* q = w.m->body_quat + 4 * *b;
  return MakePose(QuatFromWxyz({q[0], q[1], q[2], q[3]}).normalized().toRotationMatrix(),
                  Vec3(w.m->body_pos + 3 * *b));
}

namespace {
bool InUnit(double v) { return v >= 0 && v <= 1; }
}  // namespace

Status SceneRenderer::SetGeomRgba(const std::string& geom, const std::array<double, 4>& rgba) {
  Impl& w = *impl_;
  const int g = mj_name2id(w.m, mjOBJ_GEOM, geom.c_str());
  if (g < 0) return NotFound("SceneRenderer: no geom named '" + geom + "'");
  for (double c : rgba) {
    if (!InUnit(c)) return InvalidInput("SceneRenderer: rgba of '" + geom + "' must be in [0, 1]");
  }
  for (int i = 0; i < 4; ++i) w.m->geom_rgba[4 * g + i] = static_cast<float>(rgba[i]);
  return Status::Ok();
}

Status SceneRenderer::SetGeomSize(const std::string& geom, const Vec3& size_m) {
  Impl& w = *impl_;
  const int g = mj_name2id(w.m, mjOBJ_GEOM, geom.c_str());
  if (g < 0) return NotFound("SceneRenderer: no geom named '" + geom + "'");
  if (w.m->geom_type[g] == mjGEOM_MESH) {
    return InvalidInput("SceneRenderer: geom '" + geom + "' is a mesh (its size is fixed)");
  }
  if (!size_m.allFinite() || !(size_m.minCoeff() > 0)) {
    return InvalidInput("SceneRenderer: size of '" + geom + "' must be positive and finite");
  }
  for (int i = 0; i < 3; ++i) w.m->geom_size[3 * g + i] = size_m[i];
  // The bounding radius MuJoCo's renderer and culling read.
  const mjtNum* sz = w.m->geom_size + 3 * g;
  switch (w.m->geom_type[g]) {
    case mjGEOM_BOX:
      w.m->geom_rbound[g] = size_m.norm();
      break;
    case mjGEOM_SPHERE:
      w.m->geom_rbound[g] = sz[0];
      break;
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      w.m->geom_rbound[g] =
          std::hypot(sz[0], sz[1]) + (w.m->geom_type[g] == mjGEOM_CAPSULE ? sz[0] : 0);
      break;
    case mjGEOM_ELLIPSOID:
      w.m->geom_rbound[g] = size_m.maxCoeff();
      break;
    default:
      break;
  }
  return Status::Ok();
}

Status SceneRenderer::SetLight(int light, double diffuse, const Vec3& dir_W) {
  Impl& w = *impl_;
  if (light < 0 || light >= w.m->nlight) {
    return NotFound("SceneRenderer: no light " + std::to_string(light) + " (the scene has " +
                    std::to_string(w.m->nlight) + ")");
  }
  if (!InUnit(diffuse)) return InvalidInput("SceneRenderer: light diffuse must be in [0, 1]");
  if (!dir_W.allFinite() || dir_W.norm() < 1e-9) {
    return InvalidInput("SceneRenderer: light direction must be finite and non-zero");
  }
  const Vec3 d = dir_W.normalized();
  for (int i = 0; i < 3; ++i) {
    w.m->light_diffuse[3 * light + i] = static_cast<float>(diffuse);
    w.m->light_dir[3 * light + i] = d[i];
  }
  w.forward_done = false;
  return Status::Ok();
}

Status SceneRenderer::SetHeadlight(double ambient, double diffuse) {
  if (!InUnit(ambient) || !InUnit(diffuse)) {
    return InvalidInput("SceneRenderer: headlight intensities must be in [0, 1]");
  }
  for (int i = 0; i < 3; ++i) {
    impl_->m->vis.headlight.ambient[i] = static_cast<float>(ambient);
    impl_->m->vis.headlight.diffuse[i] = static_cast<float>(diffuse);
  }
  return Status::Ok();
}

Status SceneRenderer::ScaleLights(double factor) {
  Impl& w = *impl_;
  if (!std::isfinite(factor) || factor < 0) {
    return InvalidInput("SceneRenderer::ScaleLights: factor must be finite and >= 0, got " +
                        std::to_string(factor));
  }
  for (int i = 0; i < 3 * w.m->nlight; ++i) {
    w.m->light_diffuse[i] = static_cast<float>(w.light_diffuse0[i] * factor);
    w.m->light_ambient[i] = static_cast<float>(w.light_ambient0[i] * factor);
  }
  for (int k = 0; k < 3; ++k) {
    w.m->vis.headlight.diffuse[k] = static_cast<float>(w.headlight_diffuse0[k] * factor);
    w.m->vis.headlight.ambient[k] = static_cast<float>(w.headlight_ambient0[k] * factor);
  }
  return Status::Ok();
}

Result<robot::CameraImage> SceneRenderer::Render(const std::string& camera, bool with_depth) {
  Impl& w = *impl_;
  const int c = mj_name2id(w.m, mjOBJ_CAMERA, camera.c_str());
  if (c < 0) return NotFound("SceneRenderer: no camera named '" + camera + "'");
  w.EnsureForward();
  if (!w.renderer) {
    auto r = internal::OffscreenRenderer::Create(w.m, width_, height_);
    if (!r.ok()) return r.status();
    w.renderer = std::move(r).value();
  }
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  w.rgb_buffer.resize(row_bytes * height_);
  if (with_depth) w.depth_buffer.resize(static_cast<size_t>(width_) * height_);
  AG_RETURN_IF_ERROR(w.renderer->Render(w.m, w.d, c, w.rgb_buffer.data(),
                                        with_depth ? w.depth_buffer.data() : nullptr));
  robot::CameraImage img;
  img.camera = camera;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(row_bytes * height_);
  // OpenGL rows are bottom-up; CameraImage rows are top-down.
  for (int r = 0; r < height_; ++r) {
    std::memcpy(img.rgb.data() + r * row_bytes,
                w.rgb_buffer.data() + static_cast<size_t>(height_ - 1 - r) * row_bytes, row_bytes);
  }
  if (with_depth) {
    // Window depth d in [0, 1] to distance along the optical axis:
    // z = n f / (f - d (f - n)), with MuJoCo's near/far planes n, f.
    const double n = w.m->vis.map.znear * w.m->stat.extent;
    const double f = w.m->vis.map.zfar * w.m->stat.extent;
    img.depth_m.resize(static_cast<size_t>(width_) * height_);
    for (int r = 0; r < height_; ++r) {
      const float* src = w.depth_buffer.data() + static_cast<size_t>(height_ - 1 - r) * width_;
      float* dst = img.depth_m.data() + static_cast<size_t>(r) * width_;
      for (int c = 0; c < width_; ++c) {
        const double dw = src[c];
        dst[c] = dw >= 1.0 ? 0.0f : static_cast<float>(n * f / (f - dw * (f - n)));
      }
    }
  }
  return img;
}

std::vector<std::string> SceneRenderer::CameraNames() const {
  std::vector<std::string> names;
  for (int c = 0; c < impl_->m->ncam; ++c) {
    const char* n = mj_id2name(impl_->m, mjOBJ_CAMERA, c);
    if (n && *n) names.push_back(n);
  }
  return names;
}

Result<CameraTruth> SceneRenderer::Camera(const std::string& camera) const {
  Impl& w = *impl_;
  const int c = mj_name2id(w.m, mjOBJ_CAMERA, camera.c_str());
  if (c < 0) return NotFound("SceneRenderer: no camera named '" + camera + "'");
  w.EnsureForward();
  CameraTruth t;
  t.name = camera;
  Mat3 R_W_mj;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_W_mj(i, j) = w.d->cam_xmat[9 * c + 3 * i + j];
  // MuJoCo's camera looks along -z with y up; the optical frame negates y and z.
  const Mat3 R_mj_C = Vec3(1, -1, -1).asDiagonal();
  t.X_WC = MakePose(R_W_mj * R_mj_C,
                    Vec3(w.d->cam_xpos[3 * c], w.d->cam_xpos[3 * c + 1], w.d->cam_xpos[3 * c + 2]));
  t.width = width_;
  t.height = height_;
  const double fovy_rad = w.m->cam_fovy[c] * M_PI / 180.0;  // MJCF fovy is always in degrees
  t.fy = 0.5 * t.height / std::tan(0.5 * fovy_rad);
  t.fx = t.fy;
  t.cx = 0.5 * t.width - 0.5;
  t.cy = 0.5 * t.height - 0.5;
  return t;
}

}  // namespace autograsp::sim
