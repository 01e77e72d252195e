#pragma once
/// RobotModel: the robot's own description (kinematic tree, joints, inertials,
/// sites, actuators) read from an MJCF or a URDF file with tinyxml2. This is the
/// model the autonomy stack reasons with; it never comes from the simulator
/// (docs/design.md, the honesty rule). Const after loading and cheap to share by
/// const reference.
///
/// URDF (LoadUrdf; the subset is listed there): links are bodies, joints move
/// their child link, <transmission>s are the actuators, collision primitives are
/// geoms().
///
/// Supported MJCF subset (anything outside it that would change kinematics or
/// dynamics is an InvalidInput naming the file, line and element):
///   <compiler angle="radian"> (required; degrees are rejected), autolimits;
///   <default> with nested classes; class= on joints/sites/actuators, childclass=
///   on bodies; <worldbody>/<body> with pos and one of quat, axisangle, xyaxes,
///   zaxis (euler is rejected); <joint> hinge/slide (also ball/free, recorded but
///   not usable in an ArmKinematics chain), <freejoint>; <inertial> (pos, optional
///   orientation, mass, diaginertia or fullinertia); <site>; <include file>;
///   <actuator> motor/position/velocity/general with joint, gear, ctrlrange,
///   forcerange; <geom> box, cylinder, sphere and capsule (size, pos and
///   orientation or fromto, contype/conaffinity, from the element or its class)
///   as geoms(); geoms of other types (mesh, ellipsoid, plane, hfield) are listed
///   in unsupported_geoms(). Cameras, lights, assets and other sections are
///   ignored, and geoms give no mass: bodies get their mass only from an
///   explicit <inertial>.
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"

