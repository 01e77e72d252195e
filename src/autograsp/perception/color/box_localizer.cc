#include "autograsp/perception/color/box_localizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "autograsp/math/convex_hull.h"

namespace autograsp::perception {
namespace {

/// Pinhole + (k1, k2, p1, p2, k3) distortion, as OpenCV's projectPoints;
/// false behind the camera.
bool Project(const CameraIntrinsics& cam, const Vec3& p_C, Eigen::Vector2d* px) {
  if (p_C.z() <= 1e-6) return false;
  *px = ProjectPoint(cam, p_C);
  return true;
}

/// Orientation features of normalized moments: anisotropy-weighted doubled
/// axis angle (e cos 2t, e sin 2t), invariant to the outline's scale.
Eigen::Vector2d AxisFeature(const Eigen::Vector3d& m) {
  const double a = m[0] - m[2], b = 2 * m[1];
  const double tr = m[0] + m[2];
  if (tr <= 1e-12) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(a, b) / tr;
}

struct Model {
  const StereoCalibration& calib;
  Mat3 R_C1T;
  Vec3 p_C1T;  ///< table origin in camera 1
  Vec3 half;
  Mat3 R_21;
  Vec3 t_21;
};

/// Predicted observations of the box with centre p_C1 and yaw (about T z).
bool Predict(const Model& m, const Vec3& p_C1, double yaw, BlobObservation* o1,
             BlobObservation* o2) {
  const Mat3 R_C1O = m.R_C1T * RotZ(yaw);
  std::vector<Eigen::Vector2d> c1, c2;
  c1.reserve(8);
  c2.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? m.half.x() : -m.half.x(), i & 2 ? m.half.y() : -m.half.y(),
                      i & 4 ? m.half.z() : -m.half.z());
    const Vec3 p1 = p_C1 + R_C1O * corner;
    Eigen::Vector2d px1, px2;
    if (!Project(m.calib.cam1, p1, &px1)) return false;
    if (!Project(m.calib.cam2, m.R_21 * p1 + m.t_21, &px2)) return false;
    c1.push_back(px1);
    c2.push_back(px2);
  }
  *o1 = PolygonObservation(ConvexHull(c1));
  *o2 = PolygonObservation(ConvexHull(c2));
  return true;
}

using Residuals = Eigen::Matrix<double, 9, 1>;

/// [camera 1 centroid (2), camera 2 centroid (2), camera 1 axis (2), camera 2
/// axis (2), support plane (1)], each camera's rows scaled by its weight.
Residuals Residual(const Model& m, const Vec3& p, double yaw, const BlobObservation& z1,
                   const BlobObservation& z2, const BoxLocalizerOptions& o, bool* ok) {
  BlobObservation o1, o2;
  Residuals r = Residuals::Zero();
  *ok = Predict(m, p, yaw, &o1, &o2);
  if (!*ok) return r;
  const double w = o.orientation_weight_px;
  r.segment<2>(0) = o.camera1_weight * (o1.centroid_px - z1.centroid_px);
  r.segment<2>(2) = o.camera2_weight * (o2.centroid_px - z2.centroid_px);
  r.segment<2>(4) =
      o.camera1_weight * w *
      (AxisFeature(o1.normalized_moments_px2) - AxisFeature(z1.normalized_moments_px2));
  r.segment<2>(6) =
      o.camera2_weight * w *
      (AxisFeature(o2.normalized_moments_px2) - AxisFeature(z2.normalized_moments_px2));
  // Height of the centre above the table plane should be half the box's.
  r[8] = o.support_plane_weight_px_per_m * (m.R_C1T.col(2).dot(p - m.p_C1T) - m.half.z());
  return r;
}

}  // namespace

BlobObservation PolygonObservation(const std::vector<Eigen::Vector2d>& poly) {
  BlobObservation o;
  const size_t n = poly.size();
  if (n < 3) return o;
  double A = 0, cx = 0, cy = 0, ixx = 0, iyy = 0, ixy = 0;
  // Moments about the first vertex, for numerical conditioning.
  const Eigen::Vector2d p0 = poly[0];
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = poly[i] - p0, b = poly[(i + 1) % n] - p0;
    const double c = a.x() * b.y() - b.x() * a.y();
    A += c;
    cx += (a.x() + b.x()) * c;
    cy += (a.y() + b.y()) * c;
    ixx += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * c;
    iyy += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * c;
    ixy += (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y()) * c;
  }
  A *= 0.5;
  if (std::fabs(A) < 1e-12) return o;
  cx /= 6 * A;
  cy /= 6 * A;
  ixx /= 12;
  iyy /= 12;
  ixy /= 24;
  o.centroid_px = p0 + Eigen::Vector2d(cx, cy);
  o.normalized_moments_px2 =
      Eigen::Vector3d(ixx / A - cx * cx, ixy / A - cx * cy, iyy / A - cy * cy);
  return o;
}

