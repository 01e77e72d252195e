// SimWorld::Create: loading, name resolution, item placement and settling.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "autograsp/sim/scene_objects_internal.h"
#include "autograsp/sim/sim_world_internal.h"
#include "autograsp/sim/urdf_model_internal.h"

namespace autograsp::sim {
namespace {

/// MuJoCo prints warnings (and writes MUJOCO_LOG.TXT) by default; libraries do
/// not print (docs/design.md convention 9). SimWorld reads the warning counters in
/// mjData instead, so the global hook only has to stay quiet.
void QuietWarning(const char*) {}

void InstallQuietWarningHandler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = &QuietWarning; });
}

/// Resolves names against the compiled model; failures name the scene file,
/// the JSON field and the MJCF file.
class Resolver {
 public:
  Resolver(const mjModel* m, const SceneConfig& s) : m_(m), s_(s) {}

  int Id(mjtObj type, const std::string& name, const std::string& field) {
    const int id = mj_name2id(m_, type, name.c_str());
    if (id < 0 && status_.ok()) {
      status_ = InvalidInput("scene file " + s_.json_path + ": field '" + field + "': no " +
                             mju_type2Str(type) + " named '" + name + "' in " + s_.mjcf_path);
    }
    return id;
  }

  /// A box geom (half-sizes are then geom_size[0..2]).
  int BoxGeom(const std::string& name, const std::string& field) {
    const int g = Id(mjOBJ_GEOM, name, field);
    if (g >= 0 && m_->geom_type[g] != mjGEOM_BOX && status_.ok()) {
      status_ = InvalidInput("scene file " + s_.json_path + ": field '" + field + "': geom '" +
                             name + "' must be a box");
    }
    return g;
  }

  /// An object's geom: a box, cylinder (axis z) or sphere (GeomHalfExtents).
  int ItemGeom(const std::string& name, const std::string& field) {
    const int g = Id(mjOBJ_GEOM, name, field);
    const bool primitive =
        g >= 0 && (m_->geom_type[g] == mjGEOM_BOX || m_->geom_type[g] == mjGEOM_CYLINDER ||
                   m_->geom_type[g] == mjGEOM_SPHERE);
    if (g >= 0 && !primitive && status_.ok()) {
      status_ = InvalidInput("scene file " + s_.json_path + ": field '" + field + "': geom '" +
                             name + "' must be a box, cylinder or sphere");
    }
    return g;
  }

  /// An element the robot description names; `field` is its field there.
  int RobotId(mjtObj type, const std::string& name, const std::string& description,
              const std::string& field) {
    const int id = mj_name2id(m_, type, name.c_str());
    if (id < 0 && status_.ok()) {
      status_ = InvalidInput("scene file " + s_.json_path + ": field 'robot': " + s_.mjcf_path +
                             " has no " + mju_type2Str(type) + " named '" + name +
                             "' (robot description " + description + ", field '" + field +
                             "'); does the scene's MJCF include the package's model?");
    }
    return id;
  }

  void Fail(const std::string& field, const std::string& problem) {
    if (status_.ok()) {
      status_ = InvalidInput("scene file " + s_.json_path + ": field '" + field + "': " + problem);
    }
  }

  const Status& status() const { return status_; }

 private:
  const mjModel* m_;
  const SceneConfig& s_;
  Status status_;
};

ItemIds ResolveItem(Resolver& r, const mjModel* m, const ItemNames& names,
                    const std::string& field) {
  ItemIds ids;
  ids.body = r.Id(mjOBJ_BODY, names.body, field + ".body");
  ids.geom = r.ItemGeom(names.geom, field + ".geom");
  if (ids.body < 0 || ids.geom < 0) return ids;
  if (m->geom_bodyid[ids.geom] != ids.body)
    r.Fail(field + ".geom", "not a geom of body " + names.body);
  ids.mocap = m->body_mocapid[ids.body];
  if (m->body_jntnum[ids.body] == 1 && m->jnt_type[m->body_jntadr[ids.body]] == mjJNT_FREE) {
    ids.qpos_adr = m->jnt_qposadr[m->body_jntadr[ids.body]];
    ids.qvel_adr = m->jnt_dofadr[m->body_jntadr[ids.body]];
  }
  if (ids.mocap < 0 && ids.qpos_adr < 0) {
    r.Fail(field + ".body", "body " + names.body + " must have a free joint or be a mocap body");
  }
  return ids;
}

