// The URDF robot's MJCF for the sim (urdf_model_internal.h).
#include <tinyxml2.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

#include "autograsp/sim/urdf_model_internal.h"

namespace autograsp::sim::internal {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::mutex& SaveMutex() {
  static std::mutex m;
  return m;
}

/// A file name in the temp folder unique to this process and call.
fs::path TempPath() {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() / ("autograsp_urdf_" + std::to_string(::getpid()) + "_" +
                                      std::to_string(counter++) + ".xml");
}

/// MuJoCo's URDF import marks visual geoms contype = conaffinity = 0, group 1.
bool IsVisualGeom(const XMLElement* g) {
  return g->IntAttribute("contype", 1) == 0 && g->IntAttribute("conaffinity", 1) == 0 &&
         g->IntAttribute("group", 0) == 1;
}

const char* MjcfGeomType(robot::GeomType t) {
  switch (t) {
    case robot::GeomType::kBox:
      return "box";
    case robot::GeomType::kCylinder:
      return "cylinder";
    case robot::GeomType::kSphere:
      return "sphere";
    case robot::GeomType::kCapsule:
      return "capsule";
  }
  return "";
}

/// Names the collision geoms of `body` (and, recursively, its children) from
/// the robot model's geoms of the same body, in order.
Status NameGeoms(XMLElement* body, int body_index, const robot::RobotModel& robot,
                 const std::vector<std::vector<int>>& geoms_of_body) {
  std::vector<XMLElement*> compiled;
  for (XMLElement* g = body->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom")) {
    if (!IsVisualGeom(g)) compiled.push_back(g);
  }
  const std::vector<int>& ours = geoms_of_body[body_index];
  const std::string link = robot.body(body_index).name;
  if (compiled.size() != ours.size()) {
    return Internal("URDF " + robot.source_path() + ": link '" + link + "': MuJoCo compiled " +
                    std::to_string(compiled.size()) + " collision geoms, the reader " +
                    std::to_string(ours.size()));
  }
  for (size_t k = 0; k < ours.size(); ++k) {
    const robot::Geom& g = robot.geom(ours[k]);
    const char* type = compiled[k]->Attribute("type");
    if (std::strcmp(type ? type : "sphere", MjcfGeomType(g.type)) != 0) {
      return Internal("URDF " + robot.source_path() + ": link '" + link + "': collision " +
                      std::to_string(k) + " is a " + MjcfGeomType(g.type) +
                      " to the reader but a " + (type ? type : "sphere") + " to MuJoCo");
    }
    if (!g.name.empty()) compiled[k]->SetAttribute("name", g.name.c_str());
  }
  for (XMLElement* c = body->FirstChildElement("body"); c; c = c->NextSiblingElement("body")) {
    const char* name = c->Attribute("name");
    const int b = name ? robot.FindBody(name) : -1;
    if (b < 0) {
      return Internal("URDF " + robot.source_path() + ": MuJoCo compiled a body '" +
                      (name ? name : "") + "' the reader does not have");
    }
    AG_RETURN_IF_ERROR(NameGeoms(c, b, robot, geoms_of_body));
  }
  return Status::Ok();
}

}  // namespace

