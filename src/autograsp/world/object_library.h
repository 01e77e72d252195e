#pragma once
/// The object library: what the robot is told about the items it works with
/// (their names, roles, colours and box dimensions). Read from a JSON file
/// under models/objects/; never from the simulator.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::world {

/// One known item, modelled as a box resting on the table.
struct ItemSpec {
  std::string name;      ///< e.g. "object", "obstacle", "pad"
  std::string color;     ///< colour class for segmentation: "red", "green", "blue"
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< full box extents x, y, z (z = height), m
  double height_m() const { return size_m.z(); }
};

/// The items of a task.
struct ObjectLibrary {
  std::vector<ItemSpec> items;
  /// The item named `name`, or kNotFound.
  Result<ItemSpec> Find(const std::string& name) const;
};

/// Loads a library file: {"items": [{"name", "color", "size_m": [x, y, z]}, ...]}.
/// Errors name the file and the field.
Result<ObjectLibrary> LoadObjectLibrary(const std::string& path);

}  // namespace autograsp::world