namespace autograsp::robot {

/// The file format a model was read from.
enum class ModelFormat { kMjcf, kUrdf };

/// Kind of joint, as in MJCF.
enum class JointType { kHinge, kSlide, kBall, kFree };

/// Stable lowercase name of a joint type ("hinge", "slide", "ball", "free").
const char* JointTypeName(JointType type);

/// Mass properties of one body, in the body frame B.
struct Inertial {
  bool specified = false;     ///< false when the body had no <inertial> (then massless)
  double mass_kg = 0;         ///< kg
  Vec3 p_BCm = Vec3::Zero();  ///< centre of mass in B, m
  /// Rotational inertia about the centre of mass, expressed in B, kg m^2.
  Mat3 I_BCm_B = Mat3::Zero();
};

/// One joint. Its motion is applied in the frame of the body it moves, about (hinge)
/// or along (slide) `axis_B` through the anchor `pos_B`; at q = ref the body sits
/// at its model pose (MuJoCo's qpos0).
struct Joint {
  std::string name;  ///< may be empty for unnamed joints
  JointType type = JointType::kHinge;
  int body = -1;                                            ///< index of the body this joint moves
  Vec3 pos_B = Vec3::Zero();                                ///< anchor in the body frame, m
  Vec3 axis_B = Vec3::UnitZ();                              ///< unit axis in the body frame
  bool limited = false;                                     ///< whether [lower, upper] applies
  double lower = -std::numeric_limits<double>::infinity();  ///< rad (hinge) or m (slide)
  double upper = std::numeric_limits<double>::infinity();   ///< rad (hinge) or m (slide)
  double ref = 0;                                           ///< reference position, rad or m
  double damping = 0;   ///< viscous damping, N m s/rad (hinge) or N s/m (slide)
  double armature = 0;  ///< rotor inertia added to the joint, kg m^2 (hinge) or kg (slide)
  /// URDF <limit effort>: largest joint effort, N m (hinge) or N (slide); +inf when
  /// not given (always for MJCF, whose effort limits are the actuators').
  double effort_limit = std::numeric_limits<double>::infinity();
  /// URDF <limit velocity>: largest joint speed, rad/s or m/s; +inf when not given
  /// (always for MJCF; robot.json's max_velocity_rad_s is what planning uses).
  double velocity_limit = std::numeric_limits<double>::infinity();
  int source_line = 0;  ///< line of the <joint> element, for messages
};

/// One body of the kinematic tree. Body 0 is the world (MJCF <worldbody>).
struct Body {
  std::string name;              ///< "world" for body 0; may be empty for unnamed bodies
  int parent = -1;               ///< parent body index; -1 for the world
  Pose X_PB = Pose::Identity();  ///< pose of this body in its parent at the joints' ref
  Inertial inertial;             ///< explicit <inertial> (mass_kg = 0 when absent)
  std::vector<int> joints;       ///< indices of the joints of this body, in file order
  std::vector<int> children;     ///< child body indices
  std::vector<int> sites;        ///< site indices attached to this body
};

/// A named frame fixed to a body (e.g. the grasp frame G or a camera's optical frame).
struct Site {
  std::string name;
  int body = -1;                 ///< index of the body it is attached to
  Pose X_BS = Pose::Identity();  ///< pose of the site in the body frame
};

/// Kind of a collision primitive.
enum class GeomType { kBox, kCylinder, kSphere, kCapsule };

/// Stable lowercase name of a geom type ("box", "cylinder", "sphere", "capsule").
const char* GeomTypeName(GeomType type);

/// One geometric primitive fixed to a body: a URDF <collision> element or an
/// MJCF <geom>. A cylinder's or capsule's axis is the geom frame's z, centred
/// on its origin; a box is centred too.
struct Geom {
  std::string name;  ///< the <collision name> or <geom name>; may be empty
  int body = -1;     ///< index of the body it is fixed to
  GeomType type = GeomType::kBox;
  Pose X_BG = Pose::Identity();    ///< pose of the geom frame in the body frame
  Vec3 box_size_m = Vec3::Zero();  ///< box: full edge lengths along geom x, y, z, m
  double radius_m = 0;             ///< cylinder, sphere, capsule: radius, m
  /// Cylinder: full length along geom z; capsule: distance between the centres
  /// of its two end caps (MJCF: twice the half-length, or |to - from|), m.
  double length_m = 0;
  /// False for geoms that take part in no contact (MJCF contype = conaffinity =
  /// 0: visual geometry such as a camera mast); always true for URDF <collision>.
  bool collides = true;
  int source_line = 0;  ///< line of the element, for messages
};

/// An MJCF geom whose shape geoms() cannot hold (mesh, ellipsoid, plane,
/// hfield, sdf): kept so that a collision model can refuse a link it cannot cover.
struct UnsupportedGeom {
  std::string description;  ///< "file:line: <geom name=\"...\">: type mesh"
  int body = -1;            ///< index of the body it is fixed to
  bool collides = true;     ///< as Geom::collides
};

/// An actuator acting on a joint. The generalized force it can apply on the joint
/// is gear * force, with force limited by ctrlrange (motor/general, gain 1) and by
/// forcerange.
struct Actuator {
  std::string name;
  std::string type;  ///< "motor", "position", "velocity" or "general"
  int joint = -1;    ///< driven joint index; -1 for non-joint transmissions
  double gear = 1;   ///< first gear entry (joint effort per unit actuator force)
  bool ctrl_limited = false;
  double ctrl_lower = 0,
         ctrl_upper = 0;  ///< control range (N m for motors, rad for position servos)
  bool force_limited = false;
  double force_lower = 0, force_upper = 0;  ///< actuator force range, N m or N (before gear)
  double kp = 0;                            ///< position gain (position actuators), N m/rad
  double kv = 0;                            ///< velocity gain (velocity actuators), N m s/rad
  /// Largest |joint effort| available in both directions, N m (hinge) or N
  /// (slide); +inf when nothing limits it.
  double SymmetricEffortLimit() const;
};

/// The robot description: bodies (tree), joints, sites, actuators and (URDF)
/// collision geoms, indexed and by name. Const after loading. Build with Load,
/// LoadMjcf / ParseMjcfString or LoadUrdf / ParseUrdfString.
class RobotModel {
 public:
  /// Loads a model file by its extension: ".urdf" as URDF (LoadUrdf), anything
  /// else as MJCF (LoadMjcf).
  static Result<RobotModel> Load(const std::string& path);