/// Resolves joints and the actuators driving them, named by the robot
/// description at `field` (e.g. "chains[0]").
void ResolveJoints(Resolver& r, const mjModel* m, const std::vector<std::string>& joints,
                   const std::vector<std::string>& actuators, const std::string& description,
                   const std::string& field, std::vector<int>& qadr, std::vector<int>& dadr,
                   std::vector<int>& act) {
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    const int j = r.RobotId(mjOBJ_JOINT, joints[i], description, field + ".joints" + k);
    const int a = r.RobotId(mjOBJ_ACTUATOR, actuators[i], description, field + ".actuators" + k);
    if (j < 0 || a < 0) return;
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      r.Fail("robot", "actuator " + actuators[i] + " does not drive joint " + joints[i] +
                          " (robot description " + description + ")");
      return;
    }
    qadr.push_back(m->jnt_qposadr[j]);
    dadr.push_back(m->jnt_dofadr[j]);
    act.push_back(a);
  }
}

/// A finger motor on a tendon must pull it over at least one of the finger's
/// joints (`joint_ids`); for a motor shared by fingers this is what makes it
/// drive each of them. A joint motor was checked against the finger on load.
bool TendonSpansFinger(Resolver& r, const mjModel* m, int act, const std::vector<int>& joint_ids,
                       const std::string& rpath, const std::string& ff) {
  if (m->actuator_trntype[act] != mjTRN_TENDON) return true;
  const int t = m->actuator_trnid[2 * act];
  for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
    if (m->wrap_type[w] == mjWRAP_JOINT &&
        std::find(joint_ids.begin(), joint_ids.end(), m->wrap_objid[w]) != joint_ids.end()) {
      return true;
    }
  }
  const char* tendon = mj_id2name(m, mjOBJ_TENDON, t);
  r.Fail("robot", "robot description " + rpath + ", field '" + ff + ".actuator': actuator " +
                      mj_id2name(m, mjOBJ_ACTUATOR, act) + " pulls tendon " +
                      (tendon ? tendon : std::to_string(t)) +
                      ", which spans no joint of the finger");
  return false;
}

