#pragma once
/// Scene description for the sim (models/scenes/*.json): which MJCF to load, the
/// robot package it holds, the names of the items in it and where the sim may
/// place them. Units: metres, radians, seconds; world
/// frame W (the scene's MJCF world, which is the robot base frame B).
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::sim {

/// A rectangle of item centres on the table plus a yaw interval, world frame W.
/// Sampling is uniform in x, y and yaw; an empty interval (lo == hi) is fixed.
struct PlanarRegion {
  double x_min_m = 0, x_max_m = 0;
  double y_min_m = 0, y_max_m = 0;
  double yaw_min_rad = 0, yaw_max_rad = 0;  ///< about W z
};

/// One item of the scene: its MJCF body and its (box) geom.
struct ItemNames {
  std::string body;  ///< MJCF body (free joint, or mocap for a fixed item)
  std::string geom;  ///< a box, cylinder or sphere geom: the item's ground-truth size
};

/// How an object's place on the table is drawn for each trial.
struct PlacementRule {
  enum class Kind {
    kRegion,   ///< uniform in `region` (x, y, yaw)
    kBetween,  ///< on or beside the segment between two objects listed earlier, yaw 0
  };
  Kind kind = Kind::kRegion;
  PlanarRegion region;
  std::string between_a, between_b;  ///< kBetween: the two objects' names
  /// kBetween: the point a + s (b - a), s ~ U[along_min, along_max] (0.5:
  /// the midpoint), moved by o ~ U[off_line_min_m, off_line_max_m] along the
  /// segment's left normal (W z cross (b - a), unit), then by U(+-jitter_m)
  /// in x and then in y. Defaults: the midpoint, on the line.
  double along_min = 0.5, along_max = 0.5;
  double off_line_min_m = 0, off_line_max_m = 0;  ///< m
  double jitter_m = 0;                            ///< m
  /// Reachability the draw must have (`reach` in the file; both empty:
  /// none): the robot's manipulator must reach, by IK from its home
  /// posture, the tool frame G over the object's centre pointing down (G z =
  /// -W z, G x along the object's yaw or yaw + pi; for an object of fixed
  /// yaw, at any of 4 yaws in [0, pi) or + pi) at each of these heights of G
  /// above the table top, m ...
  std::vector<double> reach_above_table_m;
  /// ... and of G above the object's own top face, m.
  std::vector<double> reach_above_top_m;
};

/// A drawn box size: each full extent uniform in its interval, m (lo == hi
/// is fixed). Only for objects whose geom is a box.
struct SizeRange {
  double lo_m[3] = {0, 0, 0};
  double hi_m[3] = {0, 0, 0};
};

/// How the sim draws a trial's scene: up to `max_draws` draws of every
/// object's size and place (scene order), the first that passes every check
/// kept; a rejected draw is counted by its reason. Checks: every object's
/// footprint inside the table top; every object in the view of the cameras
/// `visible_in` names; footprints (bounding circles: half the
/// diagonal of x and y) at least `min_gap_m` apart when min_gap_m > 0; each
/// object's reach_heights_m. No draw passing within max_draws is an error
/// naming the reasons.
struct SceneGenerator {
  /// The scene has a `generator`: the checks run. Without one a scene draws
  /// once and nothing is checked (as before the generator existed).
  bool enabled = false;
  int max_draws = 1;                     ///< >= 1
  double min_gap_m = 0;                  ///< m, >= 0; 0: footprints may overlap (not checked)
  double reach_joint_margin_rad = 0.05;  ///< IK solutions this far inside the joint limits, rad
  /// Camera roles of the robot package (e.g. "stereo_reference",
  /// "stereo_second") whose images, at the robot's home posture, must hold
  /// every object's box (a 3 x 3 x 3 grid of its points) at least
  /// visible_margin_px inside the image edges (and, with two of them,
  /// max_hidden_share below). Empty: not checked.
  std::vector<std::string> visible_in;
  double visible_margin_px = 8;  ///< px, >= 0
  /// With two or more visible_in cameras: a draw is rejected when an object
  /// is partly behind another object's silhouette in the first two of them
  /// both, or more than this share of its points (a 3 x 3 x 3 grid over its
  /// box) is behind one in either. [0, 1].
  double max_hidden_share = 0.5;
};

/// One object of the scene: a name (the one the robot's object library and
/// the task file use; truth and scoring use it too), its MJCF parts and its
/// placement rule. Either the scene's MJCF holds it (body and geom given), or
/// the sim builds it from an entry of the scene's object library: a body
/// `name` (free joint, or mocap if fixed) with one primitive geom `name`_geom
/// of the entry's shape, extents, mass, friction and rgba.
struct SceneObject {
  std::string name;
  ItemNames mjcf;
  PlacementRule placement;
  std::string entry;   ///< object library entry to build it from; empty: in the MJCF
  bool fixed = false;  ///< built objects: fixed to the table (mocap) rather than free
  /// Drawn per trial when set (`size_m` in the file); otherwise the geom's own.
  bool has_size_range = false;
  SizeRange size_range;
};

/// The chessboard used for calibration. Board frame: origin at an inner corner,
/// x along the columns, y along the rows, z = x cross y; inner corner (i, j),
/// i in [0, inner_cols), j in [0, inner_rows), is at (i * square_m, j * square_m, 0).
/// The printed face is the plane z = 0 and faces -z (as OpenCV's board frame: a
/// camera seeing the pattern sees board z pointing away from it).
struct ChessboardSpec {
  std::string body;     ///< MJCF mocap body whose frame is the board frame
  int inner_cols = 0;   ///< inner corners along board x
  int inner_rows = 0;   ///< inner corners along board y
  double square_m = 0;  ///< side of one square, m
};

/// The whole scene description (see models/scenes/pick_place.json).
struct SceneConfig {
  std::string json_path;                  ///< the file this was read from
  std::string mjcf_path;                  ///< MJCF file, resolved against json_path's directory
  int image_width = 0, image_height = 0;  ///< pixels, every camera
  double settle_s = 0;                    ///< physics time to let items come to rest at start, s

  std::string table_body;      ///< MJCF body holding every table geom
  std::string table_top_geom;  ///< a box geom; its top face is the support plane
  /// The objects on the table, any number, in the order their placements
  /// are drawn (a kBetween rule names objects listed before it).
  std::vector<SceneObject> objects;
  SceneGenerator generator;  ///< `generator` in the file; defaults: one draw, no checks
  /// The object library the built objects come from (resolved against
  /// json_path's directory); empty when every object is in the MJCF.
  std::string object_library;
  /// What the robot is told about the scene's objects (names, colour classes,
  /// extents: the models a benchmark hands out, never poses), resolved against
  /// json_path's directory; empty: the task's default library
  /// (task::TaskSettings::object_library).
  std::string robot_object_library;
  /// The index in `objects` of the object named `name`, or -1.
  int ObjectIndex(const std::string& name) const;
  /// The object named `name`, or nullptr.
  const SceneObject* FindObject(const std::string& name) const;

  /// The robot package (folder holding robot.json), resolved against json_path's
  /// directory. Its model must be part of the scene's MJCF (an <include>); its
  /// chains, hand and cameras are looked up by the names its description gives.
  std::string robot_package;
  /// Cameras fixed in the world that the scene adds to the robot's own (MJCF
  /// camera names); camera_names() lists the robot's, then these.
  std::vector<std::string> world_cameras;
  ChessboardSpec chessboard;  ///< the calibration board
};

/// Reads a scene description. A missing, unreadable or malformed file gives
/// kInvalidInput (kNotFound for a missing file) whose message names the file,
/// the field (e.g. "objects[0].place.region.x") and the problem. Names are not
/// checked against the MJCF here (SimWorld::Create does that).
Result<SceneConfig> LoadSceneConfig(const std::string& json_path);

}  // namespace autograsp::sim
