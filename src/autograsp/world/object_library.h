#pragma once
/// The object library: what the robot is told about the items it works with
/// (their names, roles, colours and box dimensions). Read from a JSON file
/// under models/objects/; never from the simulator.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::world {

/// The primitive an item is.
enum class ItemShape { kBox, kCylinder, kSphere };

/// One known item, resting on the table. What the stack uses: name, colour
/// and extents (its perception and planning model the item by its bounding
/// box); the sim builds items from the same entries (shape, mass, friction,
/// rgba) when a scene asks for them by entry.
struct ItemSpec {
  std::string name;      ///< e.g. "red_box", "blue_block", "green_pad"
  std::string color;     ///< colour class for segmentation: "red", "green", "blue"
  /// Full extents x, y, z (z = height), m: a box's sides; a cylinder's
  /// (diameter, diameter, height) with its axis along z; a sphere's diameter thrice.
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  ItemShape shape = ItemShape::kBox;
  double mass_kg = 0;    ///< nominal mass, kg; 0 if the file gives none
  double friction = 1;   ///< nominal sliding friction coefficient
  Eigen::Vector4d rgba = Eigen::Vector4d(0.5, 0.5, 0.5, 1);  ///< colour as built, each in [0, 1]
  double height_m() const { return size_m.z(); }
};

/// The items of a task.
struct ObjectLibrary {
  std::vector<ItemSpec> items;
  /// The item named `name`, or kNotFound.
  Result<ItemSpec> Find(const std::string& name) const;
};

/// Loads a library file: {"items": [{"name", "color", "size_m": [x, y, z],
/// optional "shape": "box" | "cylinder" | "sphere", "mass_kg", "friction",
/// "rgba": [r, g, b, a]}, ...]}. Errors name the file and the field (a
/// cylinder's x and y extents must agree, a sphere's all three).
Result<ObjectLibrary> LoadObjectLibrary(const std::string& path);

}  // namespace autograsp::world