/// The multi-finger hand's joints, motors, couplings (joint equality
/// constraints among a finger's joints) and strain gauges.
void ResolveMultiFingerHand(Resolver& r, const mjModel* m, const robot::HandDescription& hand,
                            const std::string& rpath, const std::string& field, MultiHandIds& h) {
  h.description = &hand;
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    const robot::FingerDescription& fd = hand.fingers[f];
    const std::string ff = field + ".fingers[" + std::to_string(f) + "]";
    FingerIds ids;
    ids.description = &fd;
    std::vector<int> joint_ids;
    for (size_t k = 0; k < fd.joints.size(); ++k) {
      const int j =
          r.RobotId(mjOBJ_JOINT, fd.joints[k], rpath, ff + ".joints[" + std::to_string(k) + "]");
      if (j < 0) return;
      joint_ids.push_back(j);
      ids.qadr.push_back(m->jnt_qposadr[j]);
      ids.dadr.push_back(m->jnt_dofadr[j]);
      ids.body.push_back(m->jnt_bodyid[j]);
      h.joint_names.push_back(fd.joints[k]);
    }
    ids.act = r.RobotId(mjOBJ_ACTUATOR, fd.actuator, rpath, ff + ".actuator");
    if (ids.act < 0) return;
    if (!TendonSpansFinger(r, m, ids.act, joint_ids, rpath, ff)) return;
    // Fingers sharing one motor (an underactuated hand) list it once.
    if (std::find(h.actuators.begin(), h.actuators.end(), ids.act) == h.actuators.end()) {
      h.actuator_names.push_back(fd.actuator);
      h.actuators.push_back(ids.act);
    }
    for (int e = 0; e < m->neq; ++e) {
      const auto in_finger = [&](int j) {
        return std::find(joint_ids.begin(), joint_ids.end(), j) != joint_ids.end();
      };
      if (m->eq_type[e] == mjEQ_JOINT && in_finger(m->eq_obj1id[e]) && in_finger(m->eq_obj2id[e])) {
        // joint1 = a1 * joint2 must be the description's coupling[i1] / coupling[i2].
        const auto index = [&](int j) {
          return static_cast<size_t>(std::find(joint_ids.begin(), joint_ids.end(), j) -
                                     joint_ids.begin());
        };
        const double expected =
            fd.coupling[index(m->eq_obj1id[e])] / fd.coupling[index(m->eq_obj2id[e])];
        const double a1 = m->eq_data[e * mjNEQDATA + 1];
        if (std::fabs(a1 - expected) > 1e-6) {
          const char* name = mj_id2name(m, mjOBJ_EQUALITY, e);
          r.Fail("robot", "robot description " + rpath + ", field '" + ff +
                              ".coupling': the model's coupling constraint " +
                              (name ? name : std::to_string(e)) + " has ratio " +
                              std::to_string(a1) + ", the description " + std::to_string(expected));
          return;
        }
        ids.couplings.push_back(e);
        ids.nominal_offset.push_back(m->eq_data[e * mjNEQDATA]);
      }
    }
    if (!fd.strain_sensor.empty()) {
      const auto it = std::find(fd.joints.begin(), fd.joints.end(), fd.strain_sensor);
      if (it == fd.joints.end()) {
        r.Fail("robot", "robot description " + rpath + ", field '" + ff + ".strain_sensor': '" +
                            fd.strain_sensor +
                            "' is not one of the finger's joints (the gauged joint)");
        return;
      }
      ids.strain_dof = ids.dadr[static_cast<size_t>(it - fd.joints.begin())];
    }
    h.fingers.push_back(std::move(ids));
  }
  if (!hand.spread_joint.empty()) {
    const int j = r.RobotId(mjOBJ_JOINT, hand.spread_joint, rpath, field + ".spread_joint");
    const int a =
        r.RobotId(mjOBJ_ACTUATOR, hand.spread_actuator, rpath, field + ".spread_actuator");
    if (j < 0 || a < 0) return;
    h.spread_qadr = m->jnt_qposadr[j];
    h.spread_dadr = m->jnt_dofadr[j];
    h.spread_act = a;
    h.joint_names.push_back(hand.spread_joint);
    h.actuator_names.push_back(hand.spread_actuator);
    h.actuators.push_back(a);
  }
  h.applied.assign(h.actuators.size(), 0.0);
}

/// The devices described at sites (`frame`): F/T sensors, tactile pads.
template <class Description>
void ResolveSiteDevices(Resolver& r, const mjModel* m, const std::vector<Description>& described,
                        const std::string& rpath, const std::string& field,
                        std::vector<SiteDeviceIds<Description>>& out) {
  for (size_t i = 0; i < described.size(); ++i) {
    SiteDeviceIds<Description> ids;
    ids.description = &described[i];
    ids.site = r.RobotId(mjOBJ_SITE, described[i].frame, rpath,
                         field + "[" + std::to_string(i) + "].frame");
    if (ids.site >= 0) ids.body = m->site_bodyid[ids.site];
    out.push_back(ids);
  }
}

