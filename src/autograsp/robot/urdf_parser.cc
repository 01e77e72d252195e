// URDF reader for RobotModel (the subset is listed at RobotModel::LoadUrdf).
// It builds the same RobotModel the MJCF reader does, in the body order MuJoCo
// 2.2's URDF import compiles (depth first from the root, children in joint
// order), so that the stack's model and the sim's agree link by link. Every
// error names the file, the line, the element and the problem.
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "autograsp/robot/robot_model.h"

namespace autograsp::robot {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

/// Compiler attributes of MuJoCo's <mujoco> extension that would make the sim's
/// compiled model differ from what this reader builds.
struct MujocoExtension {
  bool fusestatic = true;                ///< MuJoCo's default for URDF
  bool discardvisual = true;             ///< MuJoCo's default for URDF
  bool inertia_from_geom_false = false;  ///< inertiafromgeom="false"
  const XMLElement* compiler = nullptr;
};

/// What one URDF joint element says, before the tree is built.
struct UrdfJoint {
  const XMLElement* e = nullptr;
  std::string name, type, parent, child;
};

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string Trimmed(const char* text) {
  if (!text) return "";
  std::string s(text);
  size_t b = 0, e = s.size();
  while (b < e && IsSpace(s[b])) ++b;
  while (e > b && IsSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

}  // namespace

/// Builds a RobotModel from a URDF document. Friend of RobotModel.
class UrdfBuilder {
 public:
  Result<RobotModel> Load(const std::string& path) {
    path_ = path;
    const tinyxml2::XMLError err = doc_.LoadFile(path.c_str());
    if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
        err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
      return NotFound("URDF file '" + path + "' cannot be opened (missing or unreadable)");
    }
    if (err != tinyxml2::XML_SUCCESS) return XmlError();
    return Build();
  }

  Result<RobotModel> Parse(const std::string& xml, const std::string& name) {
    path_ = name;
    if (doc_.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return XmlError();
    return Build();
  }

 private:
  Status XmlError() const {
    std::ostringstream os;
    os << path_ << ":" << doc_.ErrorLineNum() << ": XML error: " << doc_.ErrorStr();
    return InvalidInput(os.str());
  }

  Status ErrorAt(const XMLElement* e, const std::string& what) const {
    std::ostringstream os;
    os << path_ << ":" << e->GetLineNum() << ": <" << e->Name();
    if (const char* n = e->Attribute("name")) os << " name=\"" << n << "\"";
    os << ">: " << what;
    return InvalidInput(os.str());
  }

  /// Reads exactly `n` finite numbers from attribute `attr` into `out`; an
  /// absent attribute leaves `out` as it is (unless `required`).
  Status Numbers(const XMLElement* e, const char* attr, int n, double* out,
                 bool required = false) const {
    const char* text = e->Attribute(attr);
    if (!text) {
      return required ? ErrorAt(e, std::string("missing attribute '") + attr + "'") : Status::Ok();
    }
    std::vector<double> v;
    const char* p = text;
    while (true) {
      while (IsSpace(*p)) ++p;
      if (*p == '\0') break;
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p || (*end != '\0' && !IsSpace(*end))) {
        return ErrorAt(e,
                       std::string("attribute '") + attr + "' must be numbers, got '" + text + "'");
      }
      if (!std::isfinite(x)) {
        return ErrorAt(
            e, std::string("attribute '") + attr + "' has a non-finite value in '" + text + "'");
      }
      v.push_back(x);
      p = end;
    }
    if (static_cast<int>(v.size()) != n) {
      std::ostringstream os;
      os << "attribute '" << attr << "' must have " << n << (n == 1 ? " number" : " numbers")
         << ", got " << v.size() << " ('" << text << "')";
      return ErrorAt(e, os.str());
    }
    for (int i = 0; i < n; ++i) out[i] = v[i];
    return Status::Ok();
  }

  /// <origin xyz rpy> of `e` (identity when absent). rpy are fixed-axis roll,
  /// pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
  Status Origin(const XMLElement* e, Pose* X) const {
    *X = Pose::Identity();
    const XMLElement* o = e->FirstChildElement("origin");
    if (!o) return Status::Ok();
    double xyz[3] = {0, 0, 0}, rpy[3] = {0, 0, 0};
    AG_RETURN_IF_ERROR(Numbers(o, "xyz", 3, xyz));
    AG_RETURN_IF_ERROR(Numbers(o, "rpy", 3, rpy));
    *X = MakePose(RotZ(rpy[2]) * RotY(rpy[1]) * RotX(rpy[0]), Vec3(xyz[0], xyz[1], xyz[2]));
    return Status::Ok();
  }

  /// The one child element `tag` of `e`; an error when it is missing (if
  /// `required`) or repeated.
  Status OneChild(const XMLElement* e, const char* tag, bool required,
                  const XMLElement** out) const {
    *out = e->FirstChildElement(tag);
    if (!*out) {
      return required ? ErrorAt(e, std::string("missing <") + tag + ">") : Status::Ok();
    }
    if ((*out)->NextSiblingElement(tag)) {
      return ErrorAt((*out)->NextSiblingElement(tag), std::string("more than one <") + tag + ">");
    }
    return Status::Ok();
  }

  Status AddName(const XMLElement* e, std::unordered_map<std::string, int>* index, int i,
                 const char* what) const {
    const char* n = e->Attribute("name");
    if (!n || !*n) return ErrorAt(e, std::string("missing attribute 'name'"));
    if (!index->emplace(n, i).second) {
      return ErrorAt(e, std::string("duplicate ") + what + " name '" + n + "'");
    }
    return Status::Ok();
  }

  Result<RobotModel> Build() {
    const XMLElement* root = doc_.RootElement();
    if (!root) return InvalidInput(path_ + ": empty XML document");
    if (std::strcmp(root->Name(), "robot") != 0) {
      return ErrorAt(root, "root element must be <robot>");
    }
    model_.format_ = ModelFormat::kUrdf;
    model_.source_path_ = path_;
    if (const char* n = root->Attribute("name")) model_.model_name_ = n;
    AG_RETURN_IF_ERROR(ParseMujocoExtension(root));

    // Links and joints by name.
    for (const XMLElement* l = root->FirstChildElement("link"); l;
         l = l->NextSiblingElement("link")) {
      const char* n = l->Attribute("name");
      if (!n || !*n) return ErrorAt(l, "missing attribute 'name'");
      if (!links_.emplace(n, l).second)
        return ErrorAt(l, std::string("duplicate link name '") + n + "'");
      link_order_.push_back(n);
    }
    if (link_order_.empty()) return ErrorAt(root, "no <link>");
    std::map<std::string, int> joint_names;
    for (const XMLElement* j = root->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      UrdfJoint uj;
      uj.e = j;
      const char* n = j->Attribute("name");
      if (!n || !*n) return ErrorAt(j, "missing attribute 'name'");
      uj.name = n;
      if (!joint_names.emplace(n, 0).second)
        return ErrorAt(j, "duplicate joint name '" + uj.name + "'");
      const char* t = j->Attribute("type");
      if (!t) return ErrorAt(j, "missing attribute 'type'");
      uj.type = t;
      AG_RETURN_IF_ERROR(LinkRef(j, "parent", &uj.parent));
      AG_RETURN_IF_ERROR(LinkRef(j, "child", &uj.child));
      if (uj.parent == uj.child)
        return ErrorAt(j, "parent and child are the same link '" + uj.child + "'");
      if (parent_joint_.count(uj.child)) {
        return ErrorAt(j, "link '" + uj.child + "' already has a parent (joint '" +
                              joints_[parent_joint_[uj.child]].name + "')");
      }
      parent_joint_[uj.child] = static_cast<int>(joints_.size());
      children_[uj.parent].push_back(static_cast<int>(joints_.size()));
      joints_.push_back(uj);
    }

    // The tree: one root link ("world" or the robot's base).
    std::vector<std::string> roots;
    for (const std::string& l : link_order_) {
      if (!parent_joint_.count(l)) roots.push_back(l);
    }
    if (roots.size() != 1) {
      std::string list;
      for (const std::string& r : roots) list += (list.empty() ? "" : ", ") + r;
      return ErrorAt(root, roots.empty() ? std::string("no root link: the joints form a cycle")
                                         : "more than one root link (" + list +
                                               "); a URDF is one tree: join them by joints");
    }
    if (parent_joint_.count("world")) {
      return ErrorAt(joints_[parent_joint_["world"]].e, "link 'world' cannot be a child");
    }
    Body world;
    world.name = "world";
    model_.bodies_.push_back(world);
    model_.body_index_["world"] = 0;
    if (roots[0] == "world") {
      AG_RETURN_IF_ERROR(ParseLink(links_.at("world"), 0));
      for (int j : children_["world"]) AG_RETURN_IF_ERROR(AddSubtree(j, 0));
    } else {
      AG_RETURN_IF_ERROR(AddRootLink(roots[0]));
    }
    if (model_.num_bodies() !=
        static_cast<int>(link_order_.size()) + (roots[0] == "world" ? 0 : 1)) {
      for (const std::string& l : link_order_) {
        if (l != "world" && model_.FindBody(l) < 0) {
          return ErrorAt(
              links_.at(l),
              "link is on a cycle of joints (not reachable from the root '" + roots[0] + "')");
        }
      }
    }
    AG_RETURN_IF_ERROR(CheckStaticLinks(root));
    for (const XMLElement* t = root->FirstChildElement("transmission"); t;
         t = t->NextSiblingElement("transmission")) {
      AG_RETURN_IF_ERROR(ParseTransmission(t));
    }
    return std::move(model_);
  }

  /// <parent link="..."> or <child link="..."> of a joint, naming a known link.
  Status LinkRef(const XMLElement* joint, const char* tag, std::string* out) const {
    const XMLElement* e = nullptr;
    AG_RETURN_IF_ERROR(OneChild(joint, tag, true, &e));
    const char* l = e->Attribute("link");
    if (!l || !*l) return ErrorAt(e, "missing attribute 'link'");
    if (!links_.count(l)) {
      return ErrorAt(joint,
                     std::string("<") + tag + " link=\"" + l + "\">: no link named '" + l + "'");
    }
    *out = l;
    return Status::Ok();
  }

  Status ParseMujocoExtension(const XMLElement* root) {
    const XMLElement* mj = nullptr;
    AG_RETURN_IF_ERROR(OneChild(root, "mujoco", false, &mj));
    if (!mj) return Status::Ok();
    for (const XMLElement* c = mj->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string t = c->Name();
      if (t != "compiler" && t != "option" && t != "size") {
        return ErrorAt(c,
                       "MuJoCo 2.2's URDF import reads only <compiler>, <option> and <size> "
                       "inside <mujoco>; this element would be ignored (actuators come from "
                       "<transmission>)");
      }
    }
    AG_RETURN_IF_ERROR(OneChild(mj, "compiler", false, &ext_.compiler));
    const XMLElement* c = ext_.compiler;
    if (!c) return Status::Ok();
    auto flag = [&](const char* attr, bool* out) -> Status {
      const char* v = c->Attribute(attr);
      if (!v) return Status::Ok();
      if (std::strcmp(v, "true") == 0) {
        *out = true;
      } else if (std::strcmp(v, "false") == 0) {
        *out = false;
      } else {
        return ErrorAt(
            c, std::string("attribute '") + attr + "' must be true or false, got '" + v + "'");
      }
      return Status::Ok();
    };
    AG_RETURN_IF_ERROR(flag("fusestatic", &ext_.fusestatic));
    AG_RETURN_IF_ERROR(flag("discardvisual", &ext_.discardvisual));
    if (const char* v = c->Attribute("inertiafromgeom")) {
      if (std::strcmp(v, "true") == 0) {
        return ErrorAt(c,
                       "inertiafromgeom=\"true\" makes MuJoCo replace the <inertial>s the stack "
                       "reads by the geometry's; use auto or false");
      }
      ext_.inertia_from_geom_false = std::strcmp(v, "false") == 0;
    }
    for (const char* attr : {"settotalmass", "boundmass", "boundinertia"}) {
      double v = 0;
      AG_RETURN_IF_ERROR(Numbers(c, attr, 1, &v));
      if (v > 0) {
        return ErrorAt(c, std::string("attribute '") + attr +
                              "' makes MuJoCo change the masses the stack reads from <inertial>");
      }
    }
    if (const char* co = c->Attribute("coordinate"); co && std::strcmp(co, "local") != 0) {
      return ErrorAt(c, std::string("coordinate=\"") + co + "\" is not supported (only local)");
    }
    return Status::Ok();
  }

  Status AddRootLink(const std::string& name) {
    const int index = NewBody(name, 0, Pose::Identity());
    AG_RETURN_IF_ERROR(ParseLink(links_.at(name), index));
    for (int j : children_[name]) AG_RETURN_IF_ERROR(AddSubtree(j, index));
    return Status::Ok();
  }

  int NewBody(const std::string& name, int parent, const Pose& X_PB) {
    Body b;
    b.name = name;
    b.parent = parent;
    b.X_PB = X_PB;
    const int index = model_.num_bodies();
    model_.body_index_[name] = index;
    model_.bodies_.push_back(b);
    model_.bodies_[parent].children.push_back(index);
    return index;
  }

  /// The child link of joint `j` (and, recursively, its subtree) under body `parent`.
  Status AddSubtree(int j, int parent) {
    const UrdfJoint& uj = joints_[j];
    Pose X_PB;
    AG_RETURN_IF_ERROR(Origin(uj.e, &X_PB));
    const int index = NewBody(uj.child, parent, X_PB);
    AG_RETURN_IF_ERROR(ParseJoint(uj, index));
    AG_RETURN_IF_ERROR(ParseLink(links_.at(uj.child), index));
    for (int c : children_[uj.child]) AG_RETURN_IF_ERROR(AddSubtree(c, index));
    return Status::Ok();
  }

  Status ParseJoint(const UrdfJoint& uj, int body) {
    const XMLElement* e = uj.e;
    Joint j;
    j.name = uj.name;
    j.body = body;
    j.source_line = e->GetLineNum();
    const std::string& t = uj.type;
    const bool revolute = t == "revolute", continuous = t == "continuous",
               prismatic = t == "prismatic";
    if (t == "fixed") return Status::Ok();
    if (t == "planar") {
      return ErrorAt(e,
                     "joint type 'planar' is not supported (MuJoCo compiles it as three joints "
                     "named <name>_TX, _TY, _RZ; use revolute/prismatic joints)");
    }
    if (!revolute && !continuous && !prismatic && t != "floating") {
      return ErrorAt(e,
                     "unknown joint type '" + t +
                         "' (URDF has revolute, continuous, prismatic, fixed, floating, planar)");
    }
    if (e->FirstChildElement("mimic")) {
      return ErrorAt(e->FirstChildElement("mimic"),
                     "<mimic> is not supported (MuJoCo 2.2's URDF import ignores it, so the sim "
                     "would not couple the joints)");
    }
    j.type =
        t == "floating" ? JointType::kFree : (prismatic ? JointType::kSlide : JointType::kHinge);
    if (const XMLElement* a = e->FirstChildElement("axis")) {
      double xyz[3];
      AG_RETURN_IF_ERROR(Numbers(a, "xyz", 3, xyz, true));
      j.axis_B = Vec3(xyz[0], xyz[1], xyz[2]);
      if (j.axis_B.norm() < 1e-10) return ErrorAt(a, "attribute 'xyz' is a zero axis");
    } else {
      j.axis_B = Vec3::UnitX();  // the URDF default
    }
    j.axis_B.normalize();
    if (const XMLElement* d = e->FirstChildElement("dynamics")) {
      AG_RETURN_IF_ERROR(Numbers(d, "damping", 1, &j.damping));
      if (j.damping < 0) return ErrorAt(d, "attribute 'damping' must be >= 0");
    }
    const XMLElement* lim = nullptr;
    AG_RETURN_IF_ERROR(OneChild(e, "limit", revolute || prismatic, &lim));
    if (lim && j.type != JointType::kFree) AG_RETURN_IF_ERROR(ParseLimit(lim, t, &j));
    const int index = model_.num_joints();
    model_.joint_index_[j.name] = index;
    model_.joints_.push_back(j);
    model_.bodies_[body].joints.push_back(index);
    return Status::Ok();
  }

  Status ParseLimit(const XMLElement* lim, const std::string& type, Joint* j) const {
    const bool ranged = type != "continuous";
    const bool has_lower = lim->Attribute("lower"), has_upper = lim->Attribute("upper");
    if (!ranged && (has_lower || has_upper)) {
      return ErrorAt(lim, "a continuous joint has no 'lower'/'upper' (MuJoCo would limit it)");
    }
    if (ranged) {
      double lower = 0, upper = 0;
      AG_RETURN_IF_ERROR(Numbers(lim, "lower", 1, &lower, true));
      AG_RETURN_IF_ERROR(Numbers(lim, "upper", 1, &upper, true));
      if (!(lower < upper)) {
        std::ostringstream os;
        os << "'lower' (" << lower << ") must be below 'upper' (" << upper << ") on a " << type
           << " joint (MuJoCo leaves a joint with lower >= upper unlimited)";
        return ErrorAt(lim, os.str());
      }
      j->limited = true;
      j->lower = lower;
      j->upper = upper;
    }
    // URDF requires effort and velocity on revolute and prismatic joints.
    for (const char* attr : {"effort", "velocity"}) {
      double v = 0;
      if (!lim->Attribute(attr)) {
        if (ranged) return ErrorAt(lim, std::string("missing attribute '") + attr + "'");
        continue;
      }
      AG_RETURN_IF_ERROR(Numbers(lim, attr, 1, &v));
      if (v < 0) return ErrorAt(lim, std::string("attribute '") + attr + "' must be >= 0");
      (std::strcmp(attr, "effort") == 0 ? j->effort_limit : j->velocity_limit) = v;
    }
    return Status::Ok();
  }

  Status ParseLink(const XMLElement* link, int body) {
    const XMLElement* in = nullptr;
    AG_RETURN_IF_ERROR(OneChild(link, "inertial", false, &in));
    if (in && body == 0) return ErrorAt(in, "the world link cannot have an <inertial>");
    if (in) AG_RETURN_IF_ERROR(ParseInertial(in, &model_.bodies_[body].inertial));
    for (const XMLElement* c = link->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string t = c->Name();
      if (t == "collision") AG_RETURN_IF_ERROR(ParseCollision(c, body));
      if (t == "visual" && !ext_.discardvisual) AG_RETURN_IF_ERROR(CheckVisual(c));
    }
    if (!in && body != 0 && !ext_.inertia_from_geom_false) {
      for (const Geom& g : model_.geoms_) {
        if (g.body == body) {
          return ErrorAt(link,
                         "collision geometry but no <inertial>: MuJoCo would give the link "
                         "the geometry's mass and the stack none (add an <inertial>, or "
                         "<mujoco><compiler inertiafromgeom=\"false\"/></mujoco>)");
        }
      }
    }
    return Status::Ok();
  }

  Status ParseInertial(const XMLElement* e, Inertial* out) const {
    Pose X;
    AG_RETURN_IF_ERROR(Origin(e, &X));
    const XMLElement *mass = nullptr, *inertia = nullptr;
    AG_RETURN_IF_ERROR(OneChild(e, "mass", true, &mass));
    AG_RETURN_IF_ERROR(OneChild(e, "inertia", true, &inertia));
    Inertial in;
    in.specified = true;
    AG_RETURN_IF_ERROR(Numbers(mass, "value", 1, &in.mass_kg, true));
    if (in.mass_kg < 0) return ErrorAt(mass, "attribute 'value' must be >= 0 kg");
    double v[6];
    const char* names[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
    for (int k = 0; k < 6; ++k) AG_RETURN_IF_ERROR(Numbers(inertia, names[k], 1, &v[k], true));
    Mat3 I;
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    const Vec3 eig = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();  // ascending
    const double tol = 1e-12 + 1e-9 * eig.cwiseAbs().maxCoeff();
    if (eig[0] < -tol) return ErrorAt(inertia, "the inertia matrix is not positive semi-definite");
    if (eig[0] + eig[1] < eig[2] - tol) {
      std::ostringstream os;
      os << "principal moments " << eig[0] << ", " << eig[1] << ", " << eig[2]
         << " kg m^2 violate the triangle inequality (MuJoCo rejects them, or with "
            "balanceinertia changes them)";
      return ErrorAt(inertia, os.str());
    }
    in.p_BCm = X.translation();
    in.I_BCm_B = X.linear() * I * X.linear().transpose();
    *out = in;
    return Status::Ok();
  }

  /// The primitive inside <geometry>, into `g` (type and sizes).
  Status ParseGeometry(const XMLElement* owner, Geom* g) const {
    const XMLElement* geometry = nullptr;
    AG_RETURN_IF_ERROR(OneChild(owner, "geometry", true, &geometry));
    const XMLElement* shape = geometry->FirstChildElement();
    if (!shape) return ErrorAt(geometry, "empty <geometry> (give a box, cylinder or sphere)");
    if (shape->NextSiblingElement()) return ErrorAt(geometry, "more than one shape in <geometry>");
    const std::string t = shape->Name();
    if (t == "box") {
      double s[3];
      AG_RETURN_IF_ERROR(Numbers(shape, "size", 3, s, true));
      g->type = GeomType::kBox;
      g->box_size_m = Vec3(s[0], s[1], s[2]);
      if (g->box_size_m.minCoeff() <= 0) return ErrorAt(shape, "attribute 'size' must be > 0 m");
    } else if (t == "cylinder") {
      g->type = GeomType::kCylinder;
      AG_RETURN_IF_ERROR(Numbers(shape, "radius", 1, &g->radius_m, true));
      AG_RETURN_IF_ERROR(Numbers(shape, "length", 1, &g->length_m, true));
      if (g->radius_m <= 0 || g->length_m <= 0) {
        return ErrorAt(shape, "attributes 'radius' and 'length' must be > 0 m");
      }
    } else if (t == "sphere") {
      g->type = GeomType::kSphere;
      AG_RETURN_IF_ERROR(Numbers(shape, "radius", 1, &g->radius_m, true));
      if (g->radius_m <= 0) return ErrorAt(shape, "attribute 'radius' must be > 0 m");
    } else if (t == "mesh") {
      return ErrorAt(shape,
                     "mesh geometry is not supported: give collision (and kept visual) "
                     "geometry as box, cylinder or sphere");
    } else {
      return ErrorAt(shape, "unknown geometry '" + t + "' (box, cylinder, sphere)");
    }
    return Status::Ok();
  }

  Status ParseCollision(const XMLElement* c, int body) {
    Geom g;
    g.body = body;
    g.source_line = c->GetLineNum();
    if (const char* n = c->Attribute("name")) g.name = n;
    if (!g.name.empty() && !geom_names_.insert(g.name).second) {
      return ErrorAt(
          c, "duplicate collision name '" + g.name + "' (the sim's geoms carry these names)");
    }
    AG_RETURN_IF_ERROR(Origin(c, &g.X_BG));
    AG_RETURN_IF_ERROR(ParseGeometry(c, &g));
    model_.geoms_.push_back(g);
    return Status::Ok();
  }

  Status CheckVisual(const XMLElement* v) const {
    Geom ignored;
    return ParseGeometry(v, &ignored);
  }

  /// MuJoCo fuses links without a joint into their parent by default
  /// (fusestatic); the stack would then name links the sim does not have.
  Status CheckStaticLinks(const XMLElement* root) const {
    if (!ext_.fusestatic) return Status::Ok();
    for (int b = 1; b < model_.num_bodies(); ++b) {
      if (model_.bodies_[b].joints.empty()) {
        return ErrorAt(ext_.compiler ? ext_.compiler : root,
                       "link '" + model_.bodies_[b].name +
                           "' has no moving joint, and MuJoCo's URDF import fuses such links into "
                           "their parent unless <mujoco><compiler fusestatic=\"false\"/></mujoco>; "
                           "add that, so that the sim has every link the stack has");
      }
    }
    return Status::Ok();
  }

  /// A ROS SimpleTransmission: one joint, one actuator, an effort interface.
  Status ParseTransmission(const XMLElement* t) {
    if (const XMLElement* type = t->FirstChildElement("type")) {
      const std::string s = Trimmed(type->GetText());
      if (s.size() < 18 || s.compare(s.size() - 18, 18, "SimpleTransmission") != 0) {
        return ErrorAt(type,
                       "transmission type '" + s +
                           "' is not supported (SimpleTransmission: one joint, one actuator)");
      }
    }
    const XMLElement *je = nullptr, *ae = nullptr;
    AG_RETURN_IF_ERROR(OneChild(t, "joint", true, &je));
    AG_RETURN_IF_ERROR(OneChild(t, "actuator", true, &ae));
    const char* jn = je->Attribute("name");
    if (!jn || !*jn) return ErrorAt(je, "missing attribute 'name'");
    const int joint = model_.FindJoint(jn);
    if (joint < 0) {
      return ErrorAt(
          je, std::string("no moving joint named '") + jn + "' (fixed joints have no actuator)");
    }
    const Joint& jt = model_.joints_[joint];
    if (jt.type != JointType::kHinge && jt.type != JointType::kSlide) {
      return ErrorAt(je,
                     std::string("joint '") + jn + "' is not revolute, continuous or prismatic");
    }
    // The interface may sit under <joint> (ROS 1) or <actuator> (older files).
    std::vector<std::string> interfaces;
    for (const XMLElement* owner : {je, ae}) {
      for (const XMLElement* h = owner->FirstChildElement("hardwareInterface"); h;
           h = h->NextSiblingElement("hardwareInterface")) {
        interfaces.push_back(Trimmed(h->GetText()));
      }
    }
    if (interfaces.empty()) return ErrorAt(je, "missing <hardwareInterface>");
    bool effort = false;
    for (const std::string& s : interfaces) {
      const std::string last =
          s.substr(s.find_last_of('/') == std::string::npos ? 0 : s.find_last_of('/') + 1);
      if (last == "EffortJointInterface") effort = true;
    }
    if (!effort) {
      return ErrorAt(je,
                     "hardwareInterface '" + interfaces[0] +
                         "' is not supported: only EffortJointInterface (a torque or force "
                         "motor); a position or velocity servo needs gains a URDF does not give");
    }
    Actuator a;
    a.type = "motor";
    a.joint = joint;
    if (const XMLElement* r = ae->FirstChildElement("mechanicalReduction")) {
      const std::string s = Trimmed(r->GetText());
      char* end = nullptr;
      a.gear = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || !std::isfinite(a.gear) || a.gear == 0) {
        return ErrorAt(r, "must be a finite non-zero number, got '" + s + "'");
      }
    }
    if (std::isfinite(jt.effort_limit)) {
      a.ctrl_limited = true;
      a.ctrl_upper = jt.effort_limit / std::fabs(a.gear);
      a.ctrl_lower = -a.ctrl_upper;
    }
    const int index = model_.num_actuators();
    AG_RETURN_IF_ERROR(AddName(ae, &model_.actuator_index_, index, "actuator"));
    a.name = ae->Attribute("name");
    model_.actuators_.push_back(a);
    return Status::Ok();
  }

  std::string path_;
  XMLDocument doc_;
  RobotModel model_;
  MujocoExtension ext_;
  std::map<std::string, const XMLElement*> links_;
  std::vector<std::string> link_order_;
  std::set<std::string> geom_names_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int> parent_joint_;           ///< child link -> joint index
  std::map<std::string, std::vector<int>> children_;  ///< parent link -> joint indices
};

Result<RobotModel> RobotModel::LoadUrdf(const std::string& path) {
  return UrdfBuilder().Load(path);
}

Result<RobotModel> RobotModel::ParseUrdfString(const std::string& xml,
                                               const std::string& source_name) {
  return UrdfBuilder().Parse(xml, source_name);
}

}  // namespace autograsp::robot
