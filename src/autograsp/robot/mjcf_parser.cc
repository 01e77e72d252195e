// MJCF subset reader for RobotModel (see robot_model.h for the subset). Every
// error names the file, the line (tinyxml2 GetLineNum), the element and the
// problem.
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "autograsp/robot/robot_model.h"

namespace autograsp::robot {

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr int kMaxIncludeDepth = 32;

/// One loaded XML file. `chain` lists the files that included it (main first),
/// for cycle detection.
struct Source {
  std::string path;
  std::string dir;
  std::vector<std::string> chain;
  std::unique_ptr<XMLDocument> doc;
};

/// An element together with the file it came from.
struct Elem {
  const XMLElement* e = nullptr;
  const Source* src = nullptr;
  std::string tag() const { return e->Name(); }
  const char* attr(const char* name) const { return e->Attribute(name); }
};

using AttrMap = std::map<std::string, std::string>;

/// Attributes set by one default class, per element kind ("joint", "site",
/// "actuator", "geom", ...), already merged with its parent classes.
struct DefaultClass {
  std::map<std::string, AttrMap> by_kind;
  const char* Get(const std::string& kind, const char* attr) const {
    auto k = by_kind.find(kind);
    if (k == by_kind.end()) return nullptr;
    auto a = k->second.find(attr);
    return a == k->second.end() ? nullptr : a->second.c_str();
  }
};

bool IsActuatorTag(const std::string& tag) {
  return tag == "motor" || tag == "position" || tag == "velocity" || tag == "general" ||
         tag == "cylinder" || tag == "muscle" || tag == "adhesion" || tag == "damper" ||
         tag == "intvelocity" || tag == "plugin";
}

/// Default-class bucket of an element tag: MJCF keeps one actuator default per
/// class whatever the shortcut used.
std::string KindOf(const std::string& tag) { return IsActuatorTag(tag) ? "actuator" : tag; }

std::string Describe(const Elem& el) {
  std::string s = "<" + el.tag();
  if (const char* n = el.attr("name")) s += std::string(" name=\"") + n + "\"";
  if (el.tag() == "include") {
    if (const char* f = el.attr("file")) s += std::string(" file=\"") + f + "\"";
  }
  return s + ">";
}

Status ErrorAt(const Elem& el, const std::string& what) {
  std::ostringstream os;
  os << el.src->path << ":" << el.e->GetLineNum() << ": " << Describe(el) << ": " << what;
  return InvalidInput(os.str());
}

/// Parses a whitespace-separated list of finite numbers.
Status ParseNumberList(const Elem& el, const char* attr, const char* text,
                       std::vector<double>* out) {
  out->clear();
  const char* p = text;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) {
      return ErrorAt(el,
                     std::string("attribute '") + attr + "' must be numbers, got '" + text + "'");
    }
    if (!std::isfinite(v)) {
      return ErrorAt(
          el, std::string("attribute '") + attr + "' has a non-finite value in '" + text + "'");
    }
    out->push_back(v);
    p = end;
  }
  return Status::Ok();
}

/// Parses exactly `n` numbers into `out`.
Status ParseFixed(const Elem& el, const char* attr, const char* text, int n, double* out) {
  std::vector<double> v;
  AG_RETURN_IF_ERROR(ParseNumberList(el, attr, text, &v));
  if (static_cast<int>(v.size()) != n) {
    std::ostringstream os;
    os << "attribute '" << attr << "' must have " << n << " numbers, got " << v.size() << " ('"
       << text << "')";
    return ErrorAt(el, os.str());
  }
  for (int i = 0; i < n; ++i) out[i] = v[i];
  return Status::Ok();
}

Status ParseVec3(const Elem& el, const char* attr, const char* text, Vec3* out) {
  double v[3];
  AG_RETURN_IF_ERROR(ParseFixed(el, attr, text, 3, v));
  *out = Vec3(v[0], v[1], v[2]);
  return Status::Ok();
}

Status ParseScalar(const Elem& el, const char* attr, const char* text, double* out) {
  return ParseFixed(el, attr, text, 1, out);
}

