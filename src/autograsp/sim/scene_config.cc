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
    o.CheckKnownKeys({"name", "body", "geom", "entry", "fixed", "place", "size_m"});
    SceneObject obj;
    obj.name = o.String("name");
    if (obj.name.empty()) throw FieldError{field + ".name", "must not be empty"};
    if (c.FindObject(obj.name)) {
      throw FieldError{field + ".name", "object '" + obj.name + "' is listed twice"};
    }
    if (o.Has("entry") == (o.Has("body") || o.Has("geom"))) {
      throw FieldError{field,
                       "expected either 'entry' (built from the object library) or "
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
      if (o.Has("fixed"))
        throw FieldError{field + ".fixed", "only for objects built from an entry"};
      obj.mjcf = ItemNames{o.String("body"), o.String("geom")};
    }
    if (o.Has("size_m")) {
      const Reader size = o.Child("size_m");
      size.CheckKnownKeys({"x", "y", "z"});
      obj.has_size_range = true;
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        std::tie(obj.size_range.lo_m[k], obj.size_range.hi_m[k]) = size.Interval(axes[k]);
        if (!(obj.size_range.lo_m[k] > 0)) {
          throw FieldError{size.Name(axes[k]), "expected extents > 0 m"};
        }
      }
    }
    const Reader place = o.Child("place");
    place.CheckKnownKeys({"region", "between", "along", "off_line_m", "jitter_m", "reach"});
    if (place.Has("reach")) {
      const Reader reach = place.Child("reach");
      reach.CheckKnownKeys({"above_table_m", "above_top_m"});
      if (reach.Has("above_table_m"))
        obj.placement.reach_above_table_m = reach.Numbers("above_table_m");
      if (reach.Has("above_top_m")) obj.placement.reach_above_top_m = reach.Numbers("above_top_m");
      if (obj.placement.reach_above_table_m.empty() && obj.placement.reach_above_top_m.empty()) {
        throw FieldError{reach.Name(""),
                         "expected at least one height (above_table_m, above_top_m)"};
      }
    }
    if (place.Has("region") == place.Has("between")) {
      throw FieldError{field + ".place", "expected exactly one of 'region' and 'between'"};
    }
    if (place.Has("region")) {
      obj.placement.region = ReadRegion(place.Child("region"));
      for (const char* k : {"along", "off_line_m", "jitter_m"}) {
        if (place.Has(k)) throw FieldError{place.Name(k), "only for a 'between' placement"};
      }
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
      if (place.Has("along")) {
        std::tie(obj.placement.along_min, obj.placement.along_max) = place.Interval("along");
        if (obj.placement.along_min < 0 || obj.placement.along_max > 1) {
          throw FieldError{place.Name("along"), "expected fractions in [0, 1]"};
        }
      }
      if (place.Has("off_line_m")) {
        std::tie(obj.placement.off_line_min_m, obj.placement.off_line_max_m) =
            place.Interval("off_line_m");
      }
    }
    c.objects.push_back(std::move(obj));
  }

  if (top.Has("generator")) {
    const Reader g = top.Child("generator");
    c.generator.enabled = true;
    g.CheckKnownKeys({"max_draws", "min_gap_m", "reach_joint_margin_rad", "visible_in",
                      "visible_margin_px", "max_hidden_share"});
    if (g.Has("max_hidden_share")) {
      c.generator.max_hidden_share = g.NonNegative("max_hidden_share");
      if (c.generator.max_hidden_share > 1) {
        throw FieldError{g.Name("max_hidden_share"), "expected a share in [0, 1]"};
      }
    }
    if (g.Has("visible_in")) c.generator.visible_in = g.Strings("visible_in");
    if (g.Has("visible_margin_px"))
      c.generator.visible_margin_px = g.NonNegative("visible_margin_px");
    if (g.Has("max_draws")) c.generator.max_draws = g.PositiveInt("max_draws");
    if (g.Has("min_gap_m")) c.generator.min_gap_m = g.NonNegative("min_gap_m");
    if (g.Has("reach_joint_margin_rad")) {
      c.generator.reach_joint_margin_rad = g.NonNegative("reach_joint_margin_rad");
    }
  }
  if (top.Has("object_library")) {
    c.object_library = (dir / top.String("object_library")).lexically_normal().string();
  }
  if (top.Has("robot_object_library")) {
    c.robot_object_library = (dir / top.String("robot_object_library")).lexically_normal().string();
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
