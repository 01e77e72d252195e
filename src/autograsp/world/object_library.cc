#include "autograsp/world/object_library.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace autograsp::world {

Result<ItemSpec> ObjectLibrary::Find(const std::string& name) const {
  for (const auto& it : items) {
    if (it.name == name) return it;
  }
  return NotFound("object library has no item '" + name + "'");
}

Result<ObjectLibrary> LoadObjectLibrary(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InvalidInput(path + ": cannot open object library");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return InvalidInput(path + ": JSON parse error: " + e.what());
  }
  if (!j.is_object() || !j.contains("items") || !j["items"].is_array()) {
    return InvalidInput(path + ": field 'items' must be an array");
  }
  ObjectLibrary lib;
  for (size_t i = 0; i < j["items"].size(); ++i) {
    const auto& e = j["items"][i];
    const std::string where = path + ": items[" + std::to_string(i) + "]";
    ItemSpec s;
    if (!e.contains("name") || !e["name"].is_string()) {
      return InvalidInput(where + ".name must be a string");
    }
    s.name = e["name"];
    if (!e.contains("color") || !e["color"].is_string()) {
      return InvalidInput(where + ".color must be a string");
    }
    s.color = e["color"];
    if (!e.contains("size_m") || !e["size_m"].is_array() || e["size_m"].size() != 3) {
      return InvalidInput(where + ".size_m must be an array of 3 numbers");
    }
    for (int k = 0; k < 3; ++k) {
      if (!e["size_m"][k].is_number()) return InvalidInput(where + ".size_m must hold numbers");
      const double v = e["size_m"][k];
      if (!std::isfinite(v) || v <= 0 || v > 2.0) {
        return InvalidInput(where + ".size_m[" + std::to_string(k) + "] must be in (0, 2] m");
      }
      s.size_m[k] = v;
    }
    const std::string shape = e.value("shape", std::string("box"));
    if (shape == "box") {
      s.shape = ItemShape::kBox;
    } else if (shape == "cylinder") {
      s.shape = ItemShape::kCylinder;
      if (std::fabs(s.size_m.x() - s.size_m.y()) > 1e-12) {
        return InvalidInput(where + ".size_m: a cylinder's x and y extents (its diameter) differ");
      }
    } else if (shape == "sphere") {
      s.shape = ItemShape::kSphere;
      if ((s.size_m - Eigen::Vector3d::Constant(s.size_m.x())).norm() > 1e-12) {
        return InvalidInput(where + ".size_m: a sphere's three extents (its diameter) differ");
      }
    } else {
      return InvalidInput(where + ".shape '" + shape + "': expected box, cylinder or sphere");
    }
    const auto number = [&](const char* key, double lo, double hi, double* out) -> Status {
      if (!e.contains(key)) return Status::Ok();
      if (!e[key].is_number() || !std::isfinite(e[key].get<double>()) ||
          e[key].get<double>() < lo || e[key].get<double>() > hi) {
        return InvalidInput(where + "." + key + " must be a number in [" + std::to_string(lo) +
                            ", " + std::to_string(hi) + "]");
      }
      *out = e[key];
      return Status::Ok();
    };
    if (Status st = number("mass_kg", 1e-4, 100, &s.mass_kg); !st.ok()) return st;
    if (Status st = number("friction", 0.01, 5, &s.friction); !st.ok()) return st;
    if (e.contains("rgba")) {
      const auto& c = e["rgba"];
      if (!c.is_array() || c.size() != 4) return InvalidInput(where + ".rgba must be 4 numbers");
      for (int k = 0; k < 4; ++k) {
        if (!c[k].is_number() || !(c[k].get<double>() >= 0 && c[k].get<double>() <= 1)) {
          return InvalidInput(where + ".rgba[" + std::to_string(k) + "] must be in [0, 1]");
        }
        s.rgba[k] = c[k];
      }
    }
    for (const auto& other : lib.items) {
      if (other.name == s.name) return InvalidInput(where + ".name '" + s.name + "' repeats");
    }
    lib.items.push_back(s);
  }
  return lib;
}

}  // namespace autograsp::world
