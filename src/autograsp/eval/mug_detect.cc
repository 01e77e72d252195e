// Paper 000 Sec. V-A: the stereo contour mug detector on rendered cluttered tables.
#include "autograsp/eval/mug_detect.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <tuple>
#include <utility>

#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/rng.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/head_calibration.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/plot_internal.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_contour.h"

namespace autograsp::eval {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string Num(double v, int digits = 3) { return FormatFixed(v, digits); }

std::string MetricName(const std::string& base, double threshold) {
  std::string t = Num(threshold, 2);
  std::replace(t.begin(), t.end(), '.', '_');
  return base + "_at_" + t;
}

}  // namespace

Status MugDetectOptions::Check() const {
  if (images < 1 || images > 100000) {
    return InvalidInput("MugDetectOptions.images must be in [1, 100000], got " +
                        std::to_string(images));
  }
  if (!std::isfinite(threshold)) return InvalidInput("MugDetectOptions.threshold must be finite");
  if (!(true_positive_distance_m > 0) || !std::isfinite(true_positive_distance_m)) {
    return InvalidInput("MugDetectOptions.true_positive_distance_m must be positive and finite");
  }
  AG_RETURN_IF_ERROR(scene.Check());
  AG_RETURN_IF_ERROR(shard.Check("MugDetectOptions.shard"));
  return search.Check();
}

Result<std::vector<PrPoint>> PrecisionRecallCurve(const std::vector<double>& scores,
                                                  const std::vector<bool>& has_mug,
                                                  const std::vector<bool>& correct,
                                                  double* average_precision) {
  if (scores.size() != has_mug.size() || scores.size() != correct.size()) {
    return InvalidInput("PrecisionRecallCurve: scores, has_mug and correct differ in size");
  }
  const int positives = static_cast<int>(std::count(has_mug.begin(), has_mug.end(), true));
  std::vector<size_t> order(scores.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  std::vector<PrPoint> curve;
  int det = 0, tp = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    if (!std::isfinite(scores[i])) break;  // no candidate: never a detection
    ++det;
    tp += correct[i] ? 1 : 0;
    // Ties form one threshold.
    if (k + 1 < order.size() && scores[order[k + 1]] == scores[i]) continue;
    curve.push_back({scores[i], static_cast<double>(tp) / det,
                     positives > 0 ? static_cast<double>(tp) / positives : 0.0});
  }
  double ap = 0, prev_recall = 0;
  for (size_t k = 0; k < curve.size(); ++k) {
    double p_interp = 0;
    for (size_t j = k; j < curve.size(); ++j) p_interp = std::max(p_interp, curve[j].precision);
    ap += (curve[k].recall - prev_recall) * p_interp;
    prev_recall = curve[k].recall;
  }
  if (average_precision) *average_precision = ap;
  return curve;
}

Result<perception::CnsObjectModel> LoadDetectorModel(const std::string& root_dir,
                                                     const std::string& mesh,
                                                     const std::string& asymmetric_label) {
  auto loaded = perception::LoadObjMesh(ResolvePath(root_dir, mesh));
  if (!loaded.ok()) return loaded.status();
  return perception::CnsObjectModel::Build(std::move(loaded).value(), asymmetric_label);
}

