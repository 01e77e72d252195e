// SimWorld: ground truth (eval only), camera truth and calibration props (board, cleared table).
#include <algorithm>
#include <cmath>

#include "autograsp/sim/sim_world_internal.h"

namespace autograsp::sim {
namespace {

Pose GeomPose(const mjData* d, int g) {
  return MakePose(RowMajor(d->geom_xmat + 9 * g), Vec3(d->geom_xpos + 3 * g));
}

BoxTruth Box(const mjModel* m, const mjData* d, const std::string& name, int geom) {
  BoxTruth b;
  b.name = name;
  b.X_WO = GeomPose(d, geom);
  b.half_size_m = GeomHalfExtents(m, geom);
  return b;
}

/// Far below the floor and beyond every camera's far plane.
const Vec3 kHiddenBoardPosition(0.0, 0.0, -30.0);

}  // namespace

GroundTruth SimWorld::ReadGroundTruth() const {
  Impl& w = *impl_;
  w.EnsureForward();
  const mjModel* m = w.m;
  const mjData* d = w.d;
  GroundTruth t;
  t.time_s = d->time;
  t.X_WB = MakePose(RowMajor(d->xmat + 9 * w.base_body), Vec3(d->xpos + 3 * w.base_body));
  t.X_WG =
      w.grip_site >= 0
          ? MakePose(RowMajor(d->site_xmat + 9 * w.grip_site), Vec3(d->site_xpos + 3 * w.grip_site))
          : MakePose(RowMajor(d->xmat + 9 * w.grip_body), Vec3(d->xpos + 3 * w.grip_body));
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const SceneObject& so = w.scene.objects[i];
    ObjectTruth o;
    o.name = so.name;
    o.box = Box(m, d, so.mjcf.body, w.objects[i].geom);
    for (size_t k = 0; k < w.objects.size(); ++k) {
      if (k != i && w.Touching(w.objects[i].body, w.objects[k].body)) {
        o.touching.push_back(w.scene.objects[k].name);
      }
    }
    t.objects.push_back(std::move(o));
  }
  t.table_top = Box(m, d, w.scene.table_body, w.table_top_geom);
  t.contacts = w.NamedContacts();
  t.limits = w.ReadLimits();
  t.chessboard_visible = w.board_visible;
  t.X_W_board = MakePose(RowMajor(d->xmat + 9 * w.board_body), Vec3(d->xpos + 3 * w.board_body));
  return t;
}

CameraTruth SimWorld::ReadCameraTruth(const std::string& camera) const {
  Impl& w = *impl_;
  const int index = w.CameraIndex(camera);
  const int c = w.camera_ids[index];
  w.EnsureForward();
  const mjModel* m = w.m;
  const mjData* d = w.d;
  CameraTruth t;
  t.name = camera;
  // MuJoCo's camera frame looks along -z with y up; OpenCV's optical frame has
  // z forward and y down: the same x, with y and z negated.
  const Mat3 R_W_mj = RowMajor(d->cam_xmat + 9 * c);
  const Mat3 R_mj_C = Eigen::Vector3d(1, -1, -1).asDiagonal();
  t.X_WC = MakePose(R_W_mj * R_mj_C, Vec3(d->cam_xpos + 3 * c));
  t.width = w.scene.image_width;
  t.height = w.scene.image_height;
  const double fovy_rad = m->cam_fovy[c] * M_PI / 180.0;  // MJCF fovy is always in degrees
  t.fy = 0.5 * t.height / std::tan(0.5 * fovy_rad);
  t.fx = t.fy;
  t.cx = 0.5 * t.width - 0.5;
  t.cy = 0.5 * t.height - 0.5;
  return t;
}

void SimWorld::SetChessboardPose(const Pose& X_W_board) {
  Impl& w = *impl_;
  const Vec3 p = X_W_board.translation();
  const Quat q(X_W_board.linear());
  const std::array<double, 4> wxyz = QuatToWxyz(q.normalized());
  for (int k = 0; k < 3; ++k) w.d->mocap_pos[3 * w.board_mocap + k] = p[k];
  for (int k = 0; k < 4; ++k) w.d->mocap_quat[4 * w.board_mocap + k] = wxyz[k];
  w.board_visible = true;
  w.forward_dirty = true;
}

void SimWorld::HideChessboard() {
  Impl& w = *impl_;
  for (int k = 0; k < 3; ++k) w.d->mocap_pos[3 * w.board_mocap + k] = kHiddenBoardPosition[k];
  const double identity[4] = {1, 0, 0, 0};
  for (int k = 0; k < 4; ++k) w.d->mocap_quat[4 * w.board_mocap + k] = identity[k];
  w.board_visible = false;
  w.forward_dirty = true;
}

const ChessboardSpec& SimWorld::chessboard_spec() const { return impl_->scene.chessboard; }

void SimWorld::ClearTable() {
  Impl& w = *impl_;
  // On the floor behind the robot (cameras look along +x), 0.3 m apart in a row.
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const ItemIds& item = w.objects[i];
    const double p[3] = {-1.0, -0.3 + 0.3 * static_cast<double>(i),
                         GeomHalfExtents(w.m, item.geom).z() + 0.001};
    if (item.qpos_adr >= 0) {
      mjtNum* q = w.d->qpos + item.qpos_adr;
      for (int k = 0; k < 3; ++k) q[k] = p[k];
      q[3] = 1;
      q[4] = q[5] = q[6] = 0;
      for (int k = 0; k < 6; ++k) w.d->qvel[item.qvel_adr + k] = 0;
    } else {
      for (int k = 0; k < 3; ++k) w.d->mocap_pos[3 * item.mocap + k] = p[k];
    }
  }
  w.forward_dirty = true;
}

}  // namespace autograsp::sim
