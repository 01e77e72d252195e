#include "autograsp/sim/scenarios/board_views.h"

#include <algorithm>

namespace autograsp::sim::scenarios {

bool BoardInView(const sim::CameraTruth& cam, const Pose& X_W_board, const Vec3& span,
                 double margin_px) {
  const Pose X_CW = cam.X_WC.inverse();
  for (int i = 0; i < 4; ++i) {
    const Vec3 corner((i & 1) ? span.x() : 0, (i & 2) ? span.y() : 0, 0);
    const Vec3 p = X_CW * (X_W_board * corner);
    if (p.z() <= 0.05) return false;
    const double u = cam.fx * p.x() / p.z() + cam.cx, v = cam.fy * p.y() / p.z() + cam.cy;
    if (u < margin_px || v < margin_px || u > cam.width - 1 - margin_px ||
        v > cam.height - 1 - margin_px) {
      return false;
    }
  }
  return true;
}

Pose SampleBoardView(const sim::CameraTruth& cam1, const sim::CameraTruth& cam2,
                     const Vec3& span, const BoardViewRanges& o, Rng* rng_ptr) {
  Rng& rng = *rng_ptr;
  const Vec3 board_centre_B = 0.5 * span;
  const Vec3 p_mid = 0.5 * (cam1.X_WC.translation() + cam2.X_WC.translation());
  const Vec3 z_mid = (cam1.X_WC.linear().col(2) + cam2.X_WC.linear().col(2)).normalized();
  Vec3 x_mid = cam1.X_WC.linear().col(0);
  x_mid = (x_mid - x_mid.dot(z_mid) * z_mid).normalized();
  Mat3 R_WV;
  R_WV << x_mid, z_mid.cross(x_mid), z_mid;
  Pose X_W_board;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double d = rng.Uniform(o.min_distance_m, o.max_distance_m);
    const Vec3 offset(rng.Uniform(-o.max_offset_x_m, o.max_offset_x_m),
                      rng.Uniform(-o.max_offset_y_m, o.max_offset_y_m), d);
    const Mat3 R_VB = RotZ(rng.Uniform(-o.max_roll_rad, o.max_roll_rad)) *
                      RotX(rng.Uniform(-o.max_tilt_rad, o.max_tilt_rad)) *
                      RotY(rng.Uniform(-o.max_tilt_rad, o.max_tilt_rad));
    const Mat3 R_WB = R_WV * R_VB;
    const Vec3 p_W_centre = p_mid + R_WV * offset;
    X_W_board = MakePose(R_WB, p_W_centre - R_WB * board_centre_B);
    double z_min = X_W_board.translation().z();
    for (int c = 1; c < 4; ++c) {
      z_min = std::min(z_min,
                       (X_W_board * Vec3((c & 1) ? span.x() : 0, (c & 2) ? span.y() : 0, 0)).z());
    }
    if (z_min > o.min_height_m && BoardInView(cam1, X_W_board, span, o.margin_px) &&
        BoardInView(cam2, X_W_board, span, o.margin_px)) {
      break;
    }
  }
  return X_W_board;
}

}  // namespace autograsp::sim::scenarios