/// Puts the hand at its start, at rest: a parallel jaw's fingers at
/// home_opening_m; a multi-finger hand's joints at 0 (open), within their limits.
void SetHandHome(const mjModel* m, mjData* d, const SimWorld::Impl& w) {
  if (w.jaw.description) {
    for (int i = 0; i < 2; ++i) {
      d->qpos[w.jaw.qadr[i]] = w.jaw.home_m;
      d->qvel[w.jaw.dadr[i]] = 0;
    }
    return;
  }
  const auto home = [&](int qadr, int dadr) {
    double q = 0;
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_qposadr[j] == qadr && m->jnt_limited[j]) {
        q = std::clamp(q, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      }
    }
    d->qpos[qadr] = q;
    d->qvel[dadr] = 0;
  };
  for (const FingerIds& f : w.multi.fingers) {
    for (size_t k = 0; k < f.qadr.size(); ++k) home(f.qadr[k], f.dadr[k]);
  }
  if (w.multi.spread_qadr >= 0) home(w.multi.spread_qadr, w.multi.spread_dadr);
}

/// Index of the named chain in the description.
size_t ChainIndex(const robot::RobotDescription& d, const std::string& name) {
  for (size_t i = 0; i < d.chains.size(); ++i) {
    if (d.chains[i].name == name) return i;
  }
  return d.chains.size();
}

/// Half-extent of box geom g along unit world direction a.
double HalfExtentAlong(const mjModel* m, const mjData* d, int g, const Vec3& a) {
  const Mat3 R = RowMajor(d->geom_xmat + 9 * g);
  double h = 0;
  for (int k = 0; k < 3; ++k) h += std::fabs(R.col(k).dot(a)) * m->geom_size[3 * g + k];
  return h;
}

void SetYawQuat(double yaw, mjtNum* wxyz) {
  wxyz[0] = std::cos(0.5 * yaw);
  wxyz[1] = 0;
  wxyz[2] = 0;
  wxyz[3] = std::sin(0.5 * yaw);
}

/// Puts a box item on the table top at (x, y, yaw), at rest.
void PlaceItem(const mjModel* m, mjData* d, const ItemIds& item, const PlanarPose& p,
               double table_top_z) {
  // A small gap so that nothing starts in penetration; settling closes it.
  const double z = table_top_z + GeomHalfExtents(m, item.geom).z() + 0.0005;
  if (item.qpos_adr >= 0) {
    mjtNum* q = d->qpos + item.qpos_adr;
    q[0] = p.x_m;
    q[1] = p.y_m;
    q[2] = z;
    SetYawQuat(p.yaw_rad, q + 3);
    for (int k = 0; k < 6; ++k) d->qvel[item.qvel_adr + k] = 0;
  } else {
    d->mocap_pos[3 * item.mocap + 0] = p.x_m;
    d->mocap_pos[3 * item.mocap + 1] = p.y_m;
    d->mocap_pos[3 * item.mocap + 2] = z - 0.0005;  // fixed: exactly on the table
    SetYawQuat(p.yaw_rad, d->mocap_quat + 4 * item.mocap);
  }
}

}  // namespace