Result<MugDetectResult> RunMugDetect(const MugDetectOptions& options,
                                     const MugDetectProgress& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  auto model = LoadDetectorModel(options.root_dir, options.mesh, options.asymmetric_label);
  if (!model.ok()) return model.status();
  sim::scenarios::ClutterSceneOptions scene_options = options.scene;
  scene_options.root_dir = options.root_dir;
  auto created = sim::scenarios::MugClutterScene::Create(scene_options);
  if (!created.ok()) return created.status();
  sim::scenarios::MugClutterScene* world = created->get();
  Result<perception::StereoRig> calibrated = LoadHeadRig(options.root_dir, options.calibration);
  if (!calibrated.ok()) return calibrated.status();
  const perception::StereoRig& rig = *calibrated;
  const Vec3& up_L = world->nominal_up_L();
  const sim::CameraTruth* cam_l = &world->left_camera();
  const Vec3 c_O(0, 0, 0.5 * options.scene.mug_height_m);

  SuiteReport report;
  report.suite = "mug-detect";
  report.seed = options.seed;
  report.metric_units = {{"score", "response"},
                         {"position_error_mm", "mm"},
                         {"refined_score", "response"},
                         {"unrefined_score", "response"},
                         {"true_pose_score", "response"},
                         {"true_pose_verified_score", "response"},
                         {"true_distance_m", "m"},
                         {"true_centre_px", "px"},
                         {"found_centre_px", "px"},
                         {"found_distance_m", "m"},
                         {"visible_fraction", "fraction"},
                         {"rotation_error_deg", "deg"},
                         {"axis_error_deg", "deg"},
                         {"has_mug", "bool"},
                         {"at_mug", "bool"},
                         {"occluded", "bool"},
                         {"distractors", "count"},
                         {"candidates", "count"}};
  if (!options.image_dir.empty()) AG_RETURN_IF_ERROR(CreateDirectories(options.image_dir));
  report.shard = options.shard;
  report.suite_trials = options.images;
  Rng suite_rng(options.seed);
  int done = 0;
  for (int i = 0; i < options.images; ++i) {
    WallTimer wall;
    const uint64_t seed = suite_rng.NextSeed();
    if (!options.shard.Contains(i)) continue;
    auto drawn = world->Render(seed);
    if (!drawn.ok()) return drawn.status();
    const sim::scenarios::ClutterPair& pair = *drawn;
    const bool has_mug = pair.has_mug, occluded = pair.occluded;
    const int num_distractors = pair.distractors;
    const robot::CameraImage& img_l = pair.left;
    const robot::CameraImage& img_r = pair.right;
    TrialRecord t;
    t.trial = i;
    t.seed = seed;
    if (has_mug) t.metrics["visible_fraction"] = {pair.visible_fraction};
    WallTimer cns_timer;
    auto cns_l = perception::ComputeCnsImageFromRgb(img_l);
    if (!cns_l.ok()) return cns_l.status();
    t.timings_ms["cns_image"].push_back(cns_timer.ElapsedMs());
    cns_timer = WallTimer();
    auto cns_r = perception::ComputeCnsImageFromRgb(img_r);
    if (!cns_r.ok()) return cns_r.status();
    t.timings_ms["cns_image"].push_back(cns_timer.ElapsedMs());
    auto found = perception::GlobalSearch(*model, rig, *cns_l, *cns_r, up_L, options.search);
    if (!found.ok() && found.status().code() != StatusCode::kNotFound) return found.status();
    // ---- Scoring (truth from here on).
    const Pose X_LO_true = pair.X_LO;
    double score = -std::numeric_limits<double>::infinity();
    bool correct = false;
    double distance_m = std::numeric_limits<double>::infinity();
    if (found.ok()) {
      const perception::GlobalSearchCandidate& best = found->best;
      score = best.score;
      t.timings_ms["global_search"] = {found->coarse_ms + found->refine_ms};
      t.timings_ms["coarse_search"] = {found->coarse_ms};
      t.timings_ms["candidate_refine"] = {found->refine_ms};
      t.timings_ms["symmetric_refine"] = {found->symmetric_ms};
      t.timings_ms["handle_rotation"] = {found->yaw_ms};
      t.timings_ms["full_refine"] = {found->full_ms};
      t.metrics["score"] = {score};
      t.metrics["refined_score"] = {best.refined_score};
      t.metrics["unrefined_score"] = {best.unrefined_score};
      t.metrics["candidates"] = {static_cast<double>(found->candidates.size())};
      if (has_mug) {
        distance_m = (best.X_LO * c_O - X_LO_true * c_O).norm();
        correct = distance_m <= options.true_positive_distance_m;
        if (correct) {
          t.metrics["position_error_mm"] = {distance_m * 1000};
          t.metrics["rotation_error_deg"] = {RotationAngle(best.X_LO.linear(), X_LO_true.linear()) /
                                             kDeg};
          t.metrics["axis_error_deg"] = {
              std::acos(
                  std::clamp(best.X_LO.linear().col(2).dot(X_LO_true.linear().col(2)), -1.0, 1.0)) /
              kDeg};
        }
      }
      // Rasterization of one pose in one camera as the paper times it: the
      // full model, one point per contour edge (its midpoint), unit normals.
      perception::RasterOptions paper_raster;
      paper_raster.normal_angles = false;
      const int reps = 20;
      WallTimer rt;
      for (int k = 0; k < reps; ++k) {
        auto pts = perception::RasterizeContour(model->full, model->full_lut, rig.left, best.X_LO,
                                                paper_raster);
        if (!pts.ok()) return pts.status();
      }
      t.timings_ms["rasterize_per_pose"] = {rt.ElapsedMs() / reps};
      // One refinement from the detected pose, as tracking does each frame.
      auto refined =
          perception::RefinePose(model->full, model->full_lut, rig.left, rig.right, rig.X_LR,
                                 *cns_l, *cns_r, best.X_LO, options.search.full_refine);
      if (!refined.ok()) return refined.status();
      t.timings_ms["refine"] = {refined->elapsed_ms};
    }
    if (has_mug) {
      // Diagnostic: the verification score of the true pose (the ceiling).
      auto at_truth = perception::StereoContourScore(model->full, model->full_lut, rig.left,
                                                     rig.right, rig.X_LR, *cns_l, *cns_r, X_LO_true,
                                                     options.search.verify_raster);
      if (!at_truth.ok()) return at_truth.status();
      t.metrics["true_pose_score"] = {*at_truth};
      // The detector's confidence at the true pose (sectors dropped as in
      // verification): what a perfect pose would score.
      auto verified_truth = perception::VerifiedStereoScore(*model, rig, *cns_l, *cns_r, X_LO_true,
                                                            options.search.verify_raster,
                                                            options.search.verify_score);
      if (!verified_truth.ok()) return verified_truth.status();
      t.metrics["true_pose_verified_score"] = {*verified_truth};
      const Vec3 c_true = X_LO_true * c_O;
      t.metrics["true_distance_m"] = {c_true.norm()};
      t.metrics["true_centre_px"] = {cam_l->fx * c_true.x() / c_true.z() + cam_l->cx,
                                     cam_l->fy * c_true.y() / c_true.z() + cam_l->cy};
      if (found.ok()) {
        const Vec3 c_est = found->best.X_LO * c_O;
        t.metrics["found_centre_px"] = {cam_l->fx * c_est.x() / c_est.z() + cam_l->cx,
                                        cam_l->fy * c_est.y() / c_est.z() + cam_l->cy};
        t.metrics["found_distance_m"] = {c_est.norm()};
      }
    }
    const bool detected = score >= options.threshold;
    t.success = has_mug ? (detected && correct) : !detected;
    if (!t.success) {
      if (!has_mug) {
        t.failure_reason = "false detection (no mug in the image): score " + Num(score);
      } else if (!detected) {
        t.failure_reason = "missed: best score " + Num(score) + " < " + Num(options.threshold) +
                           (correct ? " (at the mug)" : "");
      } else {
        t.failure_reason =
            "false detection " + Num(distance_m * 100, 1) + " cm from the mug: score " + Num(score);
      }
    }
    t.metrics["has_mug"] = {has_mug ? 1.0 : 0.0};
    t.metrics["at_mug"] = {correct ? 1.0 : 0.0};
    t.metrics["occluded"] = {occluded ? 1.0 : 0.0};
    t.metrics["distractors"] = {static_cast<double>(num_distractors)};
    if (!options.image_dir.empty()) {
      cv::Mat rgb(img_l.height, img_l.width, CV_8UC3, const_cast<uint8_t*>(img_l.rgb.data()));
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      if (found.ok()) {
        const cv::Scalar ink = !detected ? cv::Scalar(160, 160, 160)
                               : correct ? cv::Scalar(0, 220, 0)
                                         : cv::Scalar(0, 0, 255);
        auto pts = perception::RasterizeContour(model->full, model->full_lut, rig.left,
                                                found->best.X_LO, options.search.verify_raster);
        if (pts.ok()) {
          for (const auto& p : *pts) cv::circle(bgr, cv::Point2d(p.px.x(), p.px.y()), 1, ink, -1);
        }
      }
      cv::putText(bgr,
                  "score " + Num(score) + (has_mug ? "" : "  (no mug)") +
                      (occluded ? "  occluded" : "") + (t.success ? "  ok" : "  WRONG"),
                  cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1,
                  cv::LINE_AA);
      char name[64];
      std::snprintf(name, sizeof(name), "/%03d.png", i);
      if (!cv::imwrite(options.image_dir + name, bgr)) {
        return Internal(options.image_dir + name + ": cannot write the image");
      }
    }
    t.wall_time_s = wall.ElapsedMs() / 1000;
    report.trials.push_back(std::move(t));
    if (progress) progress(++done, options.shard.Size(options.images));
  }
  auto summarized =
      SummarizeMugDetect(std::move(report), options.threshold, options.true_positive_distance_m);
  if (!summarized.ok()) return summarized.status();
  return summarized;
}

