// Paper 000 Fig. 9: convergence of the local pose search against the starting offset.
#include "autograsp/eval/mug_convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/common/files.h"
#include "autograsp/common/format.h"
#include "autograsp/common/rng.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/head_calibration.h"
#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/plot_internal.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/sim/scene_renderer.h"

namespace autograsp::eval {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct StereoFrame {
  perception::CnsImage left, right;
  Pose X_LO_true = Pose::Identity();
};

Vec3 RandomUnit(Rng* rng) {
  for (;;) {
    const Vec3 v(rng->Normal(), rng->Normal(), rng->Normal());
    if (v.norm() > 1e-9) return v.normalized();
  }
}

std::string Num(double v, int digits = 3) { return FormatFixed(v, digits); }

}  // namespace

perception::LocalSearchOptions MugConvergenceOptions::DefaultSearch() {
  perception::LocalSearchOptions o;
  o.raster.point_spacing_px = 2;
  o.initial_window_px = 96;
  return o;
}

Status MugConvergenceOptions::Check() const {
  if (angles_deg.empty() || offsets_diameter.empty()) {
    return InvalidInput("MugConvergenceOptions: angles_deg and offsets_diameter must not be empty");
  }
  for (double a : angles_deg) {
    if (!(a >= 0 && a <= 180)) {
      return InvalidInput("MugConvergenceOptions.angles_deg: each in [0, 180], got " + Num(a));
    }
  }
  for (double t : offsets_diameter) {
    if (!(t >= 0 && t <= 5)) {
      return InvalidInput("MugConvergenceOptions.offsets_diameter: each in [0, 5], got " + Num(t));
    }
  }
  if (trials_per_cell < 1 || trials_per_cell > 100000) {
    return InvalidInput("MugConvergenceOptions.trials_per_cell must be in [1, 100000], got " +
                        std::to_string(trials_per_cell));
  }
  if (images < 1 || images > 10000) {
    return InvalidInput("MugConvergenceOptions.images must be in [1, 10000], got " +
                        std::to_string(images));
  }
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(cup_diameter_m) || !positive(mug_height_m) || !positive(position_tolerance_m) ||
      !positive(axis_tolerance_deg)) {
    return InvalidInput(
        "MugConvergenceOptions: cup_diameter_m, mug_height_m, position_tolerance_m and "
        "axis_tolerance_deg must be positive and finite");
  }
  if (!(position_range_x_m >= 0 && position_range_x_m < 1) ||
      !(position_range_y_m >= 0 && position_range_y_m < 1)) {
    return InvalidInput("MugConvergenceOptions: position ranges must be in [0, 1) m");
  }
  if (!(summary_max_angle_deg >= 0) || !(summary_offset_diameter >= 0)) {
    return InvalidInput("MugConvergenceOptions: summary angle and offset must be >= 0");
  }
  AG_RETURN_IF_ERROR(shard.Check("MugConvergenceOptions.shard"));
  return search.Check();
}

