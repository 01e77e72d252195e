#pragma once
/// The detection experiment of paper 000 ("Grab a Mug", Sec. V-A, Fig. 7-8):
/// the stereo contour detector (perception/cns_global_search.h) on rendered
/// stereo pairs of cluttered tables, scored as a precision/recall curve.
///
/// The world: MugClutterScene (mug_clutter_scene.h), one seeded scene per
/// image. The detector gets the two images' CNS, the rig (the simulated
/// cameras' ideal calibration) and the "up" direction in the left camera
/// (the table normal, as the paper takes it from forward kinematics), and its
/// mesh; the truth is used only to score.
///
/// Scoring: every image gives the detector's best candidate and its score
/// (the stereo contour response). At a threshold t, the image is a
/// detection if score >= t; a detection is true if the mug is there and the
/// detected mug centre is within true_positive_distance_m of the true one.
/// precision(t) = true detections / detections, recall(t) = true detections
/// / images with a mug. Average precision: the area under the curve of
/// interpolated precision (the largest precision at any higher recall) over
/// recall, over thresholds at every image's score.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/perception/contour/cns_global_search.h"
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace autograsp::eval {

/// The detector's model of the mug: the OBJ mesh at `mesh` (relative to
/// root_dir) and its symmetric part without `asymmetric_label`. Errors:
/// those of LoadObjMesh and CnsObjectModel::Build (naming the file).
Result<perception::CnsObjectModel> LoadDetectorModel(const std::string& root_dir,
                                                     const std::string& mesh,
                                                     const std::string& asymmetric_label);

/// Choices for RunMugDetect.
struct MugDetectOptions {
  uint64_t seed = 1;                            ///< all random choices
  int images = 60;                              ///< stereo pairs, in [1, 100000]
  std::string root_dir = DataRoot();            ///< relative paths start here
  std::string mesh = "models/objects/mug.obj";  ///< the detector's model
  std::string asymmetric_label = "handle";      ///< removed for the symmetric model
  /// The head's stereo calibration (intrinsics, X_LR), made from rendered
  /// chessboards by `autograsp calibrate stereo-head` (head_calibration.h).
  std::string calibration = "data/calibration/stereo_mug_head.yml";
  /// The scenes (its root_dir is replaced by root_dir above).
  sim::scenarios::ClutterSceneOptions scene;
  /// The paper's threshold (on its own response scale), always reported too.
  static constexpr double kPaperThreshold = 0.65;
  /// The operating point reported, response units: 0.62, the tracker's
  /// detect_threshold (chosen on the tuning seeds; the paper's is 0.65).
  double threshold = 0.62;
  double true_positive_distance_m = 0.02;  ///< m, > 0
  perception::GlobalSearchOptions search;  ///< the detector under test
  /// If set, annotated left images are written here (detected contour:
  /// green = true, red = false detection, grey = below threshold).
  std::string image_dir;
  /// The images of this process (shard.h); every image keeps its unsharded seed.
  Shard shard;
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// One point of the precision/recall curve.
struct PrPoint {
  double threshold = 0, precision = 0, recall = 0;
};

/// The experiment's outcome.
struct MugDetectResult {
  SuiteReport report;          ///< suite "mug-detect": one trial per image
  std::vector<PrPoint> curve;  ///< thresholds descending (recall rising)
  double average_precision = 0;
  double precision_at_threshold = 0, recall_at_threshold = 0;
  int images_with_mug = 0;
};

/// Per-image progress: (done, total).
using MugDetectProgress = std::function<void(int, int)>;

/// The curve, its average precision and precision and recall at `threshold`
/// over the images of `report` (each image's "score", "has_mug" and
/// "at_mug" metrics), with the suite metrics and parameters set in the
/// report: what RunMugDetect does after its images, and what `report merge`
/// does over all shards. Errors: InvalidInput naming the trial whose
/// has_mug or at_mug metric is missing.
Result<MugDetectResult> SummarizeMugDetect(SuiteReport report, double threshold,
                                           double true_positive_distance_m);

/// Runs the experiment. Errors: InvalidInput for bad options; NotFound /
/// InvalidInput if the scene or mesh cannot be loaded (their messages);
/// SensorFailure if rendering fails.
Result<MugDetectResult> RunMugDetect(const MugDetectOptions& options,
                                     const MugDetectProgress& progress = {});

/// The curve and its average precision from per-image (score, mug present,
/// correct) triples: `scores` of images without any candidate are -inf.
/// Errors: InvalidInput if the sizes differ.
Result<std::vector<PrPoint>> PrecisionRecallCurve(const std::vector<double>& scores,
                                                  const std::vector<bool>& has_mug,
                                                  const std::vector<bool>& correct,
                                                  double* average_precision);

/// Writes DIR/pr_curve.csv, DIR/pr_curve.png, DIR/summary.json and
/// DIR/trials.jsonl (each atomically).
Status WriteMugDetect(const std::string& dir, const MugDetectResult& result);

}  // namespace autograsp::eval