Result<MugDetectResult> SummarizeMugDetect(SuiteReport report, double threshold,
                                           double true_positive_distance_m) {
  std::vector<double> scores;
  std::vector<bool> has_mugs, corrects;
  for (const TrialRecord& t : report.trials) {
    const auto flag = [&](const char* name) -> Result<bool> {
      auto it = t.metrics.find(name);
      if (it == t.metrics.end() || it->second.size() != 1) {
        return InvalidInput("mug-detect trial " + std::to_string(t.trial) + ": no \"" + name +
                            "\" metric");
      }
      return it->second[0] != 0;
    };
    const Result<bool> has_mug = flag("has_mug");
    if (!has_mug.ok()) return has_mug.status();
    const Result<bool> at_mug = flag("at_mug");
    if (!at_mug.ok()) return at_mug.status();
    const auto score = t.metrics.find("score");
    scores.push_back(score != t.metrics.end() && score->second.size() == 1
                         ? score->second[0]
                         : -std::numeric_limits<double>::infinity());
    has_mugs.push_back(*has_mug);
    corrects.push_back(*at_mug);
  }
  MugDetectResult result;
  auto curve = PrecisionRecallCurve(scores, has_mugs, corrects, &result.average_precision);
  if (!curve.ok()) return curve.status();
  result.curve = std::move(curve).value();
  result.images_with_mug = static_cast<int>(std::count(has_mugs.begin(), has_mugs.end(), true));
  // Precision and recall at t; no detection at all: precision 1 by
  // convention (nothing claimed wrongly).
  const auto at = [&](double t) {
    int det = 0, tp = 0;
    for (size_t k = 0; k < scores.size(); ++k) {
      if (scores[k] >= t) {
        ++det;
        tp += corrects[k] ? 1 : 0;
      }
    }
    return std::pair<double, double>(
        det > 0 ? static_cast<double>(tp) / det : 1.0,
        result.images_with_mug > 0 ? static_cast<double>(tp) / result.images_with_mug : 0.0);
  };
  std::tie(result.precision_at_threshold, result.recall_at_threshold) = at(threshold);
  // The operating threshold's, and the paper's 0.65 for comparison.
  for (double t : {threshold, MugDetectOptions::kPaperThreshold}) {
    const auto [precision, recall] = at(t);
    report.suite_metrics[MetricName("precision", t)] = {"fraction", precision};
    report.suite_metrics[MetricName("recall", t)] = {"fraction", recall};
  }
  report.suite_metrics["average_precision"] = {"fraction", result.average_precision};
  report.suite_metrics["images_with_mug"] = {"count", static_cast<double>(result.images_with_mug)};
  report.parameters["threshold"] = {threshold};
  report.parameters["true_positive_distance_m"] = {true_positive_distance_m};
  result.report = std::move(report);
  return result;
}