Result<MugConvergenceResult> RunMugConvergence(const MugConvergenceOptions& options,
                                               const MugConvergenceProgress& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  auto mesh = perception::LoadObjMesh(ResolvePath(options.root_dir, options.mesh));
  if (!mesh.ok()) return mesh.status();
  auto lut = perception::EdgeLut::Build(*mesh);
  if (!lut.ok()) return lut.status();
  auto renderer =
      sim::SceneRenderer::Create(ResolvePath(options.root_dir, options.scene), 640, 480);
  if (!renderer.ok()) return renderer.status();
  sim::SceneRenderer& scene = **renderer;

  auto cam_l = scene.Camera(options.left_camera);
  if (!cam_l.ok()) return cam_l.status();
  auto cam_r = scene.Camera(options.right_camera);
  if (!cam_r.ok()) return cam_r.status();
  Result<perception::StereoRig> rig = LoadHeadRig(options.root_dir, options.calibration);
  if (!rig.ok()) return rig.status();
  const perception::CameraIntrinsics K_l = rig->left, K_r = rig->right;
  const Pose X_LR = rig->X_LR;
  const Vec3 c_O(0, 0, 0.5 * options.mug_height_m);

  Rng rng(options.seed);
  // The true poses and their stereo CNS images (the detector's only view of the world).
  std::vector<StereoFrame> frames;
  std::vector<double> cns_ms;
  for (int i = 0; i < options.images; ++i) {
    const double x = rng.Uniform(-options.position_range_x_m, options.position_range_x_m);
    const double y = rng.Uniform(-options.position_range_y_m, options.position_range_y_m);
    const double yaw = rng.Uniform(-M_PI, M_PI);
    const Pose X_WO = MakePose(RotZ(yaw), Vec3(x, y, 0));
    AG_RETURN_IF_ERROR(scene.SetFreeBodyPose(options.mug_body, X_WO));
    auto img_l = scene.Render(options.left_camera);
    if (!img_l.ok()) return img_l.status();
    auto img_r = scene.Render(options.right_camera);
    if (!img_r.ok()) return img_r.status();
    WallTimer t;
    auto cl = perception::ComputeCnsImageFromRgb(*img_l);
    if (!cl.ok()) return cl.status();
    auto cr = perception::ComputeCnsImageFromRgb(*img_r);
    if (!cr.ok()) return cr.status();
    cns_ms.push_back(t.ElapsedMs());
    StereoFrame f;
    f.left = std::move(cl).value();
    f.right = std::move(cr).value();
    f.X_LO_true = cam_l->X_WC.inverse() * X_WO;
    frames.push_back(std::move(f));
  }

  SuiteReport report;
  report.suite = "mug-convergence";
  report.seed = options.seed;
  report.metric_units = {{"position_error_mm", "mm"}, {"axis_error_deg", "deg"},
                         {"depth_error_mm", "mm"},    {"rotation_error_deg", "deg"},
                         {"final_score", "response"}, {"initial_score", "response"},
                         {"evaluations", "poses"},    {"rounds", "rounds"}};
  report.parameters["angles_deg"] = options.angles_deg;
  report.parameters["offsets_diameter"] = options.offsets_diameter;
  report.parameters["trials_per_cell"] = {static_cast<double>(options.trials_per_cell)};
  report.parameters["summary_offset_diameter"] = {options.summary_offset_diameter};
  report.parameters["summary_max_angle_deg"] = {options.summary_max_angle_deg};
  report.parameters["cup_diameter_m"] = {options.cup_diameter_m};
  const int num_angles = static_cast<int>(options.angles_deg.size());
  const int num_offsets = static_cast<int>(options.offsets_diameter.size());
  const int total = num_angles * num_offsets * options.trials_per_cell;
  report.shard = options.shard;
  report.suite_trials = total;
  int trial_index = 0, done = 0;
  for (int a = 0; a < num_angles; ++a) {
    for (int o = 0; o < num_offsets; ++o) {
      const double angle_deg = options.angles_deg[a];
      const double offset_diameter = options.offsets_diameter[o];
      for (int k = 0; k < options.trials_per_cell; ++k, ++trial_index) {
        const uint64_t trial_seed = rng.NextSeed();
        if (!options.shard.Contains(trial_index)) continue;
        WallTimer wall;
        Rng trial_rng(trial_seed);
        const StereoFrame& f = frames[trial_index % frames.size()];
        const Vec3 axis = RandomUnit(&trial_rng);
        const Vec3 dir = RandomUnit(&trial_rng);
        const Pose X_LO0 = Translation(dir * offset_diameter * options.cup_diameter_m) *
                           f.X_LO_true * Translation(c_O) *
                           Pose(Eigen::AngleAxisd(angle_deg * kDeg, axis).toRotationMatrix()) *
                           Translation(-c_O);
        auto r = perception::RefinePose(*mesh, *lut, K_l, K_r, X_LR, f.left, f.right, X_LO0,
                                        options.search);
        if (!r.ok()) return r.status();
        const double pos_err = (r->X_LO * c_O - f.X_LO_true * c_O).norm();
        const double axis_err =
            std::acos(
                std::clamp(r->X_LO.linear().col(2).dot(f.X_LO_true.linear().col(2)), -1.0, 1.0)) /
            kDeg;
        const double rot_err = RotationAngle(r->X_LO.linear(), f.X_LO_true.linear()) / kDeg;
        const bool ok =
            pos_err < options.position_tolerance_m && axis_err < options.axis_tolerance_deg;
        TrialRecord t;
        t.trial = trial_index;
        t.seed = trial_seed;
        t.success = ok;
        if (!ok) {
          t.failure_reason = "not converged: centre error " + Num(pos_err * 1000, 1) +
                             " mm, axis error " + Num(axis_err, 1) + " deg (start " +
                             Num(angle_deg, 1) + " deg, " + Num(offset_diameter, 3) + " diameters)";
        }
        t.metrics["position_error_mm"] = {pos_err * 1000};
        t.metrics["axis_error_deg"] = {axis_err};
        t.metrics["depth_error_mm"] = {((r->X_LO * c_O).z() - (f.X_LO_true * c_O).z()) * 1000};
        t.metrics["rotation_error_deg"] = {rot_err};
        t.metrics["final_score"] = {r->score};
        t.metrics["initial_score"] = {r->initial_score};
        t.metrics["evaluations"] = {static_cast<double>(r->evaluations)};
        t.metrics["rounds"] = {static_cast<double>(r->rounds)};
        t.timings_ms["refine_pose"] = {r->elapsed_ms};
        if (static_cast<size_t>(trial_index) < cns_ms.size()) {
          t.timings_ms["cns_stereo_pair"] = {cns_ms[trial_index]};
        }
        t.wall_time_s = wall.ElapsedMs() / 1000;
        report.trials.push_back(std::move(t));
        if (progress) progress(++done, options.shard.Size(total));
      }
    }
  }
  return SummarizeMugConvergence(std::move(report));
}

