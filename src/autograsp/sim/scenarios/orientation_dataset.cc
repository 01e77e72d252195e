// Rendered orientation samples of the red object (paper 002, Sec. 3.3) and the data set writer.
#include "autograsp/sim/scenarios/orientation_dataset.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/rng.h"
#include "autograsp/sim/scene_renderer.h"

namespace autograsp::sim::scenarios {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string Num(double v, int digits = 6) { return FormatFixed(v, digits); }

/// Pinhole projection of p_C (optical frame), px.
Eigen::Vector2d Project(const sim::CameraTruth& cam, const Vec3& p_C) {
  return {cam.fx * p_C.x() / p_C.z() + cam.cx, cam.fy * p_C.y() / p_C.z() + cam.cy};
}

}  // namespace

Status OrientationSceneOptions::Check() const {
  if (width <= 0 || height <= 0)
    return InvalidInput("OrientationSceneOptions: image size must be > 0");
  for (int i = 0; i < 3; ++i) {
    if (!(object_size_m[i] > 0) || !std::isfinite(object_size_m[i])) {
      return InvalidInput(
          "OrientationSceneOptions.object_size_m: each extent must be finite and > 0");
    }
  }
  if (!(size_jitter >= 0 && size_jitter < 0.5)) {
    return InvalidInput("OrientationSceneOptions.size_jitter: expected [0, 0.5), got " +
                        Num(size_jitter));
  }
  if (!(min_distance_m > 0 && min_distance_m <= max_distance_m && std::isfinite(max_distance_m))) {
    return InvalidInput(
        "OrientationSceneOptions: expected 0 < min_distance_m <= max_distance_m, got " +
        Num(min_distance_m) + ", " + Num(max_distance_m));
  }
  if (!(max_offset_fraction >= 0 && max_offset_fraction < 0.5)) {
    return InvalidInput("OrientationSceneOptions.max_offset_fraction: expected [0, 0.5), got " +
                        Num(max_offset_fraction));
  }
  if (!(max_tilt_deg >= 0 && max_tilt_deg <= 45)) {
    return InvalidInput("OrientationSceneOptions.max_tilt_deg: expected [0, 45], got " +
                        Num(max_tilt_deg));
  }
  if (!(min_light_scale >= 0 && min_light_scale <= max_light_scale &&
        std::isfinite(max_light_scale))) {
    return InvalidInput(
        "OrientationSceneOptions: expected 0 <= min_light_scale <= max_light_scale");
  }
  if (!(max_noise_sigma >= 0 && std::isfinite(max_noise_sigma))) {
    return InvalidInput("OrientationSceneOptions.max_noise_sigma: expected finite >= 0, got " +
                        Num(max_noise_sigma));
  }
  if (corner_margin_px < 0)
    return InvalidInput("OrientationSceneOptions.corner_margin_px: expected >= 0");
  return Status::Ok();
}

Result<std::unique_ptr<OrientationSampleRenderer>> OrientationSampleRenderer::Create(
    const OrientationSceneOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  Result<std::unique_ptr<sim::SceneRenderer>> r = sim::SceneRenderer::Create(
      ResolvePath(options.root_dir, options.scene), options.width, options.height);
  if (!r.ok()) return r.status();
  std::unique_ptr<OrientationSampleRenderer> s(new OrientationSampleRenderer());
  s->options_ = options;
  s->renderer_ = std::move(r).value();
  if (s->options_.camera.empty()) {
    const std::vector<std::string> cams = s->renderer_->CameraNames();
    if (cams.size() != 1) {
      return InvalidInput("orientation scene " + options.scene + ": has " +
                          std::to_string(cams.size()) +
                          " named cameras; name the one to render (OrientationSceneOptions.camera)");
    }
    s->options_.camera = cams[0];
  }
  // Fail early on a scene without the named parts.
  Result<sim::CameraTruth> cam = s->renderer_->Camera(s->options_.camera);
  if (!cam.ok()) return cam.status();
  AG_RETURN_IF_ERROR(s->renderer_->SetFreeBodyPose(options.object_body, Pose::Identity()));
  AG_RETURN_IF_ERROR(s->renderer_->SetFreeBodyPose(options.table_body, Pose::Identity()));
  AG_RETURN_IF_ERROR(s->renderer_->SetGeomSize(options.object_geom, options.object_size_m / 2));
  return s;
}

OrientationSampleRenderer::~OrientationSampleRenderer() = default;