/// "true"/"false"/"auto" (auto and absent give `fallback`).
Status ParseTriBool(const Elem& el, const char* attr, const char* text, bool fallback, bool* out) {
  if (text == nullptr || std::strcmp(text, "auto") == 0) {
    *out = fallback;
  } else if (std::strcmp(text, "true") == 0) {
    *out = true;
  } else if (std::strcmp(text, "false") == 0) {
    *out = false;
  } else {
    return ErrorAt(el, std::string("attribute '") + attr + "' must be true, false or auto, got '" +
                           text + "'");
  }
  return Status::Ok();
}

/// Rotation of a frame given by one of MJCF's orientation attributes.
Status OrientationFrom(const Elem& el, const std::string& key, const char* text, Mat3* R) {
  if (key == "quat") {
    double q[4];
    AG_RETURN_IF_ERROR(ParseFixed(el, "quat", text, 4, q));
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n < 1e-10) return ErrorAt(el, "attribute 'quat' is a zero quaternion");
    *R = QuatFromWxyz({q[0], q[1], q[2], q[3]}).toRotationMatrix();
  } else if (key == "axisangle") {
    double a[4];
    AG_RETURN_IF_ERROR(ParseFixed(el, "axisangle", text, 4, a));
    const Vec3 axis(a[0], a[1], a[2]);
    if (axis.norm() < 1e-10) return ErrorAt(el, "attribute 'axisangle' has a zero axis");
    *R = Eigen::AngleAxisd(a[3], axis.normalized()).toRotationMatrix();
  } else if (key == "xyaxes") {
    double a[6];
    AG_RETURN_IF_ERROR(ParseFixed(el, "xyaxes", text, 6, a));
    Vec3 x(a[0], a[1], a[2]), y(a[3], a[4], a[5]);
    if (x.norm() < 1e-10) return ErrorAt(el, "attribute 'xyaxes' has a zero x axis");
    x.normalize();
    y -= x * x.dot(y);
    if (y.norm() < 1e-10) return ErrorAt(el, "attribute 'xyaxes' has a y axis parallel to x");
    y.normalize();
    R->col(0) = x;
    R->col(1) = y;
    R->col(2) = x.cross(y);
  } else if (key == "zaxis") {
    Vec3 z;
    AG_RETURN_IF_ERROR(ParseVec3(el, "zaxis", text, &z));
    if (z.norm() < 1e-10) return ErrorAt(el, "attribute 'zaxis' is a zero vector");
    *R = Quat::FromTwoVectors(Vec3::UnitZ(), z.normalized()).toRotationMatrix();
  }
  return Status::Ok();
}

const char* const kOrientationKeys[] = {"quat", "axisangle", "xyaxes", "zaxis"};
const char* const kRejectedOrientationKeys[] = {"euler"};

/// Reads the element's orientation (or, when it has none, its default class's).
Status ParseOrientation(const Elem& el, const DefaultClass* cls, const std::string& kind, Mat3* R) {
  *R = Mat3::Identity();
  for (const char* bad : kRejectedOrientationKeys) {
    if (el.attr(bad) || (cls && cls->Get(kind, bad))) {
      return ErrorAt(el, std::string("orientation attribute '") + bad +
                             "' is not supported (use quat, axisangle, xyaxes or zaxis)");
    }
  }
  // The element's own attributes win over its class's.
  for (int from_class = 0; from_class < 2; ++from_class) {
    if (from_class && !cls) break;
    std::string found;
    const char* text = nullptr;
    for (const char* key : kOrientationKeys) {
      const char* v = from_class ? cls->Get(kind, key) : el.attr(key);
      if (!v) continue;
      if (!found.empty()) {
        return ErrorAt(el, "more than one orientation given ('" + found + "' and '" + key + "')");
      }
      found = key;
      text = v;
    }
    if (!found.empty()) return OrientationFrom(el, found, text, R);
  }
  return Status::Ok();
}

}  // namespace

