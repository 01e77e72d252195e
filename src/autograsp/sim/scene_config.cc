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

ItemNames ReadItem(const Reader& r) { return ItemNames{r.String("body"), r.String("geom")}; }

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

  const Reader items = top.Child("items");
  c.object = ReadItem(items.Child("object"));
  c.object_region = ReadRegion(items.Child("object").Child("region"));
  c.pad = ReadItem(items.Child("pad"));
  c.pad_region = ReadRegion(items.Child("pad").Child("region"));
  c.obstacle = ReadItem(items.Child("obstacle"));
  c.obstacle_jitter_m = items.Child("obstacle").NonNegative("jitter_m");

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

Result<SceneConfig> LoadSceneConfig(const std::string& json_path) {
  return internal::ParseJsonFile<SceneConfig>(
      "scene file", json_path, [&](const json& root) { return Parse(root, json_path); });
}

}  // namespace autograsp::sim