Result<OrientationSample> OrientationSampleRenderer::Render(uint64_t seed) {
  const OrientationSceneOptions& o = options_;
  Rng rng(seed);
  OrientationSample s;
  s.seed = seed;
  for (int i = 0; i < 3; ++i) {
    s.size_m[i] = o.object_size_m[i] * rng.Uniform(1 - o.size_jitter, 1 + o.size_jitter);
  }
  const double yaw = rng.Uniform(0, M_PI);
  s.distance_m = rng.Uniform(o.min_distance_m, o.max_distance_m);
  s.tilt_deg = rng.Uniform(0, o.max_tilt_deg);
  const double tilt_axis = rng.Uniform(0, 2 * M_PI);
  s.light_scale = rng.Uniform(o.min_light_scale, o.max_light_scale);
  s.noise_sigma = rng.Uniform(0, o.max_noise_sigma);
  Result<sim::CameraTruth> cam = renderer_->Camera(o.camera);
  if (!cam.ok()) return cam.status();
  const Pose& X_WC = cam->X_WC;
  // The table plane's normal tilts away from the optical axis (-z_C seen from the table).
  const Mat3 R_tilt =
      Eigen::AngleAxisd(s.tilt_deg * kDeg, Vec3(std::cos(tilt_axis), std::sin(tilt_axis), 0))
          .toRotationMatrix();
  const Mat3 R_WO = R_tilt * Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 half = s.size_m / 2;
  Pose X_WO = Pose::Identity();
  bool placed = false;
  std::array<Eigen::Vector2d, 8> corners_px;
  for (int attempt = 0; attempt < 100 && !placed; ++attempt) {
    // Later attempts shrink the offset window so that large boxes up close still fit.
    const double f = o.max_offset_fraction * std::pow(0.95, attempt);
    const double u = cam->cx + rng.Uniform(-f, f) * o.width;
    const double v = cam->cy + rng.Uniform(-f, f) * o.height;
    const Vec3 ray_C((u - cam->cx) / cam->fx, (v - cam->cy) / cam->fy, 1.0);
    const Vec3 p_W_top = X_WC * (ray_C * s.distance_m);
    X_WO = MakePose(R_WO, p_W_top - R_WO * Vec3(0, 0, half.z()));
    placed = true;
    for (int c = 0; c < 8; ++c) {
      const Vec3 p_O(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(),
                     c & 4 ? half.z() : -half.z());
      const Vec3 p_C = X_WC.inverse() * (X_WO * p_O);
      if (p_C.z() <= 0.01) {
        placed = false;
        break;
      }
      corners_px[c] = Project(*cam, p_C);
      const double m = o.corner_margin_px;
      if (corners_px[c].x() < m || corners_px[c].y() < m || corners_px[c].x() > o.width - 1 - m ||
          corners_px[c].y() > o.height - 1 - m) {
        placed = false;
      }
    }
  }
  if (!placed) {
    return Internal("OrientationSampleRenderer: no placement keeps the box in the image (seed " +
                    std::to_string(seed) + ")");
  }
  // The table's top surface under the box (0.2 mm below it: no z-fighting).
  const Pose X_WT = MakePose(R_tilt, X_WO * Vec3(0, 0, -half.z() - 2e-4));
  AG_RETURN_IF_ERROR(renderer_->SetGeomSize(o.object_geom, half));
  AG_RETURN_IF_ERROR(renderer_->SetFreeBodyPose(o.object_body, X_WO));
  AG_RETURN_IF_ERROR(renderer_->SetFreeBodyPose(o.table_body, X_WT));
  AG_RETURN_IF_ERROR(renderer_->ScaleLights(s.light_scale));
  Result<robot::CameraImage> img = renderer_->Render(o.camera);
  if (!img.ok()) return img.status();
  s.image = std::move(img).value();
  if (s.noise_sigma > 0) {
    for (uint8_t& px : s.image.rgb) {
      const double x = std::round(px + rng.Normal(s.noise_sigma));
      px = static_cast<uint8_t>(std::clamp(x, 0.0, 255.0));
    }
  }
  // Label: the x axis's image direction at the top face's centre (central difference).
  const Pose X_CW = X_WC.inverse();
  const Vec3 top_W = X_WO * Vec3(0, 0, half.z());
  const Vec3 dx_W = R_WO.col(0) * 1e-3;
  const Eigen::Vector2d a = Project(*cam, X_CW * (top_W - dx_W));
  const Eigen::Vector2d b = Project(*cam, X_CW * (top_W + dx_W));
  s.center_px = Project(*cam, X_CW * top_W);
  double angle = std::atan2(b.y() - a.y(), b.x() - a.x());
  angle = std::fmod(angle + 2 * M_PI, M_PI);
  if (angle >= M_PI) angle -= M_PI;
  s.angle_rad = angle;
  double lo_u = 1e9, lo_v = 1e9, hi_u = -1e9, hi_v = -1e9;
  for (const auto& c : corners_px) {
    lo_u = std::min(lo_u, c.x());
    lo_v = std::min(lo_v, c.y());
    hi_u = std::max(hi_u, c.x());
    hi_v = std::max(hi_v, c.y());
  }
  s.bbox_px =
      Eigen::Vector4i(static_cast<int>(std::floor(lo_u)), static_cast<int>(std::floor(lo_v)),
                      static_cast<int>(std::ceil(hi_u) - std::floor(lo_u)) + 1,
                      static_cast<int>(std::ceil(hi_v) - std::floor(lo_v)) + 1);
  return s;
}

