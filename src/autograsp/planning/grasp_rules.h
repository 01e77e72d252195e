#pragma once
/// Grasp selection of paper 000 ("Grab a Mug", section IV-C, Fig. 5): every
/// object has rules, each a hand position on the object and a range of
/// lower-arm directions it may be grasped with there; the rules are matched
/// against the reachability map (no inverse kinematics) at every shoulder
/// pose, and the best match is the grasp.
///
/// Frames: O is the object's frame (for the mug: origin at the bottom
/// centre, z up along the axis, the handle along +x); B the robot's base
/// frame; S the map's shoulder frame (reach_grid.h).
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/planning/shoulder_poses.h"

namespace autograsp::planning {

/// One rule: the hand (palm) at p_O with a lower-arm direction within
/// max_angle_rad of d_O (a cone: the paper's triangle of directions).
struct GraspRule {
  std::string name;
  Vec3 p_O = Vec3::Zero();   ///< hand position, m, O
  Vec3 d_O = Vec3::UnitX();  ///< central lower-arm direction, unit, O
  double max_angle_rad = 0.4;
  Status Check() const;  ///< finite, d_O non-zero, angle in (0, pi]
};

/// The mug's rules: "body_<deg>", side grasps of the body at half height
/// from every 30 deg around the axis except within 45 deg of the handle (the
/// palm radius + palm_clearance_m from the axis, the lower arm horizontal
/// toward the axis, +-25 deg), and "handle", the hand at the handle's outer
/// end (radius + handle_reach_m along +x at half height) with the lower arm
/// along -x (+-30 deg).
std::vector<GraspRule> MugGraspRules(double radius_m, double height_m,
                                     double palm_clearance_m = 0.01, double handle_reach_m = 0.025);

/// A rule matched to a map cell at a shoulder pose.
struct GraspMatch {
  int rule = -1;             ///< index into the rules
  int pose = -1;             ///< index into the shoulder poses
  int cell = -1;             ///< the map cell holding the hand position
  int direction = -1;        ///< the chosen direction (index into the grid's directions_S)
  Vec3 p_S = Vec3::Zero();   ///< hand position in S (of that pose), m
  Vec3 d_S = Vec3::UnitX();  ///< the chosen direction, S
  ReachQuality quality = ReachQuality::kUnreachable;
  double angle_rad = 0;  ///< between the chosen and the rule's central direction
  /// quality (1 badly .. 3 well) + (1 - angle / max_angle): the best cell
  /// first, then the direction nearest the rule's centre.
  double score = 0;
};

/// Matches every rule at every pose (X_B_O: the object in B): one match per
/// (rule, pose) whose cell holds a direction in the rule's cone, best score
/// first (ties: the first rule, then the first pose), so that a caller whose
/// plan to the best fails can try the next. kNoSolution naming the object's
/// position if there is none; kInvalidInput for a bad rule or a non-finite X_B_O.
Result<std::vector<GraspMatch>> RankGraspRules(const ReachabilityMap& map,
                                               const std::vector<ShoulderPose>& poses,
                                               const std::vector<GraspRule>& rules,
                                               const Pose& X_B_O);

/// The best of RankGraspRules (the paper's "the best match is selected").
Result<GraspMatch> MatchGraspRules(const ReachabilityMap& map,
                                   const std::vector<ShoulderPose>& poses,
                                   const std::vector<GraspRule>& rules, const Pose& X_B_O);

}  // namespace autograsp::planning
