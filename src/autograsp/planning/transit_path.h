#pragma once
/// TransitPath: a move of the empty hand from one pose to another that goes
/// over the obstacles on the table instead of through them. The straight
/// line when the hand's swept volume clears every obstacle; otherwise up to
/// a safe height, across, and down (three straight minimum-jerk lines).
///
/// Frames: poses of the tool G in a frame F whose z axis is up, normal to the
/// table (the robot base B of a robot standing level; the table frame T).
/// The hand is modelled as an upright cylinder around G: radius
/// hand_radius_m, reaching hand_below_m below G (fingertips) and up without
/// limit (wrist and forearm above). Obstacles are upright boxes seen from
/// above as their footprints' bounding circles.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/cartesian_path.h"

namespace autograsp::planning {

/// An obstacle for transits: an upright box on the table, frame F.
struct TransitObstacle {
  std::string name;
  Vec3 p_center = Vec3::Zero();   ///< box centre, m
  double footprint_radius_m = 0;  ///< half the diagonal of its x-y extents, m, >= 0
  double height_m = 0;            ///< full height (top = centre z + height / 2), m, >= 0
};

/// Options of TransitPath.
struct TransitOptions {
  /// Horizontal reach of the hand around G, m, >= 0: the Panda-like hand's
  /// half length (9 cm) covers both packages' hands; not yet derived from the
  /// package's geometry.
  double hand_radius_m = 0.09;
  double hand_below_m = 0.03;            ///< how far the hand reaches below G, m, >= 0
  double clearance_m = 0.03;             ///< gap kept above an obstacle's top, m, >= 0
  double sample_step_m = 0.01;           ///< spacing of the line's checked points, m, > 0
  double max_speed_mps = 0.25;           ///< the lines' peak speed, m/s, > 0
  double max_angular_speed_radps = 0.5;  ///< their peak angular speed, rad/s, > 0
  double min_duration_s = 0.3;           ///< shortest line, s, > 0
  Status Check() const;
};

/// What TransitPath decided.
struct TransitPlan {
  CartesianPath path;  ///< from X_start to X_goal
  /// The obstacles the straight line would have hit (empty: the straight line).
  std::vector<std::string> avoided;
  double via_height_m = 0;  ///< G's height across the obstacles (when avoided), m
};

/// Obstacles the hand at X_start or at X_goal already overlaps are left out
/// (no path between can help; e.g. the item under a pre-grasp). Segment
/// names: `name` for the straight line; `name`_up, `name`_across and
/// `name`_down when lifted. kInvalidInput for bad options or a non-finite
/// pose or obstacle.
Result<TransitPlan> TransitPath(const std::string& name, const Pose& X_start, const Pose& X_goal,
                                const std::vector<TransitObstacle>& obstacles,
                                const TransitOptions& options = {});

/// Does the hand with G at `p` overlap `o` (options' hand model)?
bool HandOverlaps(const Vec3& p, const TransitObstacle& o, const TransitOptions& options);

}  // namespace autograsp::planning