Result<std::string> UrdfToMjcf(const robot::RobotModel& robot) {
  const std::string& path = robot.source_path();
  std::string saved;
  {
    std::lock_guard<std::mutex> lock(SaveMutex());
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (!m) return InvalidInput("URDF " + path + ": MuJoCo cannot compile it: " + error);
    const int nbody = m->nbody;
    const fs::path tmp = TempPath();
    const int ok = mj_saveLastXML(tmp.string().c_str(), m, error, sizeof(error));
    mj_deleteModel(m);
    if (!ok) return Internal("URDF " + path + ": MuJoCo cannot save it as MJCF: " + error);
    std::ifstream in(tmp);
    std::stringstream ss;
    ss << in.rdbuf();
    saved = ss.str();
    std::error_code ec;
    fs::remove(tmp, ec);
    if (nbody != robot.num_bodies()) {
      return Internal("URDF " + path + ": MuJoCo compiled " + std::to_string(nbody) +
                      " bodies, the reader " + std::to_string(robot.num_bodies()));
    }
  }

  XMLDocument doc;
  if (doc.Parse(saved.data(), saved.size()) != tinyxml2::XML_SUCCESS) {
    return Internal("URDF " + path + ": MuJoCo's MJCF of it does not parse: " + doc.ErrorStr());
  }
  XMLElement* root = doc.RootElement();
  // Keep the robot; the scene sets sizes, options and defaults.
  for (XMLElement* c = root->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    const std::string t = c->Name();
    if (t != "compiler" && t != "asset" && t != "worldbody" && t != "contact" && t != "equality") {
      root->DeleteChild(c);
    }
    c = next;
  }
  std::vector<std::vector<int>> geoms_of_body(robot.num_bodies());
  for (int g = 0; g < robot.num_geoms(); ++g) geoms_of_body[robot.geom(g).body].push_back(g);
  XMLElement* world = root->FirstChildElement("worldbody");
  if (!world) return Internal("URDF " + path + ": MuJoCo's MJCF of it has no <worldbody>");
  AG_RETURN_IF_ERROR(NameGeoms(world, 0, robot, geoms_of_body));

  if (robot.num_actuators() > 0) {
    XMLElement* section = root->InsertNewChildElement("actuator");
    for (int i = 0; i < robot.num_actuators(); ++i) {
      const robot::Actuator& a = robot.actuator(i);
      if (a.type != "motor" || a.joint < 0) {
        return Internal("URDF " + path + ": actuator '" + a.name + "' is not a joint motor");
      }
      XMLElement* e = section->InsertNewChildElement("motor");
      e->SetAttribute("name", a.name.c_str());
      e->SetAttribute("joint", robot.joint(a.joint).name.c_str());
      e->SetAttribute("gear", a.gear);
      if (a.ctrl_limited) {
        std::ostringstream range;
        range.precision(17);
        range << a.ctrl_lower << " " << a.ctrl_upper;
        e->SetAttribute("ctrllimited", "true");
        e->SetAttribute("ctrlrange", range.str().c_str());
      }
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr());
}

Result<mjModel*> LoadSceneModel(const std::string& mjcf_path, const robot::RobotModel& robot,
                                const std::string& extra_bodies) {
  char error[1000] = "";
  if (robot.format() != robot::ModelFormat::kUrdf && extra_bodies.empty()) {
    mjModel* m = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
    if (!m) return InvalidInput("MuJoCo cannot load " + mjcf_path + ": " + error);
    return m;
  }
  // mjVFS holds 2000 file names of 1000 bytes: too big for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const auto add = [&](const std::string& name, const std::string& text) -> Status {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
      return Internal("cannot make the virtual file " + name + " for " + mjcf_path);
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], text.data(), text.size());
    return Status::Ok();
  };
  std::string what;
  Status added = Status::Ok();
  if (robot.format() == robot::ModelFormat::kUrdf) {
    Result<std::string> mjcf = UrdfToMjcf(robot);
    if (!mjcf.ok()) return mjcf.status();
    const std::string name = fs::path(robot.source_path()).filename().string();
    added = add(name, *mjcf);
    what = " (its include of " + name + " is the URDF's MJCF)";
  }
  if (added.ok() && !extra_bodies.empty()) {
    std::ifstream in(mjcf_path);
    std::stringstream text;
    text << in.rdbuf();
    std::string scene = text.str();
    const size_t at = scene.rfind("</worldbody>");
    if (!in || at == std::string::npos) {
      mj_deleteVFS(vfs.get());
      return InvalidInput("scene model " + mjcf_path + ": cannot read it or it has no </worldbody>");
    }
    scene.insert(at, extra_bodies);
    added = add(fs::path(mjcf_path).filename().string(), scene);
    what += " (with the objects built from the object library)";
  }
  if (!added.ok()) {
    mj_deleteVFS(vfs.get());
    return added;
  }
  mjModel* m = mj_loadXML(mjcf_path.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) return InvalidInput("MuJoCo cannot load " + mjcf_path + what + ": " + error);
  return m;
}

}  // namespace autograsp::sim::internal
