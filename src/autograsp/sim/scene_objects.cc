#include <cstdio>
#include <string>

#include "autograsp/sim/scene_objects_internal.h"
#include "autograsp/world/object_library.h"

namespace autograsp::sim::internal {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

Result<std::string> BuiltObjectsMjcf(const SceneConfig& scene) {
  std::string xml;
  world::ObjectLibrary library;
  bool loaded = false;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (o.entry.empty()) continue;
    const std::string field = "scene file " + scene.json_path + ": field 'objects[" +
                              std::to_string(i) + "].entry'";
    if (!loaded) {
      Result<world::ObjectLibrary> lib = world::LoadObjectLibrary(scene.object_library);
      if (!lib.ok()) return InvalidInput(field + ": " + lib.status().message());
      library = std::move(lib).value();
      loaded = true;
    }
    Result<world::ItemSpec> e = library.Find(o.entry);
    if (!e.ok()) return InvalidInput(field + ": " + e.status().message());
    if (e->mass_kg <= 0) {
      return InvalidInput(field + ": entry '" + o.entry + "' of " + scene.object_library +
                          " has no mass_kg, which the sim needs to build it");
    }
    const Eigen::Vector3d h = 0.5 * e->size_m;
    std::string type, size;
    switch (e->shape) {
      case world::ItemShape::kBox:
        type = "box";
        size = Num(h.x()) + " " + Num(h.y()) + " " + Num(h.z());
        break;
      case world::ItemShape::kCylinder:
        type = "cylinder";
        size = Num(h.x()) + " " + Num(h.z());
        break;
      case world::ItemShape::kSphere:
        type = "sphere";
        size = Num(h.x());
        break;
    }
    const Eigen::Vector4d& c = e->rgba;
    xml += "<body name=\"" + o.name + "\" pos=\"0 0 -10\"" + (o.fixed ? " mocap=\"true\">" : ">");
    if (!o.fixed) xml += "<freejoint/>";
    xml += "<geom name=\"" + o.mjcf.geom + "\" type=\"" + type + "\" size=\"" + size +
           "\" mass=\"" + Num(e->mass_kg) + "\" friction=\"" + Num(e->friction) +
           " 0.005 0.0001\" condim=\"4\" rgba=\"" + Num(c[0]) + " " + Num(c[1]) + " " +
           Num(c[2]) + " " + Num(c[3]) + "\"/></body>\n";
  }
  return xml;
}

}  // namespace autograsp::sim::internal