Result<MugConvergenceResult> SummarizeMugConvergence(SuiteReport report) {
  const auto parameter = [&](const char* name) -> Result<std::vector<double>> {
    auto it = report.parameters.find(name);
    if (it == report.parameters.end() || it->second.empty()) {
      return InvalidInput(std::string("mug-convergence report: no parameter \"") + name + "\"");
    }
    return it->second;
  };
  auto angles = parameter("angles_deg");
  if (!angles.ok()) return angles.status();
  auto offsets = parameter("offsets_diameter");
  if (!offsets.ok()) return offsets.status();
  auto per_cell = parameter("trials_per_cell");
  if (!per_cell.ok()) return per_cell.status();
  auto summary_offset = parameter("summary_offset_diameter");
  if (!summary_offset.ok()) return summary_offset.status();
  auto summary_angle = parameter("summary_max_angle_deg");
  if (!summary_angle.ok()) return summary_angle.status();
  const double cell_tries = per_cell->front();
  if (!(cell_tries >= 1 && cell_tries <= 1e6) || cell_tries != std::floor(cell_tries)) {
    return InvalidInput("mug-convergence report: trials_per_cell must be an integer in [1, 1e6]");
  }
  const int trials_per_cell = static_cast<int>(cell_tries);
  if (static_cast<double>(angles->size()) * static_cast<double>(offsets->size()) * cell_tries >
      1e7) {
    return InvalidInput("mug-convergence report: the grid has more than 1e7 trials");
  }
  MugConvergenceResult result;
  result.num_angles = static_cast<int>(angles->size());
  result.num_offsets = static_cast<int>(offsets->size());
  // The grid column for the headline metric: the offset nearest summary_offset_diameter.
  int summary_col = 0;
  for (int j = 0; j < result.num_offsets; ++j) {
    if (std::abs((*offsets)[j] - summary_offset->front()) <
        std::abs((*offsets)[summary_col] - summary_offset->front())) {
      summary_col = j;
    }
  }
  result.summary_offset_diameter = (*offsets)[summary_col];
  for (int a = 0; a < result.num_angles; ++a) {
    for (int o = 0; o < result.num_offsets; ++o) {
      MugConvergenceCell cell;
      cell.angle_deg = (*angles)[a];
      cell.offset_diameter = (*offsets)[o];
      result.cells.push_back(cell);
    }
  }
  // Trials are numbered row-major over the grid, trials_per_cell to a cell.
  const int total = result.num_angles * result.num_offsets * trials_per_cell;
  int summary_tries = 0, summary_converged = 0;
  for (const TrialRecord& t : report.trials) {
    if (t.trial < 0 || t.trial >= total) {
      return InvalidInput("mug-convergence report: trial " + std::to_string(t.trial) +
                          " is outside the grid of " + std::to_string(total));
    }
    const int cell_index = t.trial / trials_per_cell;
    MugConvergenceCell& cell = result.cells[cell_index];
    ++cell.tries;
    cell.converged += t.success ? 1 : 0;
    if (cell_index % result.num_offsets == summary_col &&
        cell.angle_deg <= summary_angle->front()) {
      ++summary_tries;
      summary_converged += t.success ? 1 : 0;
    }
  }
  result.convergence_at_half_diameter =
      summary_tries > 0 ? static_cast<double>(summary_converged) / summary_tries : 0.0;
  report.suite_metrics["convergence_at_half_diameter"] = {"fraction",
                                                          result.convergence_at_half_diameter};
  result.report = std::move(report);
  return result;
}