Status BoxLocalizerOptions::Check() const {
  if (max_iterations < 1 || max_iterations > 1000)
    return InvalidInput("box localizer: max_iterations in [1, 1000]");
  if (!(orientation_weight_px >= 0))
    return InvalidInput("box localizer: orientation_weight_px >= 0");
  if (!(camera1_weight >= 0 && camera1_weight <= 1) ||
      !(camera2_weight >= 0 && camera2_weight <= 1)) {
    return InvalidInput("box localizer: camera weights must be in [0, 1]");
  }
  if (!(support_plane_weight_px_per_m >= 0)) {
    return InvalidInput("box localizer: support_plane_weight_px_per_m >= 0");
  }
  if ((camera1_weight == 0 || camera2_weight == 0) && support_plane_weight_px_per_m == 0) {
    return InvalidInput(
        "box localizer: with one camera the depth is unobservable: set "
        "support_plane_weight_px_per_m");
  }
  if (!(yaw_step_deg > 0 && yaw_step_deg <= 90))
    return InvalidInput("box localizer: yaw_step_deg in (0, 90]");
  return Status::Ok();
}

Result<BoxFit> RefineBoxCentre(const StereoCalibration& calib, const Vec3& size_m,
                               const Vec3& p_C1_guess, const BlobObservation& obs1,
                               const BlobObservation& obs2, const BoxLocalizerOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!calib.has_table) return InvalidInput("box localizer: the calibration has no table frame");
  if (!size_m.allFinite() || (size_m.array() <= 0).any()) {
    return InvalidInput("box localizer: box size must be finite and positive");
  }
  if (!p_C1_guess.allFinite() || !obs1.centroid_px.allFinite() || !obs2.centroid_px.allFinite()) {
    return InvalidInput("box localizer: non-finite guess or observation");
  }
  const Model m{calib,      calib.X_C1T.linear(), calib.X_C1T.translation(),
                size_m / 2, calib.R_21,           calib.t_21_m};
  // Coarse yaw search at the guess (a box's silhouette is pi-periodic in yaw).
  double best_yaw = 0, best_cost = std::numeric_limits<double>::infinity();
  bool ok = false;
  for (double deg = 0; deg < 180; deg += options.yaw_step_deg) {
    const double yaw = deg * M_PI / 180;
    const auto r = Residual(m, p_C1_guess, yaw, obs1, obs2, options, &ok);
    if (ok && r.squaredNorm() < best_cost) {
      best_cost = r.squaredNorm();
      best_yaw = yaw;
    }
  }
  if (!std::isfinite(best_cost)) return Failed("box localizer: the box projects behind a camera");
  // Levenberg-Marquardt over (x, y, z, yaw).
  Eigen::Vector4d x(p_C1_guess.x(), p_C1_guess.y(), p_C1_guess.z(), best_yaw);
  auto eval = [&](const Eigen::Vector4d& v, bool* good) {
    return Residual(m, v.head<3>(), v[3], obs1, obs2, options, good);
  };
  Residuals r = eval(x, &ok);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    Eigen::Matrix<double, 9, 4> J;
    const double steps[4] = {1e-5, 1e-5, 1e-5, 1e-4};
    bool good = true;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d xp = x, xm = x;
      xp[k] += steps[k];
      xm[k] -= steps[k];
      bool g1 = false, g2 = false;
      J.col(k) = (eval(xp, &g1) - eval(xm, &g2)) / (2 * steps[k]);
      good = good && g1 && g2;
    }
    if (!good) break;
    const Eigen::Matrix4d H = J.transpose() * J;
    const Eigen::Vector4d g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix4d Hd = H;
      Hd.diagonal() += lambda * (H.diagonal().array() + 1e-9).matrix();
      const Eigen::Vector4d dx = -Hd.ldlt().solve(g);
      const Eigen::Vector4d xn = x + dx;
      bool g3 = false;
      const auto rn = eval(xn, &g3);
      if (g3 && rn.squaredNorm() < cost) {
        x = xn;
        r = rn;
        const double old = cost;
        cost = rn.squaredNorm();
        lambda = std::max(lambda / 3, 1e-9);
        improved = true;
        if (old - cost < 1e-10 * (1 + old)) it = options.max_iterations;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  BoxFit fit;
  fit.p_C1 = x.head<3>();
  fit.yaw_rad = std::fmod(std::fmod(x[3], M_PI) + M_PI, M_PI);
  const double used = 2 * ((options.camera1_weight > 0) + (options.camera2_weight > 0));
  fit.rms_px = used > 0 ? std::sqrt(r.head<4>().squaredNorm() / used) : 0.0;
  fit.iterations = it;
  return fit;
}

}  // namespace autograsp::perception
