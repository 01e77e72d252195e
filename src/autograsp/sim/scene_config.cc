#include "autograsp/sim/scene_config.h"

#include <filesystem>

#include "autograsp/common/json_fields_internal.h"

namespace autograsp::sim {
namespace {

using internal::FieldError;
using Reader = internal::JsonFields;
using nlohmann::json;

PlanarRegion ReadRegion(const Reader& r) {
  PlanarRegion g;
  std::tie(g.x_min_m, g.x_max_m) = r.Interval("x");
  std::tie(g.y_min_m, g.y_max_m) = r.Interval("y");
  std::tie(g.yaw_min_rad, g.yaw_max_rad) = r.Interval("yaw");
  return g;
}


SceneConfig Parse(const json& root, const std::string& json_path) {
  const Reader top(root, "");
  SceneConfig c;
  c.json_path = json_path;
  const std::filesystem::path dir = std::filesystem::path(json_path).parent_path();
  c.mjcf_path = (dir / top.String("mjcf")).lexically_normal().string();

  const Reader image = top.Child("image");
  c.image_width = image.PositiveInt("width");
  c.image_height = image.PositiveInt("height");
  c.settle_s = top.NonNegative("settle_s");

  const Reader table = top.Child("table");
  c.table_body = table.String("body");
  c.table_top_geom = table.String("top_geom");

  const std::vector<Reader> objects = top.Objects("objects");
  if (objects.empty()) throw FieldError{"objects", "expected at least one object"};
  for (const Reader& o : objects) {
    const std::string& field = o.path();
    o.CheckKnownKeys({"name", "body", "geom", "entry", "fixed", "place"});
    SceneObject obj;
    obj.name = o.String("name");
    if (obj.name.empty()) throw FieldError{field + ".name", "must not be empty"};
    if (c.FindObject(obj.name)) {
      throw FieldError{field + ".name", "object '" + obj.name + "' is listed twice"};
    }
    if (o.Has("entry") == (o.Has("body") || o.Has("geom"))) {
      throw FieldError{field, "expected either 'entry' (built from the object library) or "
                              "'body' and 'geom' (in the MJCF)"};
    }
    if (o.Has("entry")) {
      obj.entry = o.String("entry");
      obj.fixed = o.Has("fixed") && o.Boolean("fixed");
      obj.mjcf = ItemNames{obj.name, obj.name + "_geom"};
      if (!top.Has("object_library")) {
        throw FieldError{"object_library", "required: object " + obj.name + " names an entry"};
      }
    } else {
      if (o.Has("fixed")) throw FieldError{field + ".fixed", "only for objects built from an entry"};
      obj.mjcf = ItemNames{o.String("body"), o.String("geom")};
    }
    const Reader place = o.Child("place");
    if (place.Has("region") == place.Has("between")) {
      throw FieldError{field + ".place", "expected exactly one of 'region' and 'between'"};
    }
    if (place.Has("region")) {
      obj.placement.region = ReadRegion(place.Child("region"));
    } else {
      obj.placement.kind = PlacementRule::Kind::kBetween;
      const std::vector<std::string> two = place.Strings("between");
      if (two.size() != 2) {
        throw FieldError{field + ".place.between", "expected the names of two objects"};
      }
      for (const std::string& n : two) {
        if (!c.FindObject(n)) {
          throw FieldError{field + ".place.between",
                           "'" + n + "' is not an object listed before this one"};
        }
      }
      obj.placement.between_a = two[0];
      obj.placement.between_b = two[1];
      obj.placement.jitter_m = place.NonNegative("jitter_m");
    }
    c.objects.push_back(std::move(obj));
  }

  if (top.Has("object_library")) {
    c.object_library = (dir / top.String("object_library")).lexically_normal().string();
  }
  c.robot_package = (dir / top.String("robot")).lexically_normal().string();
  if (top.Has("world_cameras")) c.world_cameras = top.Strings("world_cameras");

  const Reader board = top.Child("chessboard");
  c.chessboard.body = board.String("body");
  c.chessboard.inner_cols = board.PositiveInt("inner_cols");
  c.chessboard.inner_rows = board.PositiveInt("inner_rows");
  c.chessboard.square_m = board.Number("square_m");
  if (c.chessboard.square_m <= 0) throw FieldError{"chessboard.square_m", "expected > 0"};
  return c;
}

}  // namespace

int SceneConfig::ObjectIndex(const std::string& name) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const SceneObject* SceneConfig::FindObject(const std::string& name) const {
  const int i = ObjectIndex(name);
  return i < 0 ? nullptr : &objects[i];
}

Result<SceneConfig> LoadSceneConfig(const std::string& json_path) {
  return internal::ParseJsonFile<SceneConfig>(
      "scene file", json_path, [&](const json& root) { return Parse(root, json_path); });
}

}  // namespace autograsp::sim