/// Draws this robot instance and applies it to the model: camera mounts
/// (cam_pos/cam_quat in their parent bodies), encoder offsets (kept in w, added
/// on reading), the object's mass and friction.
void SimWorld::Impl::ApplyInstanceErrors(const InstanceErrorOptions& o, Rng& rng) {
  Impl& w = *this;
  mjModel* m = w.m;
  InstanceTruth& t = w.instance;
  t.enabled = o.enabled;
  t.cameras = w.camera_names;
  ChainIds& arm = w.chains[w.manipulator];
  const int n = static_cast<int>(arm.qadr.size());
  arm.encoder_offset = Eigen::VectorXd::Zero(n);
  t.camera_mount_error.assign(w.camera_ids.size(), Pose::Identity());
  t.object_mass_scale.assign(w.objects.size(), 1.0);
  t.object_friction_scale.assign(w.objects.size(), 1.0);
  if (!o.enabled) {
    t.encoder_offset_rad = arm.encoder_offset;
    return;
  }
  // MuJoCo's camera frame (looks along -z, y up) and the optical frame C differ
  // by F = diag(1, -1, -1): X_body_C = X_body_mj * F.
  const Mat3 F = Vec3(1, -1, -1).asDiagonal();
  for (size_t i = 0; i < w.camera_ids.size(); ++i) {
    const int c = w.camera_ids[i];
    const Pose E = DrawMountError(o.camera_position_sigma_m, o.camera_rotation_sigma_rad, &rng);
    t.camera_mount_error[i] = E;
    const Quat q_nom = QuatFromWxyz({m->cam_quat[4 * c], m->cam_quat[4 * c + 1],
                                     m->cam_quat[4 * c + 2], m->cam_quat[4 * c + 3]});
    const Pose X_body_mj =
        MakePose(q_nom.normalized().toRotationMatrix(), Vec3(m->cam_pos + 3 * c));
    const Pose X_body_C = X_body_mj * MakePose(F, Vec3::Zero()) * E;
    const Pose X_body_mj_true = X_body_C * MakePose(F, Vec3::Zero());
    const Quat q_true(X_body_mj_true.linear());
    const std::array<double, 4> wxyz = QuatToWxyz(q_true.normalized());
    for (int k = 0; k < 3; ++k) m->cam_pos[3 * c + k] = X_body_mj_true.translation()[k];
    for (int k = 0; k < 4; ++k) m->cam_quat[4 * c + k] = wxyz[k];
  }
  for (int i = 0; i < n; ++i) arm.encoder_offset[i] = rng.Normal(o.encoder_offset_sigma_rad);
  t.encoder_offset_rad = arm.encoder_offset;
  // Each object that moves gets its own mass and friction, in scene order.
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const ItemIds& item = w.objects[i];
    if (item.qpos_adr < 0) continue;  // fixed (mocap): neither matters
    t.object_mass_scale[i] = rng.Uniform(o.mass_scale_min, o.mass_scale_max);
    t.object_friction_scale[i] = rng.Uniform(o.friction_scale_min, o.friction_scale_max);
    m->body_mass[item.body] *= t.object_mass_scale[i];
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * item.body + k] *= t.object_mass_scale[i];
    m->geom_friction[3 * item.geom] *= t.object_friction_scale[i];
  }
}