/// Builds a RobotModel from MJCF documents. Friend of RobotModel.
class MjcfBuilder {
 public:
  Result<RobotModel> Load(const std::string& path) {
    auto src = std::make_unique<Source>();
    src->path = path;
    src->dir = fs::path(path).parent_path().string();
    src->chain = {NormalPath(path)};
    src->doc = std::make_unique<XMLDocument>();
    const tinyxml2::XMLError err = src->doc->LoadFile(path.c_str());
    if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
        err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
      return NotFound("MJCF file '" + path + "' cannot be opened (missing or unreadable)");
    }
    if (err != tinyxml2::XML_SUCCESS) return XmlError(path, *src->doc);
    main_dir_ = src->dir;
    return Build(std::move(src));
  }

  Result<RobotModel> Parse(const std::string& xml, const std::string& base_dir,
                           const std::string& name) {
    auto src = std::make_unique<Source>();
    src->path = name;
    src->dir = base_dir;
    src->chain = {name};
    src->doc = std::make_unique<XMLDocument>();
    if (src->doc->Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
      return XmlError(name, *src->doc);
    main_dir_ = base_dir;
    return Build(std::move(src));
  }

 private:
  static std::string NormalPath(const std::string& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::path(p), ec);
    return ec ? p : c.string();
  }

  static Status XmlError(const std::string& path, const XMLDocument& doc) {
    std::ostringstream os;
    os << path << ":" << doc.ErrorLineNum() << ": XML error: " << doc.ErrorStr();
    return InvalidInput(os.str());
  }

  Result<RobotModel> Build(std::unique_ptr<Source> main) {
    const Source* src = main.get();
    sources_.push_back(std::move(main));
    const XMLElement* root = src->doc->RootElement();
    if (!root) return InvalidInput(src->path + ": empty XML document");
    const Elem r{root, src};
    if (r.tag() != "mujoco") return ErrorAt(r, "root element must be <mujoco>");
    model_.source_path_ = src->path;
    if (const char* m = r.attr("model")) model_.model_name_ = m;

    // Collect the top-level sections (includes expanded), then process them in
    // dependency order: compiler, defaults, bodies, actuators.
    std::vector<Elem> compilers, defaults, worldbodies, actuators;
    AG_RETURN_IF_ERROR(ForEachChild(r, [&](const Elem& c) -> Status {
      const std::string t = c.tag();
      if (t == "compiler") compilers.push_back(c);
      if (t == "default") defaults.push_back(c);
      if (t == "worldbody") worldbodies.push_back(c);
      if (t == "actuator") actuators.push_back(c);
      return Status::Ok();
    }));

    AG_RETURN_IF_ERROR(ParseCompilers(r, compilers));
    classes_["main"] = DefaultClass();
    for (const Elem& d : defaults) AG_RETURN_IF_ERROR(ParseDefault(d, nullptr));

    Body world;
    world.name = "world";
    model_.bodies_.push_back(world);
    model_.body_index_["world"] = 0;
    for (const Elem& w : worldbodies) AG_RETURN_IF_ERROR(ParseBodyChildren(w, 0, ""));
    for (const Elem& a : actuators) AG_RETURN_IF_ERROR(ParseActuators(a));
    return std::move(model_);
  }

  /// Calls `fn` on each child element, replacing every <include file> by the
  /// children of the included file's root.
  Status ForEachChild(const Elem& parent, const std::function<Status(const Elem&)>& fn) {
    for (const XMLElement* c = parent.e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const Elem ce{c, parent.src};
      if (ce.tag() != "include") {
        AG_RETURN_IF_ERROR(fn(ce));
        continue;
      }
      const Source* inc = nullptr;
      AG_RETURN_IF_ERROR(LoadInclude(ce, &inc));
      AG_RETURN_IF_ERROR(ForEachChild(Elem{inc->doc->RootElement(), inc}, fn));
    }
    return Status::Ok();
  }

  Status LoadInclude(const Elem& el, const Source** out) {
    const char* file = el.attr("file");
    if (!file || !*file) return ErrorAt(el, "missing attribute 'file'");
    std::vector<fs::path> candidates;
    if (fs::path(file).is_absolute()) {
      candidates.push_back(file);
    } else {
      candidates.push_back(fs::path(el.src->dir) / file);
      if (main_dir_ != el.src->dir) candidates.push_back(fs::path(main_dir_) / file);
    }
    std::string path;
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) {
        path = c.string();
        break;
      }
    }
    if (path.empty()) {
      std::ostringstream os;
      os << el.src->path << ":" << el.e->GetLineNum() << ": " << Describe(el)
         << ": included file not found (tried";
      for (const fs::path& c : candidates) os << " '" << c.string() << "'";
      os << ")";
      return NotFound(os.str());
    }
    const std::string norm = NormalPath(path);
    for (const std::string& p : el.src->chain) {
      if (p == norm) return ErrorAt(el, "include cycle: '" + path + "' includes itself");
    }
    if (static_cast<int>(el.src->chain.size()) >= kMaxIncludeDepth)
      return ErrorAt(el, "includes nested too deeply");
    auto src = std::make_unique<Source>();
    src->path = path;
    src->dir = fs::path(path).parent_path().string();
    src->chain = el.src->chain;
    src->chain.push_back(norm);
    src->doc = std::make_unique<XMLDocument>();
    if (src->doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return XmlError(path, *src->doc);
    const XMLElement* root = src->doc->RootElement();
    if (!root) return ErrorAt(el, "included file '" + path + "' is empty");
    if (std::string(root->Name()) != "mujoco") {
      return ErrorAt(Elem{root, src.get()}, "root element of an included file must be <mujoco>");
    }
    *out = src.get();
    sources_.push_back(std::move(src));
    return Status::Ok();
  }

  Status ParseCompilers(const Elem& root, const std::vector<Elem>& compilers) {
    bool radian = false;
    for (const Elem& c : compilers) {
      if (const char* a = c.attr("angle")) {
        if (std::strcmp(a, "radian") == 0) {
          radian = true;
        } else if (std::strcmp(a, "degree") == 0) {
          return ErrorAt(c,
                         "angle=\"degree\" is not supported: autograsp models use radians "
                         "(set <compiler angle=\"radian\"/>)");
        } else {
          return ErrorAt(c, std::string("attribute 'angle' must be radian, got '") + a + "'");
        }
      }
      if (const char* co = c.attr("coordinate"); co && std::strcmp(co, "local") != 0) {
        return ErrorAt(c, std::string("coordinate=\"") + co + "\" is not supported (only local)");
      }
      if (const char* al = c.attr("autolimits")) {
        AG_RETURN_IF_ERROR(ParseTriBool(c, "autolimits", al, autolimits_, &autolimits_));
      }
    }
    if (!radian) {
      return ErrorAt(root,
                     "no <compiler angle=\"radian\"/>: MJCF angles default to degrees, "
                     "autograsp requires radians");
    }
    return Status::Ok();
  }

  /// Class of an element: its class attribute, else the enclosing childclass,
  /// else "main".
  Status ClassFor(const Elem& el, const std::string& childclass, const DefaultClass** out) {
    std::string name = childclass.empty() ? "main" : childclass;
    if (const char* c = el.attr("class")) name = c;
    auto it = classes_.find(name);
    if (it == classes_.end()) return ErrorAt(el, "unknown default class '" + name + "'");
    *out = &it->second;
    return Status::Ok();
  }

  Status ParseDefault(const Elem& el, const DefaultClass* parent) {
    std::string name;
    if (const char* c = el.attr("class")) {
      name = c;
    } else if (parent == nullptr) {
      name = "main";
    } else {
      return ErrorAt(el, "a nested <default> needs a 'class' attribute");
    }
    DefaultClass cls = parent ? *parent : DefaultClass();
    if (parent == nullptr && name == "main") {
      cls = classes_["main"];  // top-level sections from several files merge
    } else if (classes_.count(name)) {
      return ErrorAt(el, "default class '" + name + "' defined twice");
    }
    std::vector<Elem> nested;
    AG_RETURN_IF_ERROR(ForEachChild(el, [&](const Elem& c) -> Status {
      if (c.tag() == "default") {
        nested.push_back(c);
        return Status::Ok();
      }
      AttrMap& attrs = cls.by_kind[KindOf(c.tag())];
      for (const tinyxml2::XMLAttribute* a = c.e->FirstAttribute(); a; a = a->Next())
        attrs[a->Name()] = a->Value();
      return Status::Ok();
    }));
    classes_[name] = cls;
    for (const Elem& n : nested) {
      const DefaultClass self = classes_[name];
      AG_RETURN_IF_ERROR(ParseDefault(n, &self));
    }
    return Status::Ok();
  }

  Status ParseBodyChildren(const Elem& el, int body, const std::string& childclass) {
    const bool is_world = body == 0;
    return ForEachChild(el, [&](const Elem& c) -> Status {
      const std::string t = c.tag();
      if (t == "body") return ParseBody(c, body, childclass);
      if (t == "site") return ParseSite(c, body, childclass);
      if (t == "geom") return ParseGeom(c, body, childclass);
      if (t == "inertial" || t == "joint" || t == "freejoint") {
        if (is_world) return ErrorAt(c, "not allowed in <worldbody>");
        if (t == "inertial") return ParseInertial(c, body);
        return ParseJoint(c, body, childclass);
      }
      if (t == "frame" || t == "composite" || t == "flexcomp" || t == "replicate" ||
          t == "attach") {
        return ErrorAt(
            c, "element not supported by the autograsp MJCF reader (it adds or moves bodies)");
      }
      return Status::Ok();  // cameras, lights: no kinematic or inertial content here
    });
  }

  Status AddName(const Elem& el, std::unordered_map<std::string, int>* index, int i,
                 const char* what) {
    const char* n = el.attr("name");
    if (!n || !*n) return Status::Ok();
    if (!index->emplace(n, i).second)
      return ErrorAt(el, std::string("duplicate ") + what + " name '" + n + "'");
    return Status::Ok();
  }

  Status ParseBody(const Elem& el, int parent, const std::string& inherited_childclass) {
    Body b;
    b.parent = parent;
    if (const char* n = el.attr("name")) b.name = n;
    Vec3 p = Vec3::Zero();
    if (const char* v = el.attr("pos")) AG_RETURN_IF_ERROR(ParseVec3(el, "pos", v, &p));
    Mat3 R;
    AG_RETURN_IF_ERROR(ParseOrientation(el, nullptr, "body", &R));
    b.X_PB = MakePose(R, p);
    std::string childclass = inherited_childclass;
    if (const char* cc = el.attr("childclass")) {
      if (!classes_.count(cc)) return ErrorAt(el, std::string("unknown childclass '") + cc + "'");
      childclass = cc;
    }
    const int index = model_.num_bodies();
    AG_RETURN_IF_ERROR(AddName(el, &model_.body_index_, index, "body"));
    model_.bodies_.push_back(b);
    model_.bodies_[parent].children.push_back(index);
    return ParseBodyChildren(el, index, childclass);
  }

  Status ParseInertial(const Elem& el, int body) {
    Inertial& in = model_.bodies_[body].inertial;
    if (in.specified) return ErrorAt(el, "body has more than one <inertial>");
    const char* pos = el.attr("pos");
    const char* mass = el.attr("mass");
    if (!pos) return ErrorAt(el, "missing attribute 'pos'");
    if (!mass) return ErrorAt(el, "missing attribute 'mass'");
    Inertial out;
    out.specified = true;
    AG_RETURN_IF_ERROR(ParseVec3(el, "pos", pos, &out.p_BCm));
    AG_RETURN_IF_ERROR(ParseScalar(el, "mass", mass, &out.mass_kg));
    if (out.mass_kg < 0) return ErrorAt(el, "attribute 'mass' must be >= 0 kg");
    const char* diag = el.attr("diaginertia");
    const char* full = el.attr("fullinertia");
    if ((diag != nullptr) == (full != nullptr))
      return ErrorAt(el, "give exactly one of 'diaginertia' and 'fullinertia'");
    Mat3 R;
    AG_RETURN_IF_ERROR(ParseOrientation(el, nullptr, "inertial", &R));
    if (diag) {
      Vec3 d;
      AG_RETURN_IF_ERROR(ParseVec3(el, "diaginertia", diag, &d));
      if (d.minCoeff() < 0) return ErrorAt(el, "attribute 'diaginertia' must be >= 0 kg m^2");
      out.I_BCm_B = R * d.asDiagonal() * R.transpose();
    } else {
      for (const char* key : kOrientationKeys) {
        if (el.attr(key))
          return ErrorAt(el, std::string("'fullinertia' cannot be combined with '") + key + "'");
      }
      double f[6];
      AG_RETURN_IF_ERROR(ParseFixed(el, "fullinertia", full, 6, f));
      Mat3 I;
      I << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
      const double min_eig = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff();
      if (min_eig < -1e-12)
        return ErrorAt(el, "attribute 'fullinertia' is not positive semi-definite");
      out.I_BCm_B = I;
    }
    in = out;
    return Status::Ok();
  }

  Status ParseJoint(const Elem& el, int body, const std::string& childclass) {
    const DefaultClass* cls = nullptr;
    AG_RETURN_IF_ERROR(ClassFor(el, childclass, &cls));
    auto get = [&](const char* a) { return el.attr(a) ? el.attr(a) : cls->Get("joint", a); };
    Joint j;
    j.body = body;
    j.source_line = el.e->GetLineNum();
    if (const char* n = el.attr("name")) j.name = n;
    std::string type = el.tag() == "freejoint" ? "free" : (get("type") ? get("type") : "hinge");
    if (type == "hinge") {
      j.type = JointType::kHinge;
    } else if (type == "slide") {
      j.type = JointType::kSlide;
    } else if (type == "ball") {
      j.type = JointType::kBall;
    } else if (type == "free") {
      j.type = JointType::kFree;
    } else {
      return ErrorAt(el, "unknown joint type '" + type + "'");
    }
    if (el.tag() != "freejoint") {
      if (const char* v = get("pos")) AG_RETURN_IF_ERROR(ParseVec3(el, "pos", v, &j.pos_B));
      if (const char* v = get("axis")) AG_RETURN_IF_ERROR(ParseVec3(el, "axis", v, &j.axis_B));
      if (j.axis_B.norm() < 1e-10) return ErrorAt(el, "attribute 'axis' is a zero vector");
      j.axis_B.normalize();
      if (const char* v = get("damping"))
        AG_RETURN_IF_ERROR(ParseScalar(el, "damping", v, &j.damping));
      if (const char* v = get("armature"))
        AG_RETURN_IF_ERROR(ParseScalar(el, "armature", v, &j.armature));
      if (const char* v = get("ref")) AG_RETURN_IF_ERROR(ParseScalar(el, "ref", v, &j.ref));
      if (j.damping < 0) return ErrorAt(el, "attribute 'damping' must be >= 0");
      if (j.armature < 0) return ErrorAt(el, "attribute 'armature' must be >= 0");
      const char* range = get("range");
      AG_RETURN_IF_ERROR(
          ParseTriBool(el, "limited", get("limited"), autolimits_ && range != nullptr, &j.limited));
      if (j.limited) {
        if (!range) return ErrorAt(el, "limited joint without 'range'");
        if (j.type != JointType::kHinge && j.type != JointType::kSlide) {
          return ErrorAt(el, "a range on a " + type + " joint is not supported");
        }
        double r[2];
        AG_RETURN_IF_ERROR(ParseFixed(el, "range", range, 2, r));
        if (r[0] > r[1]) return ErrorAt(el, "attribute 'range' has lower > upper");
        j.lower = r[0];
        j.upper = r[1];
      }
    }
    const int index = model_.num_joints();
    AG_RETURN_IF_ERROR(AddName(el, &model_.joint_index_, index, "joint"));
    model_.joints_.push_back(j);
    model_.bodies_[body].joints.push_back(index);
    return Status::Ok();
  }

  Status ParseSite(const Elem& el, int body, const std::string& childclass) {
    const DefaultClass* cls = nullptr;
    AG_RETURN_IF_ERROR(ClassFor(el, childclass, &cls));
    Site s;
    s.body = body;
    if (const char* n = el.attr("name")) s.name = n;
    Vec3 p = Vec3::Zero();
    const char* pos = el.attr("pos") ? el.attr("pos") : cls->Get("site", "pos");
    if (pos) AG_RETURN_IF_ERROR(ParseVec3(el, "pos", pos, &p));
    Mat3 R;
    AG_RETURN_IF_ERROR(ParseOrientation(el, cls, "site", &R));
    s.X_BS = MakePose(R, p);
    const int index = model_.num_sites();
    AG_RETURN_IF_ERROR(AddName(el, &model_.site_index_, index, "site"));
    model_.sites_.push_back(s);
    model_.bodies_[body].sites.push_back(index);
    return Status::Ok();
  }

  /// A <geom>: shape, size and pose from the element or its class (MuJoCo's
  /// defaults: type sphere, contype = conaffinity = 1). With fromto (capsule,
  /// cylinder) the geom's z runs from the first point to the second and size
  /// gives the radius only.
  Status ParseGeom(const Elem& el, int body, const std::string& childclass) {
    const DefaultClass* cls = nullptr;
    AG_RETURN_IF_ERROR(ClassFor(el, childclass, &cls));
    auto get = [&](const char* a) { return el.attr(a) ? el.attr(a) : cls->Get("geom", a); };
    Geom g;
    g.body = body;
    g.source_line = el.e->GetLineNum();
    if (const char* n = el.attr("name")) g.name = n;
    double contype = 1, conaffinity = 1;
    if (const char* v = get("contype")) AG_RETURN_IF_ERROR(ParseScalar(el, "contype", v, &contype));
    if (const char* v = get("conaffinity"))
      AG_RETURN_IF_ERROR(ParseScalar(el, "conaffinity", v, &conaffinity));
    g.collides = contype != 0 || conaffinity != 0;
    const std::string type = get("type") ? get("type") : "sphere";
    if (type == "box") {
      g.type = GeomType::kBox;
    } else if (type == "cylinder") {
      g.type = GeomType::kCylinder;
    } else if (type == "sphere") {
      g.type = GeomType::kSphere;
    } else if (type == "capsule") {
      g.type = GeomType::kCapsule;
    } else if (type == "mesh" || type == "ellipsoid" || type == "plane" || type == "hfield" ||
               type == "sdf") {
      std::ostringstream os;
      os << el.src->path << ":" << g.source_line << ": " << Describe(el) << ": type " << type;
      model_.unsupported_geoms_.push_back(UnsupportedGeom{os.str(), body, g.collides});
      return Status::Ok();
    } else {
      return ErrorAt(el, "unknown geom type '" + type + "'");
    }
    std::vector<double> size;
    if (const char* v = get("size")) AG_RETURN_IF_ERROR(ParseNumberList(el, "size", v, &size));
    for (double x : size) {
      if (!(x > 0)) return ErrorAt(el, "attribute 'size' must be > 0 m");
    }
    const char* fromto = get("fromto");
    const size_t needed = fromto ? 1
                                 : (g.type == GeomType::kBox      ? 3
                                    : g.type == GeomType::kSphere ? 1
                                                                  : 2);
    if (size.size() < needed) {
      std::ostringstream os;
      os << "a " << type << (fromto ? " with fromto" : "") << " needs " << needed
         << " size number(s), got " << size.size();
      return ErrorAt(el, os.str());
    }
    if (fromto) {
      if (g.type != GeomType::kCapsule && g.type != GeomType::kCylinder) {
        return ErrorAt(el,
                       "'fromto' is supported on capsules and cylinders only, not on a " + type);
      }
      double f[6];
      AG_RETURN_IF_ERROR(ParseFixed(el, "fromto", fromto, 6, f));
      const Vec3 a(f[0], f[1], f[2]), b(f[3], f[4], f[5]);
      const double length = (b - a).norm();
      if (length < 1e-9) return ErrorAt(el, "attribute 'fromto' has two equal points");
      const Mat3 R = Quat::FromTwoVectors(Vec3::UnitZ(), (b - a) / length).toRotationMatrix();
      g.X_BG = MakePose(R, 0.5 * (a + b));
      g.radius_m = size[0];
      g.length_m = length;
    } else {
      Vec3 p = Vec3::Zero();
      if (const char* v = get("pos")) AG_RETURN_IF_ERROR(ParseVec3(el, "pos", v, &p));
      Mat3 R;
      AG_RETURN_IF_ERROR(ParseOrientation(el, cls, "geom", &R));
      g.X_BG = MakePose(R, p);
      if (g.type == GeomType::kBox) {
        g.box_size_m = 2 * Vec3(size[0], size[1], size[2]);
      } else {
        g.radius_m = size[0];
        if (g.type != GeomType::kSphere) g.length_m = 2 * size[1];
      }
    }
    if (!g.name.empty() && !geom_names_.insert(g.name).second)
      return ErrorAt(el, "duplicate geom name '" + g.name + "'");
    model_.geoms_.push_back(g);
    return Status::Ok();
  }

  Status ParseActuators(const Elem& section) {
    return ForEachChild(section, [&](const Elem& el) -> Status {
      const std::string t = el.tag();
      if (!IsActuatorTag(t)) return Status::Ok();
      if (t != "motor" && t != "position" && t != "velocity" && t != "general") {
        return ErrorAt(el,
                       "actuator type not supported (use motor, position, velocity or general)");
      }
      const DefaultClass* cls = nullptr;
      AG_RETURN_IF_ERROR(ClassFor(el, "", &cls));
      auto get = [&](const char* a) { return el.attr(a) ? el.attr(a) : cls->Get("actuator", a); };
      Actuator a;
      a.type = t;
      if (const char* n = el.attr("name")) a.name = n;
      if (const char* jn = el.attr("joint")) {
        a.joint = model_.FindJoint(jn);
        if (a.joint < 0) return ErrorAt(el, std::string("unknown joint '") + jn + "'");
      }
      if (const char* g = get("gear")) {
        std::vector<double> v;
        AG_RETURN_IF_ERROR(ParseNumberList(el, "gear", g, &v));
        if (v.empty() || v.size() > 6)
          return ErrorAt(el, "attribute 'gear' must have 1 to 6 numbers");
        a.gear = v[0];
      }
      const char* cr = get("ctrlrange");
      const char* fr = get("forcerange");
      AG_RETURN_IF_ERROR(
          ParseTriBool(el, "ctrllimited", get("ctrllimited"), autolimits_ && cr, &a.ctrl_limited));
      AG_RETURN_IF_ERROR(ParseTriBool(el, "forcelimited", get("forcelimited"), autolimits_ && fr,
                                      &a.force_limited));
      if (a.ctrl_limited) {
        if (!cr) return ErrorAt(el, "ctrllimited without 'ctrlrange'");
        double r[2];
        AG_RETURN_IF_ERROR(ParseFixed(el, "ctrlrange", cr, 2, r));
        if (r[0] > r[1]) return ErrorAt(el, "attribute 'ctrlrange' has lower > upper");
        a.ctrl_lower = r[0];
        a.ctrl_upper = r[1];
      }
      if (a.force_limited) {
        if (!fr) return ErrorAt(el, "forcelimited without 'forcerange'");
        double r[2];
        AG_RETURN_IF_ERROR(ParseFixed(el, "forcerange", fr, 2, r));
        if (r[0] > r[1]) return ErrorAt(el, "attribute 'forcerange' has lower > upper");
        a.force_lower = r[0];
        a.force_upper = r[1];
      }
      if (t == "position") {
        a.kp = 1;
        if (const char* v = get("kp")) AG_RETURN_IF_ERROR(ParseScalar(el, "kp", v, &a.kp));
      }
      if (t == "velocity") {
        a.kv = 1;
        if (const char* v = get("kv")) AG_RETURN_IF_ERROR(ParseScalar(el, "kv", v, &a.kv));
      }
      const int index = model_.num_actuators();
      AG_RETURN_IF_ERROR(AddName(el, &model_.actuator_index_, index, "actuator"));
      model_.actuators_.push_back(a);
      return Status::Ok();
    });
  }

  RobotModel model_;
  std::vector<std::unique_ptr<Source>> sources_;
  std::map<std::string, DefaultClass> classes_;
  std::set<std::string> geom_names_;
  std::string main_dir_;
  bool autolimits_ = false;  // MuJoCo 2.2's default
};

Result<RobotModel> RobotModel::LoadMjcf(const std::string& path) {
  return MjcfBuilder().Load(path);
}

Result<RobotModel> RobotModel::ParseMjcfString(const std::string& xml, const std::string& base_dir,
                                               const std::string& source_name) {
  return MjcfBuilder().Parse(xml, base_dir, source_name);
}

}  // namespace autograsp::robot