Status WriteMugConvergence(const std::string& dir, const MugConvergenceResult& result,
                           double cup_diameter_m) {
  AG_RETURN_IF_ERROR(CreateDirectories(dir));
  std::ostringstream csv;
  csv << "angle_deg,offset_diameter,offset_m,tries,converged,probability\n";
  for (const auto& c : result.cells) {
    csv << Num(c.angle_deg, 2) << ',' << Num(c.offset_diameter, 4) << ','
        << Num(c.offset_diameter * cup_diameter_m, 4) << ',' << c.tries << ',' << c.converged << ','
        << Num(c.probability(), 4) << '\n';
  }
  AG_RETURN_IF_ERROR(WriteFileAtomic(dir + "/convergence.csv", csv.str()));

  // Heat map: rows = angular offsets (top: smallest), columns = translational offsets.
  const int cell = 70, left = 90, top = 50, bottom = 50;
  const int w = left + cell * result.num_offsets + 20;
  const int h = top + cell * result.num_angles + bottom;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat level(1, 1, CV_8UC1), color;
  for (int a = 0; a < result.num_angles; ++a) {
    for (int o = 0; o < result.num_offsets; ++o) {
      const auto& c = result.cells[static_cast<size_t>(a) * result.num_offsets + o];
      level.at<uint8_t>(0, 0) = static_cast<uint8_t>(std::lround(255 * c.probability()));
      cv::applyColorMap(level, color, cv::COLORMAP_VIRIDIS);
      const cv::Vec3b bgr = color.at<cv::Vec3b>(0, 0);
      const cv::Rect r(left + o * cell, top + a * cell, cell, cell);
      cv::rectangle(img, r, cv::Scalar(bgr[0], bgr[1], bgr[2]), cv::FILLED);
      const cv::Scalar ink =
          c.probability() > 0.6 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
      cv::putText(img, Num(c.probability(), 2), cv::Point(r.x + 12, r.y + cell / 2 + 6),
                  cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
    }
    cv::putText(img, Num(result.cells[static_cast<size_t>(a) * result.num_offsets].angle_deg, 0),
                cv::Point(left - 40, top + a * cell + cell / 2 + 6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (int o = 0; o < result.num_offsets; ++o) {
    cv::putText(img, Num(result.cells[o].offset_diameter, 2),
                cv::Point(left + o * cell + 15, top + cell * result.num_angles + 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, "P(converged): angle offset (deg, rows) x translation (cup diameters, cols)",
              cv::Point(10, 25), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "deg", cv::Point(10, top + 20), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "translational offset / diameter", cv::Point(left, h - 8),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  AG_RETURN_IF_ERROR(internal::WritePng(dir + "/convergence.png", img));
  return WriteSuiteReport(dir, result.report);
}

}  // namespace autograsp::eval