Result<std::unique_ptr<SimWorld>> SimWorld::Create(const SimOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  Result<SceneConfig> scene = LoadSceneConfig(options.scene_path);
  if (!scene.ok()) return scene.status();
  InstallQuietWarningHandler();

  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->scene = std::move(scene).value();
  const SceneConfig& s = impl->scene;
  if (!std::filesystem::exists(s.mjcf_path)) {
    return NotFound("scene file " + s.json_path + ": field 'mjcf': no file " + s.mjcf_path);
  }
  Impl& w = *impl;

  // ---- the robot package, then the scene's model (which includes the package's) ----
  Result<robot::RobotPackage> package = robot::LoadRobotPackage(s.robot_package);
  if (!package.ok()) {
    return Status(package.status().code(),
                  "scene file " + s.json_path + ": field 'robot': " + package.status().message());
  }
  w.robot = std::make_unique<robot::RobotPackage>(std::move(package).value());
  Result<std::string> built = internal::BuiltObjectsMjcf(s);
  if (!built.ok()) return built.status();
  Result<mjModel*> loaded = internal::LoadSceneModel(s.mjcf_path, w.robot->model, *built);
  if (!loaded.ok()) {
    return Status(loaded.status().code(),
                  "scene file " + s.json_path + ": field 'mjcf': " + loaded.status().message());
  }
  impl->m = *loaded;
  impl->d = mj_makeData(impl->m);
  const mjModel* m = impl->m;
  mjData* d = impl->d;
  const robot::RobotDescription& rd = w.robot->description;
  const std::string& rpath = rd.path;
  const robot::ChainDescription& arm = rd.manipulator_chain();
  const robot::HandDescription& hand = rd.manipulator_hand();
  if (arm.control != robot::ControlMode::kTorque) {
    return InvalidInput("robot description " + rpath + ": the sim drives the manipulator chain " +
                        arm.name + " by joint torques only; its control is '" +
                        robot::ControlModeName(arm.control) + "'");
  }

  // ---- names -> ids ----
  Resolver r(m, s);
  w.base_body = r.RobotId(mjOBJ_BODY, rd.base, rpath, "base");
  // The tool frame G is a site (MJCF) or a body (a URDF's fixed tool link).
  w.grip_site = mj_name2id(m, mjOBJ_SITE, rd.tool_frame.c_str());
  if (w.grip_site < 0) {
    w.grip_body = r.RobotId(mjOBJ_BODY, rd.tool_frame, rpath, "manipulator.tool_frame");
  }
  w.table_body = r.Id(mjOBJ_BODY, s.table_body, "table.body");
  w.table_top_geom = r.BoxGeom(s.table_top_geom, "table.top_geom");
  w.body_object.assign(m->nbody, -1);
  for (size_t i = 0; i < s.objects.size(); ++i) {
    w.objects.push_back(ResolveItem(r, m, s.objects[i].mjcf, "objects[" + std::to_string(i) + "]"));
    if (w.objects.back().body >= 0) w.body_object[w.objects.back().body] = static_cast<int>(i);
  }
  w.board_body = r.Id(mjOBJ_BODY, s.chessboard.body, "chessboard.body");
  if (w.board_body >= 0) {
    w.board_mocap = m->body_mocapid[w.board_body];
    if (w.board_mocap < 0)
      r.Fail("chessboard.body", "body " + s.chessboard.body + " must be mocap");
  }
  w.manipulator = ChainIndex(rd, arm.name);
  for (size_t c = 0; c < rd.chains.size(); ++c) {
    const robot::ChainDescription& chain = rd.chains[c];
    const std::string field = "chains[" + std::to_string(c) + "]";
    if (c != w.manipulator && chain.control != robot::ControlMode::kPosition) {
      return InvalidInput("robot description " + rpath + ": field '" + field +
                          ".control': the sim drives chains other than the manipulator with "
                          "position servos only; chain " +
                          chain.name + " is '" + robot::ControlModeName(chain.control) + "'");
    }
    ChainIds ids;
    ids.description = &chain;
    ResolveJoints(r, m, chain.joints, chain.actuators, rpath, field, ids.qadr, ids.dadr, ids.act);
    ids.encoder_offset = Eigen::VectorXd::Zero(static_cast<int>(chain.joints.size()));
    w.chains.push_back(std::move(ids));
  }
  const size_t hand_index = static_cast<size_t>(
      std::find_if(rd.hands.begin(), rd.hands.end(),
                   [&](const robot::HandDescription& h) { return h.name == hand.name; }) -
      rd.hands.begin());
  const std::string hand_field = "hands[" + std::to_string(hand_index) + "]";
  std::vector<int> fq, fd, fa;
  if (hand.kind == robot::HandKind::kParallelJaw) {
    ResolveJoints(r, m, hand.joints, hand.actuators, rpath, hand_field, fq, fd, fa);
    w.jaw.description = &hand;
    w.jaw.home_m = hand.home_opening_m;
    std::array<int, 2>& pads = w.jaw.pad_geom;
    for (int i = 0; i < 2; ++i) {
      pads[i] = r.RobotId(mjOBJ_GEOM, hand.pads[i], rpath,
                          hand_field + ".pads[" + std::to_string(i) + "]");
      if (pads[i] >= 0 && m->geom_type[pads[i]] != mjGEOM_BOX) {
        r.Fail("robot", "finger pad " + hand.pads[i] + " must be a box geom (robot description " +
                            rpath + ")");
      }
      if (pads[i] >= 0) w.jaw.finger_body[i] = m->geom_bodyid[pads[i]];
    }
  } else {
    ResolveMultiFingerHand(r, m, hand, rpath, hand_field, w.multi);
  }
  ResolveSiteDevices(r, m, rd.ft_sensors, rpath, "ft_sensors", w.ft_sensors);
  ResolveSiteDevices(r, m, rd.tactile_arrays, rpath, "tactile_arrays", w.tactile_pads);
  for (size_t i = 0; i < rd.cameras.size(); ++i) {
    w.camera_names.push_back(rd.cameras[i].name);
    w.camera_ids.push_back(r.RobotId(mjOBJ_CAMERA, rd.cameras[i].name, rpath,
                                     "cameras[" + std::to_string(i) + "].name"));
  }
  for (const std::string& cam : s.world_cameras) {
    w.camera_names.push_back(cam);
    w.camera_ids.push_back(r.Id(mjOBJ_CAMERA, cam, "world_cameras"));
  }
  AG_RETURN_IF_ERROR(r.status());
  for (size_t i = 0; i < fq.size(); ++i) {
    w.jaw.qadr[i] = fq[i];
    w.jaw.dadr[i] = fd[i];
    w.jaw.act[i] = fa[i];
  }
  for (size_t i = 0; i < rd.cameras.size(); ++i) {
    const robot::CameraDescription& cam = rd.cameras[i];
    if (cam.width != s.image_width || cam.height != s.image_height) {
      return InvalidInput("robot description " + rpath + ": field 'cameras[" + std::to_string(i) +
                          "]': camera " + cam.name + " is " + std::to_string(cam.width) + "x" +
                          std::to_string(cam.height) + " but scene file " + s.json_path +
                          " renders " + std::to_string(s.image_width) + "x" +
                          std::to_string(s.image_height));
    }
  }

  // ---- options that depend on the model ----
  const double period_steps = options.control_period_s / m->opt.timestep;
  w.steps_per_period = static_cast<int>(std::lround(period_steps));
  if (w.steps_per_period < 1 || std::fabs(period_steps - w.steps_per_period) > 1e-6) {
    return InvalidInput("SimOptions.control_period_s: " + std::to_string(options.control_period_s) +
                        " s is not a whole multiple of the MJCF timestep " +
                        std::to_string(m->opt.timestep) + " s (" + s.mjcf_path + ")");
  }
  if (s.image_width > m->vis.global.offwidth || s.image_height > m->vis.global.offheight) {
    return InvalidInput("scene file " + s.json_path + ": field 'image': " +
                        std::to_string(s.image_width) + "x" + std::to_string(s.image_height) +
                        " exceeds the MJCF offscreen buffer (<visual><global offwidth offheight>)");
  }

  // ---- seeds: one stream each for placement, lighting and sensor noise ----
  Rng master(options.seed);
  const uint64_t placement_seed = master.NextSeed();
  Rng light_rng(master.NextSeed());
  w.noise_rng = Rng(master.NextSeed());
  w.fault_rng = Rng(master.NextSeed());
  Rng instance_rng(master.NextSeed());
  w.stream_rng = Rng(master.NextSeed());
  w.sweep_fault_rng = Rng(master.NextSeed());
  w.ApplyInstanceErrors(options.instance_errors, instance_rng);
  w.ApplyModelFaults();

  if (options.randomize_lighting) {
    const double j = options.light_intensity_jitter;
    for (int l = 0; l < m->nlight; ++l) {
      const double f = 1.0 + light_rng.Uniform(-j, j);
      for (int k = 0; k < 3; ++k) {
        w.m->light_diffuse[3 * l + k] = static_cast<float>(m->light_diffuse[3 * l + k] * f);
        w.m->light_ambient[3 * l + k] = static_cast<float>(m->light_ambient[3 * l + k] * f);
      }
    }
    const double f = 1.0 + light_rng.Uniform(-j, j);
    for (int k = 0; k < 3; ++k) {
      w.m->vis.headlight.diffuse[k] = static_cast<float>(m->vis.headlight.diffuse[k] * f);
      w.m->vis.headlight.ambient[k] = static_cast<float>(m->vis.headlight.ambient[k] * f);
    }
  }

  // ---- initial state ----
  mj_resetData(m, d);
  for (const ChainIds& c : w.chains) {
    for (size_t i = 0; i < c.qadr.size(); ++i) d->qpos[c.qadr[i]] = c.description->home_q[i];
  }
  SetHandHome(m, d, w);
  mj_forward(m, d);
  {
    const Mat3 R = RowMajor(d->geom_xmat + 9 * w.table_top_geom);
    if (R.col(2).z() < 1 - 1e-9) r.Fail("table.top_geom", "the table top box must be level");
    w.table_top_z_m =
        d->geom_xpos[3 * w.table_top_geom + 2] + m->geom_size[3 * w.table_top_geom + 2];
  }
  // Pad gap at zero finger travel: the fingers slide along the pad-to-pad axis.
  if (w.jaw.description) {
    const std::array<int, 2>& pads = w.jaw.pad_geom;
    const Vec3 pl(d->geom_xpos + 3 * pads[0]);
    const Vec3 pr(d->geom_xpos + 3 * pads[1]);
    const Vec3 a = (pl - pr).normalized();
    const Vec3 axis_l(d->xaxis + 3 * m->actuator_trnid[2 * w.jaw.act[0]]);
    const Vec3 axis_r(d->xaxis + 3 * m->actuator_trnid[2 * w.jaw.act[1]]);
    if (axis_l.dot(a) < 0.999 || axis_r.dot(a) > -0.999) {
      r.Fail("robot", "the finger joints of hand " + hand.name +
                          " must slide apart along the pad-to-pad axis");
    }
    const double gap_now =
        (pl - pr).dot(a) - HalfExtentAlong(m, d, pads[0], a) - HalfExtentAlong(m, d, pads[1], a);
    w.jaw.gap0_m = gap_now - d->qpos[w.jaw.qadr[0]] - d->qpos[w.jaw.qadr[1]];
  }
  AG_RETURN_IF_ERROR(r.status());

  AG_RETURN_IF_ERROR(w.DrawScene(placement_seed));
  for (size_t i = 0; i < w.objects.size(); ++i) {
    PlaceItem(m, d, w.objects[i], w.placements[i], w.table_top_z_m);
  }
  mj_forward(m, d);

  // Held chains: servos with gravity feed-forward at their home_q.
  for (size_t c = 0; c < w.chains.size(); ++c) {
    if (c != w.manipulator) w.SetServoTargets(w.chains[c], w.chains[c].description->home_q);
  }

  std::unique_ptr<SimWorld> world(new SimWorld(std::move(impl)));
  world->HideChessboard();

  w.ResetContacts();  // sized for the objects; cleared again after settling
  // ---- settle: items come to rest; the manipulator and fingers are held at home ----
  const int settle_steps = static_cast<int>(std::lround(s.settle_s / m->opt.timestep));
  for (int k = 0; k < settle_steps; ++k) {
    AG_RETURN_IF_ERROR(w.Step());
    const ChainIds& arm_ids = w.chains[w.manipulator];
    for (size_t i = 0; i < arm_ids.qadr.size(); ++i) {
      d->qpos[arm_ids.qadr[i]] = arm.home_q[i];
      d->qvel[arm_ids.dadr[i]] = 0;
    }
    SetHandHome(m, d, w);
  }
  d->time = 0;
  w.ResetContacts();
  w.StartLimitMonitor();
  w.forward_dirty = true;
  w.CreateDrivers();
  w.EnsureForward();  // the first samples describe the settled state
  w.SampleStreams();
  return world;
}

}  // namespace autograsp::sim
