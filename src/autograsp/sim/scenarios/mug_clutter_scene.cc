// The cluttered-table world of the mug detector's eval (paper 000, Sec. V-A).
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "autograsp/common/files.h"
#include "autograsp/common/rng.h"
#include "autograsp/sim/scenarios/camera_model.h"
#include "autograsp/sim/scene_renderer.h"

namespace autograsp::sim::scenarios {
namespace {

constexpr double kHiddenZ = -5;  // bodies parked here are out of every camera's view

// A body's footprint on the table, for non-overlapping placement.
struct Footprint {
  double x = 0, y = 0, r = 0;
};

bool Overlaps(const std::vector<Footprint>& placed, const Footprint& f, double gap) {
  return std::any_of(placed.begin(), placed.end(), [&](const Footprint& p) {
    return std::hypot(p.x - f.x, p.y - f.y) < p.r + f.r + gap;
  });
}

// The distractor bodies of models/scenes/mug_clutter.xml (geoms named alike).
enum class Kind { kBox, kCylinder, kSphere, kSheet, kPencil };
struct Distractor {
  std::string name;
  Kind kind;
};
std::vector<Distractor> SceneDistractors() {
  std::vector<Distractor> d;
  for (int i = 0; i < 4; ++i) d.push_back({"box" + std::to_string(i), Kind::kBox});
  for (int i = 0; i < 4; ++i) d.push_back({"cylinder" + std::to_string(i), Kind::kCylinder});
  for (int i = 0; i < 2; ++i) d.push_back({"sphere" + std::to_string(i), Kind::kSphere});
  for (int i = 0; i < 2; ++i) d.push_back({"sheet" + std::to_string(i), Kind::kSheet});
  for (int i = 0; i < 2; ++i) d.push_back({"pencil" + std::to_string(i), Kind::kPencil});
  return d;
}

constexpr double kPencilRadius = 0.0035, kPencilHalfLength = 0.09;

double Luma(const std::array<double, 4>& rgba) {
  return 0.299 * rgba[0] + 0.587 * rgba[1] + 0.114 * rgba[2];
}

std::array<double, 4> RandomColor(Rng* rng) {
  return {rng->Uniform(0.05, 0.95), rng->Uniform(0.05, 0.95), rng->Uniform(0.05, 0.95), 1.0};
}

// Sizes a distractor at random (SetGeomSize) and returns its pose for a
// footprint centre (x, y) and yaw, and the footprint radius.
struct Shaped {
  Vec3 size = Vec3::Ones();
  bool sized = true;
  double radius = 0;
  std::function<Pose(double, double, double)> pose;
};

Shaped ShapeDistractor(Kind kind, Rng* rng, bool occluder) {
  Shaped s;
  switch (kind) {
    case Kind::kBox: {
      const double hz = occluder ? rng->Uniform(0.015, 0.04) : rng->Uniform(0.01, 0.06);
      s.size = Vec3(rng->Uniform(0.015, 0.05), rng->Uniform(0.01, 0.04), hz);
      s.radius = std::hypot(s.size.x(), s.size.y());
      s.pose = [hz](double x, double y, double yaw) { return MakePose(RotZ(yaw), Vec3(x, y, hz)); };
      break;
    }
    case Kind::kCylinder: {
      const double r = occluder ? rng->Uniform(0.015, 0.035) : rng->Uniform(0.012, 0.05);
      const double h = occluder ? rng->Uniform(0.015, 0.04) : rng->Uniform(0.02, 0.1);
      s.size = Vec3(r, h, r);
      const bool lying = !occluder && rng->Uniform() < 0.3;
      s.radius = lying ? std::max(r, h) : r;
      s.pose = [r, h, lying](double x, double y, double yaw) {
        if (lying) return MakePose(RotZ(yaw) * RotX(M_PI / 2), Vec3(x, y, r));
        return MakePose(RotZ(yaw), Vec3(x, y, h));
      };
      break;
    }
    case Kind::kSphere: {
      const double r = rng->Uniform(0.015, 0.04);
      s.size = Vec3(r, r, r);
      s.radius = r;
      s.pose = [r](double x, double y, double) {
        return MakePose(Mat3::Identity(), Vec3(x, y, r));
      };
      break;
    }
    case Kind::kSheet: {
      s.size = Vec3(rng->Uniform(0.05, 0.12), rng->Uniform(0.04, 0.09), 0.0005);
      s.radius = std::hypot(s.size.x(), s.size.y());
      s.pose = [](double x, double y, double yaw) {
        return MakePose(RotZ(yaw), Vec3(x, y, 0.0005));
      };
      break;
    }
    case Kind::kPencil: {
      s.sized = false;  // a mesh: fixed size
      s.radius = kPencilHalfLength;
      // Lying along the footprint's yaw; frame O at the pencil's blunt end.
      s.pose = [](double x, double y, double yaw) {
        const Mat3 R = RotZ(yaw) * RotY(M_PI / 2);
        return MakePose(R, Vec3(x, y, kPencilRadius) - R * Vec3(0, 0, kPencilHalfLength));
      };
      break;
    }
  }
  return s;
}

// Where p_W appears in a camera (u, v), and whether it is in front.
bool Project(const sim::CameraTruth& cam, const Vec3& p_W, double* u, double* v) {
  const Vec3 p = cam.X_WC.inverse() * p_W;
  if (p.z() <= 1e-3) return false;
  *u = cam.fx * p.x() / p.z() + cam.cx;
  *v = cam.fy * p.y() / p.z() + cam.cy;
  return true;
}

bool InsideImage(const sim::CameraTruth& cam, const Vec3& p_W, double margin_px) {
  double u = 0, v = 0;
  return Project(cam, p_W, &u, &v) && u >= margin_px && v >= margin_px &&
         u < cam.width - margin_px && v < cam.height - margin_px;
}

}  // namespace

Status ClutterSceneOptions::Check() const {
  const auto unit = [](double v) { return v >= 0 && v <= 1; };
  if (!unit(mug_probability) || !unit(occlusion_probability)) {
    return InvalidInput(
        "ClutterSceneOptions: mug_probability and occlusion_probability must be in [0, 1]");
  }
  if (min_distractors < 0 || max_distractors < min_distractors || max_distractors > 14) {
    return InvalidInput(
        "ClutterSceneOptions: need 0 <= min_distractors <= max_distractors <= 14, got " +
        std::to_string(min_distractors) + ", " + std::to_string(max_distractors));
  }
  if (!(min_luma_contrast >= 0 && min_luma_contrast <= 0.5)) {
    return InvalidInput("ClutterSceneOptions.min_luma_contrast must be in [0, 0.5]");
  }
  if (!(pixel_noise_sigma >= 0 && pixel_noise_sigma <= 50)) {
    return InvalidInput("ClutterSceneOptions.pixel_noise_sigma must be in [0, 50]");
  }
  if (!(optics_blur_sigma_px >= 0 && optics_blur_sigma_px <= 5)) {
    return InvalidInput("ClutterSceneOptions.optics_blur_sigma_px must be in [0, 5]");
  }
  if (!(mug_height_m > 0) || !std::isfinite(mug_height_m)) {
    return InvalidInput("ClutterSceneOptions.mug_height_m must be positive and finite");
  }
  if (!(head_mount_position_sigma_m >= 0 && head_mount_position_sigma_m <= 0.1)) {
    return InvalidInput("ClutterSceneOptions.head_mount_position_sigma_m must be in [0, 0.1] m");
  }
  if (!(head_mount_rotation_sigma_rad >= 0 && head_mount_rotation_sigma_rad <= 0.2)) {
    return InvalidInput("ClutterSceneOptions.head_mount_rotation_sigma_rad must be in [0, 0.2] rad");
  }
  return Status::Ok();
}

Result<std::unique_ptr<MugClutterScene>> MugClutterScene::Create(
    const ClutterSceneOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  auto renderer =
      sim::SceneRenderer::Create(ResolvePath(options.root_dir, options.scene), 640, 480);
  if (!renderer.ok()) return renderer.status();
  std::unique_ptr<MugClutterScene> w(new MugClutterScene());
  w->options_ = options;
  w->renderer_ = std::move(renderer).value();
  auto cam_l = w->renderer_->Camera("left");
  if (!cam_l.ok()) return cam_l.status();
  auto cam_r = w->renderer_->Camera("right");
  if (!cam_r.ok()) return cam_r.status();
  w->left_ = w->nominal_left_ = *cam_l;
  w->right_ = w->nominal_right_ = *cam_r;
  Result<Pose> head = w->renderer_->BodyMount(options.head_body);
  if (!head.ok()) return head.status();
  w->nominal_head_ = *head;
  w->nominal_up_L_ = w->left_.X_WC.linear().transpose() * Vec3::UnitZ();
  for (const Distractor& d : SceneDistractors()) {
    AG_RETURN_IF_ERROR(
        w->renderer_->SetFreeBodyPose(d.name, MakePose(Mat3::Identity(), Vec3(0, 0, kHiddenZ))));
  }
  return w;
}

MugClutterScene::~MugClutterScene() = default;

Status MugClutterScene::DrawHeadMount(uint64_t seed) {
  // Its own stream, so that the scene's draws do not depend on the sigmas.
  Rng rng(seed ^ 0x686561646d6f756eULL);
  head_error_ = DrawMountError(options_.head_mount_position_sigma_m,
                               options_.head_mount_rotation_sigma_rad, &rng);
  AG_RETURN_IF_ERROR(renderer_->SetBodyMount(options_.head_body, nominal_head_ * head_error_));
  auto cam_l = renderer_->Camera("left");
  if (!cam_l.ok()) return cam_l.status();
  auto cam_r = renderer_->Camera("right");
  if (!cam_r.ok()) return cam_r.status();
  left_ = *cam_l;
  right_ = *cam_r;
  return Status::Ok();
}

Result<ClutterPair> MugClutterScene::Render(uint64_t seed) {
  sim::SceneRenderer& scene = *renderer_;
  AG_RETURN_IF_ERROR(DrawHeadMount(seed));
  Rng rng(seed);
  const Vec3 c_O(0, 0, 0.5 * options_.mug_height_m);
  const std::vector<Distractor> distractors = SceneDistractors();
  const Pose hidden = MakePose(Mat3::Identity(), Vec3(0, 0, kHiddenZ));
  const Vec3 head_W = nominal_left_.X_WC.translation();
  ClutterPair pair;
  // ---- The scene of this image.
  if (options_.vary_lighting) {
    AG_RETURN_IF_ERROR(scene.SetLight(0, rng.Uniform(0.15, 0.7),
                                      Vec3(rng.Uniform(-0.6, 0.6), rng.Uniform(-0.6, 0.6), -1)));
    AG_RETURN_IF_ERROR(scene.SetHeadlight(rng.Uniform(0.1, 0.45), rng.Uniform(0.2, 0.6)));
  }
  const double grey = rng.Uniform(0.2, 0.6);
  AG_RETURN_IF_ERROR(scene.SetGeomRgba(
      "table", {grey * rng.Uniform(0.9, 1.2), grey, grey * rng.Uniform(0.75, 1.0), 1.0}));
  for (const Distractor& d : distractors) {
    AG_RETURN_IF_ERROR(scene.SetFreeBodyPose(d.name, hidden));
  }
  std::vector<Footprint> placed;
  const bool has_mug = rng.Uniform() < options_.mug_probability;
  Pose X_WO = hidden;
  if (has_mug) {
    for (int k = 0; k < 200; ++k) {
      const Pose X = MakePose(RotZ(rng.Uniform(-M_PI, M_PI)),
                              Vec3(rng.Uniform(-0.12, 0.35), rng.Uniform(-0.3, 0.3), 0));
      // In view of the nominal head (the scene's layout) and of this scene's
      // true head (the mug is wholly in both images it is seen in).
      const Vec3 c_W = X * c_O;
      if (InsideImage(nominal_left_, c_W, 60) && InsideImage(nominal_right_, c_W, 60) &&
          InsideImage(left_, c_W, 60) && InsideImage(right_, c_W, 60)) {
        X_WO = X;
        break;
      }
    }
    if (X_WO.translation().z() == kHiddenZ) {
      return Internal("mug-detect: no mug position inside both images in 200 tries");
    }
    placed.push_back({X_WO.translation().x(), X_WO.translation().y(), 0.075});
    // A colour whose luma differs from the table's by at least
    // min_luma_contrast (a mug the colour of the table is invisible in grey).
    std::array<double, 4> rgba = RandomColor(&rng);
    for (int k = 0; k < 100 && std::abs(Luma(rgba) - grey) < options_.min_luma_contrast; ++k) {
      rgba = RandomColor(&rng);
    }
    AG_RETURN_IF_ERROR(scene.SetGeomRgba("mug", rgba));
  }
  AG_RETURN_IF_ERROR(scene.SetFreeBodyPose("mug", X_WO));
  // The mug's pixels in the left image, for its visible fraction: depth of
  // the mug alone against the empty table.
  std::vector<float> mug_alone, empty_table;
  if (has_mug) {
    auto alone = scene.Render("left", true);
    if (!alone.ok()) return alone.status();
    mug_alone = std::move(alone).value().depth_m;
    AG_RETURN_IF_ERROR(scene.SetFreeBodyPose("mug", hidden));
    auto empty = scene.Render("left", true);
    if (!empty.ok()) return empty.status();
    empty_table = std::move(empty).value().depth_m;
    AG_RETURN_IF_ERROR(scene.SetFreeBodyPose("mug", X_WO));
  }
  // The mug's bounding circle in the left image (u, v, radius), px.
  double mug_u = 0, mug_v = 0, mug_r_px = 0;
  if (has_mug && Project(nominal_left_, X_WO * c_O, &mug_u, &mug_v)) {
    mug_r_px = nominal_left_.fx * 0.08 / (nominal_left_.X_WC.inverse() * (X_WO * c_O)).z();
  }
  std::vector<int> order(distractors.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  for (size_t k = order.size(); k > 1; --k) {
    std::swap(order[k - 1], order[rng.UniformInt(0, static_cast<int>(k) - 1)]);
  }
  std::vector<bool> used(distractors.size(), false);
  bool occluded = false;
  if (has_mug && rng.Uniform() < options_.occlusion_probability) {
    // A short box or cylinder between the head and the mug, off to one side.
    for (int k : order) {
      const Kind kind = distractors[k].kind;
      if (kind != Kind::kBox && kind != Kind::kCylinder) continue;
      const Shaped s = ShapeDistractor(kind, &rng, true);
      const Eigen::Vector2d m(X_WO.translation().x(), X_WO.translation().y());
      const Eigen::Vector2d dir = (Eigen::Vector2d(head_W.x(), head_W.y()) - m).normalized();
      const Eigen::Vector2d perp(-dir.y(), dir.x());
      const Eigen::Vector2d p =
          m + dir * (0.04 + s.radius + rng.Uniform(0.0, 0.06)) + perp * rng.Uniform(-0.04, 0.04);
      AG_RETURN_IF_ERROR(scene.SetGeomSize(distractors[k].name, s.size));
      AG_RETURN_IF_ERROR(scene.SetGeomRgba(distractors[k].name, RandomColor(&rng)));
      AG_RETURN_IF_ERROR(scene.SetFreeBodyPose(distractors[k].name,
                                               s.pose(p.x(), p.y(), rng.Uniform(-M_PI, M_PI))));
      placed.push_back({p.x(), p.y(), s.radius});
      used[k] = true;
      occluded = true;
      break;
    }
  }
  const int wanted = rng.UniformInt(options_.min_distractors, options_.max_distractors);
  int num_distractors = occluded ? 1 : 0;
  for (int k : order) {
    if (used[k]) continue;
    if (num_distractors >= wanted) {
      AG_RETURN_IF_ERROR(scene.SetFreeBodyPose(distractors[k].name, hidden));
      continue;
    }
    const Shaped s = ShapeDistractor(distractors[k].kind, &rng, false);
    bool ok = false;
    Footprint f;
    const Kind kind = distractors[k].kind;
    const bool can_hide = kind != Kind::kSheet && kind != Kind::kPencil;
    for (int t = 0; t < 40 && !ok; ++t) {
      f = {rng.Uniform(-0.15, 0.45), rng.Uniform(-0.32, 0.32), s.radius};
      ok = !Overlaps(placed, f, 0.005) && InsideImage(nominal_left_, Vec3(f.x, f.y, 0), -40);
      if (ok && can_hide && mug_r_px > 0) {
        // Only the deliberate occluder may stand in front of the mug: no
        // other object's bounding circle in the image may overlap the mug's
        // unless it is farther away.
        const Vec3 p_W(f.x, f.y, 0.5 * s.size.z());
        const double bound = std::max(s.radius, s.size.norm());
        double u = 0, v = 0;
        if (Project(nominal_left_, p_W, &u, &v)) {
          const double z = (nominal_left_.X_WC.inverse() * p_W).z();
          const double z_mug = (nominal_left_.X_WC.inverse() * (X_WO * c_O)).z();
          const double r_px = nominal_left_.fx * bound / z;
          if (z < z_mug && std::hypot(u - mug_u, v - mug_v) < r_px + mug_r_px) ok = false;
        }
      }
    }
    if (!ok) {
      AG_RETURN_IF_ERROR(scene.SetFreeBodyPose(distractors[k].name, hidden));
      continue;
    }
    if (s.sized) AG_RETURN_IF_ERROR(scene.SetGeomSize(distractors[k].name, s.size));
    AG_RETURN_IF_ERROR(scene.SetGeomRgba(distractors[k].name, RandomColor(&rng)));
    AG_RETURN_IF_ERROR(
        scene.SetFreeBodyPose(distractors[k].name, s.pose(f.x, f.y, rng.Uniform(-M_PI, M_PI))));
    placed.push_back(f);
    ++num_distractors;
  }
  // ---- What the detector sees.
  auto rendered_l = scene.Render("left");
  if (!rendered_l.ok()) return rendered_l.status();
  auto rendered_r = scene.Render("right");
  if (!rendered_r.ok()) return rendered_r.status();
  robot::CameraImage img_l = std::move(rendered_l).value();
  robot::CameraImage img_r = std::move(rendered_r).value();
  BlurImage(&img_l, options_.optics_blur_sigma_px);
  BlurImage(&img_r, options_.optics_blur_sigma_px);
  AddPixelNoise(&img_l, options_.pixel_noise_sigma, &rng);
  AddPixelNoise(&img_r, options_.pixel_noise_sigma, &rng);
  if (has_mug) {
    auto full = scene.Render("left", true);
    if (!full.ok()) return full.status();
    const std::vector<float>& d = full->depth_m;
    int mug_px = 0, seen_px = 0;
    for (size_t k = 0; k < d.size(); ++k) {
      if (!(std::abs(mug_alone[k] - empty_table[k]) > 0.002f)) continue;
      ++mug_px;
      seen_px += std::abs(d[k] - mug_alone[k]) < 0.002f ? 1 : 0;
    }
    pair.visible_fraction = mug_px > 0 ? static_cast<double>(seen_px) / mug_px : 0.0;
  }
  pair.left = std::move(img_l);
  pair.right = std::move(img_r);
  pair.has_mug = has_mug;
  pair.occluded = occluded;
  pair.distractors = num_distractors;
  pair.X_WO = X_WO;
  pair.X_LO = left_.X_WC.inverse() * X_WO;
  drawn_ = true;
  last_ = pair;
  last_.left = {};
  last_.right = {};
  return pair;
}

Result<ClutterPair> MugClutterScene::RenderFrame(const std::optional<Pose>& X_WO,
                                                 uint64_t noise_seed) {
  if (!drawn_)
    return InvalidInput("MugClutterScene::RenderFrame: no scene drawn yet (call Render)");
  if (X_WO && !IsFinite(*X_WO))
    return InvalidInput("MugClutterScene::RenderFrame: X_WO not finite");
  const Pose hidden = MakePose(Mat3::Identity(), Vec3(0, 0, kHiddenZ));
  AG_RETURN_IF_ERROR(renderer_->SetFreeBodyPose("mug", X_WO ? *X_WO : hidden));
  ClutterPair pair = last_;
  pair.has_mug = X_WO.has_value();
  pair.X_WO = X_WO ? *X_WO : hidden;
  pair.X_LO = left_.X_WC.inverse() * pair.X_WO;
  pair.visible_fraction = 0;
  Rng rng(noise_seed);
  auto l = renderer_->Render("left");
  if (!l.ok()) return l.status();
  auto r = renderer_->Render("right");
  if (!r.ok()) return r.status();
  pair.left = std::move(l).value();
  pair.right = std::move(r).value();
  for (robot::CameraImage* img : {&pair.left, &pair.right}) {
    BlurImage(img, options_.optics_blur_sigma_px);
    AddPixelNoise(img, options_.pixel_noise_sigma, &rng);
  }
  return pair;
}

}  // namespace autograsp::sim::scenarios