uint64_t OrientationSampleSeed(uint64_t seed, int index) {
  // SplitMix64 of a combination of both.
  uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(index) + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Status OrientationDatasetOptions::Check() const {
  if (num_samples < 1 || num_samples > 1000000) {
    return InvalidInput("OrientationDatasetOptions.num_samples: expected [1, 1000000], got " +
                        std::to_string(num_samples));
  }
  if (out_dir.empty()) return InvalidInput("OrientationDatasetOptions.out_dir must be set");
  if (!(val_fraction >= 0 && test_fraction >= 0 && val_fraction + test_fraction < 1)) {
    return InvalidInput(
        "OrientationDatasetOptions: expected val_fraction, test_fraction >= 0 with sum < 1");
  }
  if (roi_margin_px < 8) {
    return InvalidInput("OrientationDatasetOptions.roi_margin_px: expected >= 8, got " +
                        std::to_string(roi_margin_px));
  }
  return scene.Check();
}

Status GenerateOrientationDataset(const OrientationDatasetOptions& options,
                                  const std::function<void(int, int)>& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  Result<std::unique_ptr<OrientationSampleRenderer>> renderer =
      OrientationSampleRenderer::Create(options.scene);
  if (!renderer.ok()) return renderer.status();
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(options.out_dir) / "images", ec);
  if (ec) return Internal("cannot create " + options.out_dir + "/images: " + ec.message());
  Rng split_rng(OrientationSampleSeed(options.seed, -1));
  std::ostringstream csv;
  csv << "file,split,angle_deg,roi_u,roi_v,image_width,image_height,center_u_px,center_v_px,"
         "distance_m,tilt_deg,size_x_m,size_y_m,size_z_m,light_scale,noise_sigma,seed\n";
  for (int i = 0; i < options.num_samples; ++i) {
    const uint64_t seed = OrientationSampleSeed(options.seed, i);
    Result<OrientationSample> s = (*renderer)->Render(seed);
    if (!s.ok()) return s.status();
    const double r = split_rng.Uniform();
    const char* split = r < options.val_fraction
                            ? "val"
                            : (r < options.val_fraction + options.test_fraction ? "test" : "train");
    const int m = options.roi_margin_px;
    const int x0 = std::max(0, s->bbox_px[0] - m), y0 = std::max(0, s->bbox_px[1] - m);
    const int x1 = std::min(s->image.width, s->bbox_px[0] + s->bbox_px[2] + m);
    const int y1 = std::min(s->image.height, s->bbox_px[1] + s->bbox_px[3] + m);
    const cv::Mat rgb(s->image.height, s->image.width, CV_8UC3, s->image.rgb.data());
    cv::Mat bgr;
    cv::cvtColor(rgb(cv::Rect(x0, y0, x1 - x0, y1 - y0)), bgr, cv::COLOR_RGB2BGR);
    char name[32];
    std::snprintf(name, sizeof(name), "images/%06d.png", i);
    const std::string path = (fs::path(options.out_dir) / name).string();
    bool written = false;
    try {
      written = cv::imwrite(path, bgr);
    } catch (const cv::Exception& e) {
      return Internal("cannot write " + path + ": " + e.what());
    }
    if (!written) return Internal("cannot write " + path);
    csv << name << ',' << split << ',' << Num(s->angle_rad * 180 / M_PI, 6) << ',' << x0 << ','
        << y0 << ',' << s->image.width << ',' << s->image.height << ',' << Num(s->center_px.x(), 3)
        << ',' << Num(s->center_px.y(), 3) << ',' << Num(s->distance_m, 5) << ','
        << Num(s->tilt_deg, 4) << ',' << Num(s->size_m.x(), 5) << ',' << Num(s->size_m.y(), 5)
        << ',' << Num(s->size_m.z(), 5) << ',' << Num(s->light_scale, 4) << ','
        << Num(s->noise_sigma, 4) << ',' << seed << '\n';
    if (progress) progress(i + 1, options.num_samples);
  }
  return WriteFileAtomic((fs::path(options.out_dir) / "labels.csv").string(), csv.str());
}

}  // namespace autograsp::sim::scenarios
