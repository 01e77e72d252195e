#pragma once
/// The convergence experiment of paper 000 ("Grab a Mug", Fig. 9): the
/// probability with which the local search (perception/cns_local_search.h)
/// converges to the true pose of a mug, against the angular and the
/// translational distance between the starting pose and the truth.
///
/// The world: models/scenes/mug_stereo.xml (a table, the mug, a parallel
/// stereo pair 6 cm apart, 640x480, ~0.4 m from the mug, rendered by
/// MuJoCo). `images` true poses are drawn (seeded): the mug upright on the
/// table, at a uniform position in a box around the table origin and a
/// uniform yaw. For every cell (angle a, offset t) of the grid, each try
/// starts RefinePose from the true pose rotated by a about a uniformly random
/// axis through the mug's centre (0, 0, height/2 in frame O) and shifted by
/// t * cup_diameter_m in a uniformly random 3D direction; tries cycle
/// through the images. The detector gets only the CNS images of the pair,
/// the calibration (intrinsics and X_LR, taken from the simulated cameras:
/// an ideal calibration) and its mesh; the truth is used only to make the
/// starting pose and to score.
///
/// Converged: the refined mug centre within position_tolerance_m of the
/// true centre and the refined mug axis (z_O) within axis_tolerance_deg of
/// the true axis (the handle angle is reported, not required).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/perception/contour/cns_local_search.h"

namespace autograsp::eval {

/// Choices for RunMugConvergence.
struct MugConvergenceOptions {
  uint64_t seed = 1;                            ///< all random choices (true poses, perturbations)
  std::string root_dir = DataRoot();            ///< relative paths start here
  std::string scene = "models/scenes/mug_stereo.xml";        ///< MJCF with body "mug"
  std::string mesh = "models/objects/mug.obj";               ///< the detector's model
  /// The head's stereo calibration (intrinsics, X_LR), made from rendered
  /// chessboards by `autograsp calibrate stereo-head` (head_calibration.h).
  std::string calibration = "data/calibration/stereo_mug_head.yml";
  std::string left_camera = "left", right_camera = "right";  ///< camera names in the scene
  std::string mug_body = "mug";                              ///< free body of the mug
  /// Angular offsets (rows of the grid), deg, each in [0, 180].
  std::vector<double> angles_deg = {0, 5, 10, 15, 20, 25, 30};
  /// Translational offsets (columns) as fractions of cup_diameter_m, each in [0, 5].
  std::vector<double> offsets_diameter = {0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75};
  int trials_per_cell = 20;      ///< tries per cell, >= 1
  int images = 6;                ///< true poses (rendered stereo pairs), >= 1
  double cup_diameter_m = 0.08;  ///< the unit of the offsets, m, > 0
  double mug_height_m = 0.095;   ///< for the mug centre (0, 0, h/2) in O, m, > 0
  /// Half-extents of the box of true mug positions on the table (x, y), m, >= 0.
  double position_range_x_m = 0.05, position_range_y_m = 0.06;
  double position_tolerance_m = 0.005;  ///< converged: centre error below this, m, > 0
  double axis_tolerance_deg = 5;        ///< converged: axis error below this, deg, > 0
  /// The headline metric: probability over cells with offset == summary_offset_diameter
  /// (the nearest grid column) and angle <= summary_max_angle_deg.
  double summary_offset_diameter = 0.5;
  double summary_max_angle_deg = 20;
  perception::LocalSearchOptions search = DefaultSearch();  ///< the search under test
  /// The search options used by default: paper's 8x8 blocks with 3 px steps,
  /// 2 px contour point spacing and a 96 px initial translation window.
  static perception::LocalSearchOptions DefaultSearch();
  /// InvalidInput if a field is out of range (empty grids included).
  /// The trials of this process (shard.h); every trial keeps its unsharded seed.
  Shard shard;
  Status Check() const;
};

/// One cell of the grid.
struct MugConvergenceCell {
  double angle_deg = 0;        ///< angular offset of the start, deg
  double offset_diameter = 0;  ///< translational offset of the start, cup diameters
  int tries = 0;
  int converged = 0;
  double probability() const { return tries > 0 ? static_cast<double>(converged) / tries : 0; }
};

/// The experiment's outcome.
struct MugConvergenceResult {
  std::vector<MugConvergenceCell> cells;  ///< row-major: angle index * offsets + offset index
  int num_angles = 0, num_offsets = 0;
  /// Probability at summary_offset_diameter over angles <= summary_max_angle_deg.
  double convergence_at_half_diameter = 0;
  double summary_offset_diameter = 0.5;  ///< the grid column used for it
  SuiteReport report;                    ///< one trial per try (suite "mug-convergence")
};

/// Called after each try with (tries done, tries in all).
using MugConvergenceProgress = std::function<void(int, int)>;

/// Runs the experiment. Errors: InvalidInput for bad options; NotFound /
/// InvalidInput if the scene or mesh cannot be loaded; SensorFailure if
/// rendering fails.
Result<MugConvergenceResult> RunMugConvergence(const MugConvergenceOptions& options,
                                               const MugConvergenceProgress& progress = {});

/// The grid and the headline probability from the trials of `report` (the
/// grid and summary choices from its parameters, as RunMugConvergence sets
/// them): what RunMugConvergence does after its tries, and what `report
/// merge` does over all shards. Errors: InvalidInput for a missing parameter
/// or a trial outside the grid.
Result<MugConvergenceResult> SummarizeMugConvergence(SuiteReport report);

/// Writes DIR/convergence.csv (angle_deg, offset_diameter, offset_m, tries,
/// converged, probability), DIR/convergence.png (heat map: rows angles,
/// columns offsets, the probability in each cell), DIR/summary.json and
/// DIR/trials.jsonl (report.h's schema). Creates DIR.
Status WriteMugConvergence(const std::string& dir, const MugConvergenceResult& result,
                           double cup_diameter_m = 0.08);

}  // namespace autograsp::eval
