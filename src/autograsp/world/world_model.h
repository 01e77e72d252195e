#pragma once
/// The world model: what the stack believes about the table and the items,
/// built from perception (never from the simulator).
#include <map>
#include <optional>
#include <string>

#include "autograsp/math/pose.h"
#include "autograsp/world/object_library.h"

namespace autograsp::world {

/// An item as perceived.
struct PerceivedItem {
  ItemSpec spec;
  Vec3 p_B = Vec3::Zero();  ///< centre of the item's box in the robot base frame B, m
  Vec3 p_T = Vec3::Zero();  ///< the same in the table frame T, m
  std::optional<double> yaw_B;  ///< major-axis angle about B's z, rad in [0, pi), when known
  double stamp_s = 0;       ///< robot time of the images it came from, s
};

struct WorldModel {
  std::optional<Pose> X_BT;  ///< table frame in B (z up, on the table surface)
  std::map<std::string, PerceivedItem> items;

  /// Height of the table surface along B's z, m (requires X_BT).
  double table_height_B() const { return X_BT ? X_BT->translation().z() : 0.0; }
};

}  // namespace autograsp::world
