#pragma once
/// Training of the orientation CNN (orientation_cnn.h; paper 002, Sec. 3.3):
/// a data set read from `autograsp dataset orientation`'s directory, Adamax
/// (lr 0.002 as in the paper), random-rotation augmentation, the periodic
/// loss of eq. 6 (or the variant's vector loss), per-epoch train and
/// validation mean error (eq. 7). Seeded: the same data, options and seed
/// give the same weights (with threads = 1).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::learning {

/// One labelled sample: the object's outer contour in its image, px, and the
/// true image angle, deg in [0, 180).
struct OrientationTrainingSample {
  std::vector<Eigen::Vector2i> contour_px;
  double angle_deg = 0;
};

/// A data set split three ways.
struct OrientationTrainingSet {
  std::vector<OrientationTrainingSample> train, val, test;
  int skipped = 0;  ///< rows whose image had no blob of the colour (not used)
};

/// Reads DIR/labels.csv (columns file, split, angle_deg by header name; others
/// ignored) and each row's image (PNG, RGB content) and finds the object's
/// contour with FindLargestColorBlob(blob). Errors: NotFound if labels.csv or
/// an image is missing; InvalidInput naming the file, line and field for a
/// malformed row (missing column, angle not a number in [0, 180], split not
/// train/val/test) or an unreadable image; InvalidInput if no train sample remains.
Result<OrientationTrainingSet> LoadOrientationTrainingSet(
    const std::string& dir,
    const perception::ColorBlobOptions& blob = perception::CnnBlobOptions());

/// Options of TrainOrientationCnn.
struct OrientationTrainingOptions {
  perception::OrientationCnnArchitecture architecture;  ///< layer widths and head
  int epochs = 40;                                      ///< passes over the train split, >= 1
  int batch_size = 64;                                  ///< samples per step, >= 1
  double learning_rate = 0.002;                         ///< Adamax step size (the paper's), > 0
  uint64_t seed = 1;             ///< initial weights, shuffling, augmentation
  bool augment_rotation = true;  ///< rotate each train sample by U[-180, 180) deg per epoch
  int max_steps_per_epoch = 0;   ///< 0 = the whole split (tests use a few)
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// One epoch's figures.
struct OrientationEpochReport {
  int epoch = 0;                    ///< 1-based
  double train_loss = 0;            ///< mean training loss over the epoch's steps (augmented)
  double train_mean_error_deg = 0;  ///< eq. 7 over the epoch's training samples (augmented), deg
  double val_mean_error_deg = 0;    ///< eq. 7 on the val split, deg (0 if it is empty)
  double val_p95_error_deg = 0;     ///< 95th percentile of the val errors, deg
  double seconds = 0;               ///< wall time of the epoch, s
};

/// What training did.
struct OrientationTrainingResult {
  double initial_train_loss = 0;  ///< loss on the train split (not augmented) before any step
  double final_train_loss = 0;    ///< the same with the saved weights
  std::vector<OrientationEpochReport> epochs;
  int best_epoch = 0;              ///< the saved epoch: least val mean error (the last without val)
  double test_mean_error_deg = 0;  ///< eq. 7 on the test split with the saved weights (0 if empty)
  double test_p95_error_deg = 0;
  double seconds = 0;  ///< wall time of training, s
};

/// Trains a network on `set.train`, chooses the epoch by `set.val`, writes its
/// weights to `out_path` (perception::CnnOrientationEstimator::Load reads them) and
/// scores `set.test`. `progress` is told each epoch. Errors: InvalidInput for
/// bad options or an empty train split; Internal if the file cannot be written.
Result<OrientationTrainingResult> TrainOrientationCnn(
    const OrientationTrainingSet& set, const OrientationTrainingOptions& options,
    const std::string& out_path,
    const std::function<void(const OrientationEpochReport&)>& progress = {});

/// Eq. 6 over pairs (predicted, true), deg^2, computed by the training loss's
/// own code (for tests). Errors: InvalidInput for different or zero lengths.
Result<double> PeriodicMseDeg2(const std::vector<double>& predicted_deg,
                               const std::vector<double>& true_deg);
/// Eq. 7 over pairs, deg. Errors as PeriodicMseDeg2.
Result<double> PeriodicMeanErrorDeg(const std::vector<double>& predicted_deg,
                                    const std::vector<double>& true_deg);

}  // namespace autograsp::learning
