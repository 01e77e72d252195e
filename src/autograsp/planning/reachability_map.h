#pragma once
/// The reachability map of paper 000 ("Grab a Mug - Object Detection and
/// Grasp Motion Planning with the Nao Robot", section IV-B): a cube at the
/// shoulder split into equal sub-cubes, each holding the lower-arm directions
/// (rounded to the 512 Saff-Kuijlaars spiral directions) with which the hand
/// can be there, found by sweeping the arm's joints through forward
/// kinematics. The wrist's rotation about the lower arm is left out (it is
/// solved afterwards from the direction and the joint limits), so an arm of
/// n joints is swept over its first `sampled_joints` and the rest are held at
/// zero.
///
/// Frames: R is the arm chain's root body; S, the shoulder frame, has R's axes
/// and its origin at the first chain joint's anchor at q = 0. The hand
/// position is the chain's tip frame origin; the lower-arm direction is the
/// unit vector from the elbow (the anchor of joint `elbow_joint`) to the wrist
/// (the anchor of joint `wrist_joint`).
///
/// A map is built once per robot (`autograsp reach build`, seconds to a
/// minute), saved as a versioned binary file (reachability_map_file.cc) and
/// loaded in milliseconds; loading checks it against the robot it is used
/// with (the chain's kinematics fingerprint).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/planning/reach_grid.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::planning {

/// How well a cell can be reached (paper 000, Fig. 4: red, blue, green).
enum class ReachQuality : uint8_t { kUnreachable = 0, kBadly = 1, kLessWell = 2, kWell = 3 };
/// "unreachable", "badly", "less_well", "well".
const char* ReachQualityName(ReachQuality q);

struct ReachabilityMapOptions {
  double cell_m = 0.02;      ///< edge of a sub-cube, m, in [0.002, 0.2]
  int num_directions = 512;  ///< spiral directions, in [16, DirectionSet::kMaxDirections]
  double joint_step_deg =
      1.0;                 ///< sweep step of every sampled joint, deg, in [0.1, 10] (paper: 0.5)
  int sampled_joints = 4;  ///< joints swept from the root; the rest held at 0; >= 2
  int elbow_joint = 3;     ///< chain joint at the elbow (0-based), < wrist_joint
  int wrist_joint = 4;     ///< chain joint at the wrist (0-based), < the chain's joints
  /// The cube's half edge about S's origin, m; 0: the arm's reach plus a cell.
  double half_extent_m = 0;
  /// A cell with at least this many directions is reached well, at least
  /// less_well_min_directions less well, at least one badly.
  /// The defaults split nao_like's map at 2 cm into about half well, a third
  /// less well and a sixth badly reached cells (the median cell has 19).
  int well_min_directions = 20;
  int less_well_min_directions = 8;
  Status Check() const;
};

/// The map. `grid` holds the directions; everything else says what it was
/// built from.
struct ReachabilityMap {
  ReachGrid grid;
  std::vector<ReachQuality> quality;     ///< per cell, as grid.cells
  std::string robot;                     ///< the robot package's name
  std::string chain;                     ///< the chain's name in the package
  std::vector<std::string> joint_names;  ///< the chain's joints, root to tip
  std::string tip_frame;
  ReachabilityMapOptions options;  ///< as built
  Pose X_R_S = Pose::Identity();   ///< the shoulder frame in the chain root, m
  /// Kinematics fingerprint of the chain (KinematicsFingerprint).
  uint64_t fingerprint = 0;
  int64_t samples = 0;  ///< joint configurations swept

  /// Sets `quality` from each cell's number of directions and the options'
  /// thresholds.
  void ClassifyCells();
  /// Number of cells with at least one direction.
  int reachable_cells() const;
  /// The quality of the cell holding p_S (kUnreachable outside the grid).
  ReachQuality QualityAt(const Vec3& p_S) const;
};

/// A hash of what the map depends on: the chain's joint types, offsets, axes,
/// references and limits and its tip frame, rounded to 1e-9. Two robots with
/// the same fingerprint reach the same places.
uint64_t KinematicsFingerprint(const robot::ArmKinematics& arm);

/// Progress of a build: (configurations swept, total).
using ReachBuildProgress = std::function<void(int64_t done, int64_t total)>;

/// Sweeps `arm` (a chain of `robot` named `chain`) and fills the map.
/// kInvalidInput if the options do not fit the chain (joint indices, a
/// sampled joint without limits or not a hinge).
Result<ReachabilityMap> BuildReachabilityMap(const robot::ArmKinematics& arm,
                                             const std::string& robot, const std::string& chain,
                                             const ReachabilityMapOptions& options,
                                             const ReachBuildProgress& progress = {});

/// Writes `map` to `path` atomically (format in reachability_map_file.cc).
Status SaveReachabilityMap(const ReachabilityMap& map, const std::string& path);

/// Reads a map. Errors name the file and what is wrong: kNotFound for a
/// missing file; kInvalidInput for another format or version, a truncated or
/// corrupted file (checksum), or fields out of range.
Result<ReachabilityMap> LoadReachabilityMap(const std::string& path);

/// Whether `map` (read from `path`, for messages) was built for `arm`: the
/// same joint names and tip frame and the same kinematics fingerprint
/// (kInvalidInput naming the file, the robot it was built for and what
/// differs, with the command that rebuilds it).
Status CheckReachabilityMapFor(const ReachabilityMap& map, const robot::ArmKinematics& arm,
                               const std::string& path);

/// LoadReachabilityMap, then CheckReachabilityMapFor.
Result<ReachabilityMap> LoadReachabilityMapFor(const std::string& path,
                                               const robot::ArmKinematics& arm);

}  // namespace autograsp::planning