Status WriteMugDetect(const std::string& dir, const MugDetectResult& result) {
  AG_RETURN_IF_ERROR(CreateDirectories(dir));
  std::ostringstream csv;
  csv << "threshold,precision,recall\n";
  for (const auto& p : result.curve) {
    csv << Num(p.threshold, 5) << ',' << Num(p.precision, 5) << ',' << Num(p.recall, 5) << '\n';
  }
  AG_RETURN_IF_ERROR(WriteFileAtomic(dir + "/pr_curve.csv", csv.str()));

  // The plot: recall along x, precision along y, both [0, 1].
  const int W = 520, H = 440, x0 = 70, y0 = 380, side = 330;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto at = [&](double r, double p) {
    return cv::Point(x0 + static_cast<int>(std::lround(r * side)),
                     y0 - static_cast<int>(std::lround(p * side)));
  };
  for (int k = 0; k <= 10; ++k) {
    const double f = k / 10.0;
    cv::line(img, at(f, 0), at(f, 1), cv::Scalar(230, 230, 230));
    cv::line(img, at(0, f), at(1, f), cv::Scalar(230, 230, 230));
    if (k % 2 == 0) {
      cv::putText(img, Num(f, 1), at(f, 0) + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      cv::putText(img, Num(f, 1), at(0, f) + cv::Point(-32, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  cv::rectangle(img, at(0, 1), at(1, 0), cv::Scalar(0, 0, 0));
  cv::Point prev = at(0, result.curve.empty() ? 1 : result.curve.front().precision);
  for (const auto& p : result.curve) {
    const cv::Point q = at(p.recall, p.precision);
    cv::line(img, prev, q, cv::Scalar(200, 80, 0), 2, cv::LINE_AA);
    prev = q;
  }
  cv::circle(img, at(result.recall_at_threshold, result.precision_at_threshold), 6,
             cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
  cv::putText(img,
              "mug-detect: AP " + Num(result.average_precision) + ", at threshold: P " +
                  Num(result.precision_at_threshold) + " R " + Num(result.recall_at_threshold),
              cv::Point(10, 25), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "recall", cv::Point(x0 + side / 2 - 20, H - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "precision", cv::Point(2, y0 - side - 12), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  AG_RETURN_IF_ERROR(internal::WritePng(dir + "/pr_curve.png", img));
  return WriteSuiteReport(dir, result.report);
}

}  // namespace autograsp::eval