  /// Loads an MJCF file. Include files are resolved relative to the including
  /// file (then, as MuJoCo does, to the main file's directory). Errors are
  /// kInvalidInput (malformed or unsupported content: "file:line: <element>:
  /// problem") or kNotFound (missing file).
  static Result<RobotModel> LoadMjcf(const std::string& path);
  /// Parses MJCF text. `source_name` is used in messages; includes resolve
  /// relative to `base_dir`.
  static Result<RobotModel> ParseMjcfString(const std::string& xml,
                                            const std::string& base_dir = ".",
                                            const std::string& source_name = "<string>");

  /// Loads a URDF file. Supported: <link> with <inertial> (origin xyz rpy, mass,
  /// inertia) and <collision> primitives (box, cylinder, sphere; a mesh is an
  /// error), <joint> revolute / continuous / prismatic / fixed / floating with
  /// <origin xyz rpy> (rpy: R = Rz(yaw) Ry(pitch) Rx(roll)), <axis>, <limit>
  /// (revolute and prismatic need lower < upper, effort and velocity >= 0),
  /// <dynamics damping>; <transmission> with one joint and one actuator under
  /// hardware_interface/EffortJointInterface gives a "motor" actuator named as
  /// the <actuator>, gear = mechanicalReduction, ctrlrange = +-effort / |gear|;
  /// the <mujoco><compiler> extension MuJoCo reads (attributes that change what
  /// the sim compiles, e.g. inertiafromgeom="true" or fusing static links, are
  /// errors). A link named "world" is body 0; the one root link other than it
  /// hangs from the world at the identity. Bodies are numbered depth first in
  /// joint order, as MuJoCo compiles the file. <visual>, <material>, <gazebo> and
  /// joint friction are ignored. Errors: kInvalidInput "file:line: <element
  /// name="...">: problem", kNotFound for a missing file.
  static Result<RobotModel> LoadUrdf(const std::string& path);
  /// Parses URDF text; `source_name` is used in messages.
  static Result<RobotModel> ParseUrdfString(const std::string& xml,
                                            const std::string& source_name = "<string>");

  /// The format the model was read from.
  ModelFormat format() const { return format_; }
  /// The <mujoco model="..."> or <robot name="..."> attribute.
  const std::string& model_name() const { return model_name_; }
  /// Path of the main file ("<string>" for ParseMjcfString).
  const std::string& source_path() const { return source_path_; }

  /// Counts of bodies (world included), joints, sites and actuators.
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_sites() const { return static_cast<int>(sites_.size()); }
  int num_actuators() const { return static_cast<int>(actuators_.size()); }
  /// Count of geoms (box, cylinder, sphere, capsule).
  int num_geoms() const { return static_cast<int>(geoms_.size()); }
  /// Geoms of other shapes (MJCF only), which geoms() leaves out.
  const std::vector<UnsupportedGeom>& unsupported_geoms() const { return unsupported_geoms_; }

  /// Element by index; an index out of range throws UsageError.
  const Body& body(int i) const;
  const Joint& joint(int i) const;
  const Site& site(int i) const;
  const Actuator& actuator(int i) const;
  const Geom& geom(int i) const;

  /// Index of the named element, or -1 when there is none.
  int FindBody(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  int FindSite(const std::string& name) const;
  int FindActuator(const std::string& name) const;

  /// Element by name; an unknown name throws UsageError listing what exists.
  const Body& body(const std::string& name) const;
  const Joint& joint(const std::string& name) const;
  const Site& site(const std::string& name) const;

  /// Indices of the actuators driving joint `j`.
  std::vector<int> ActuatorsOfJoint(int j) const;
  /// True if `ancestor` is `body` or one of its ancestors.
  bool IsAncestorOrSelf(int ancestor, int body) const;
  /// Pose of a body in the world at every joint's ref (the model pose).
  Pose BodyPoseAtRef(int body) const;

 private:
  friend class MjcfBuilder;
  friend class UrdfBuilder;
  ModelFormat format_ = ModelFormat::kMjcf;
  std::string model_name_;
  std::string source_path_;
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Site> sites_;
  std::vector<Actuator> actuators_;
  std::vector<Geom> geoms_;
  std::vector<UnsupportedGeom> unsupported_geoms_;
  std::unordered_map<std::string, int> body_index_, joint_index_, site_index_, actuator_index_;
};

}  // namespace autograsp::robot
