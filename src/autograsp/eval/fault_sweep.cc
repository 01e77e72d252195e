#include "autograsp/eval/fault_sweep.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "autograsp/common/files.h"
#include "autograsp/eval/plot_internal.h"
#include "autograsp/math/statistics.h"

namespace autograsp::eval {
namespace {

std::string Num(double v, int digits = 4) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

const SweepParameter* FindParameter(const std::string& name) {
  for (const SweepParameter& p : PickPlaceSweepParameters()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

SweepPoint Point(double value, const SuiteReport& r) {
  SweepPoint p;
  p.value = value;
  p.trials = static_cast<int>(r.trials.size());
  p.successes = CountSuccesses(r.trials);
  std::vector<double> pos;
  for (const TrialRecord& t : r.trials) {
    if (auto it = t.metrics.find("position_error_mm"); it != t.metrics.end()) {
      pos.insert(pos.end(), it->second.begin(), it->second.end());
    }
  }
  p.failures_by_reason = FailuresByReason(r.trials);
  std::tie(p.wilson_lo, p.wilson_hi) = Wilson95(p.successes, p.trials);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SampleSummary s = Summarize(pos);
  p.position_error_mm_mean = s.n > 0 ? s.mean : nan;
  p.position_error_mm_p95 = s.n > 0 ? s.p95 : nan;
  return p;
}

std::string SweepJson(const SweepOptions& o, const SweepParameter& param,
                      const std::vector<SweepPoint>& points) {
  nlohmann::ordered_json j;
  j["suite"] = "pick-place";
  j["parameter"] = param.name;
  j["unit"] = param.unit;
  j["description"] = param.description;
  j["seed"] = o.suite.seed;
  j["trials_per_value"] = o.suite.trials;
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (const SweepPoint& p : points) {
    nlohmann::ordered_json e;
    e["value"] = p.value;
    e["trials"] = p.trials;
    e["successes"] = p.successes;
    e["success_rate"] = p.trials > 0 ? static_cast<double>(p.successes) / p.trials : 0.0;
    e["wilson95"] = {p.wilson_lo, p.wilson_hi};
    e["position_error_mm"] = {{"mean", p.position_error_mm_mean}, {"p95", p.position_error_mm_p95}};
    e["failures_by_reason"] = p.failures_by_reason;
    pts.push_back(e);
  }
  j["points"] = pts;
  return j.dump(2) + "\n";
}

/// Success rate (with Wilson intervals) above, mean position error below,
/// against the value.
Status WriteSweepPlot(const std::string& path, const SweepParameter& param,
                      const std::vector<SweepPoint>& points) {
  const int W = 640, H = 560, x0 = 80, side_w = 500, top0 = 50, panel_h = 190, gap = 70;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double vmin = points.front().value, vmax = points.front().value, emax = 0;
  for (const SweepPoint& p : points) {
    vmin = std::min(vmin, p.value);
    vmax = std::max(vmax, p.value);
    if (std::isfinite(p.position_error_mm_p95)) emax = std::max(emax, p.position_error_mm_p95);
  }
  if (vmax == vmin) vmax = vmin + 1;
  emax = emax > 0 ? emax * 1.1 : 1;
  const auto X = [&](double v) {
    return x0 + static_cast<int>(std::lround((v - vmin) / (vmax - vmin) * side_w));
  };
  const cv::Scalar black(0, 0, 0), grey(225, 225, 225), blue(200, 80, 0), red(40, 40, 210);
  const auto text = [&](const std::string& s, cv::Point at, double scale = 0.45) {
    internal::PutLabel(&img, s, at, scale);
  };
  for (int panel = 0; panel < 2; ++panel) {
    const int top = top0 + panel * (panel_h + gap), bottom = top + panel_h;
    const double ymax = panel == 0 ? 1.0 : emax;
    const auto Y = [&](double y) {
      return bottom - static_cast<int>(std::lround(y / ymax * panel_h));
    };
    for (int k = 0; k <= 4; ++k) {
      const double y = ymax * k / 4;
      cv::line(img, cv::Point(x0, Y(y)), cv::Point(x0 + side_w, Y(y)), grey);
      text(Num(y, 3), cv::Point(x0 - 48, Y(y) + 4), 0.4);
    }
    for (const SweepPoint& p : points) {
      cv::line(img, cv::Point(X(p.value), top), cv::Point(X(p.value), bottom), grey);
      text(Num(p.value), cv::Point(X(p.value) - 12, bottom + 18), 0.4);
    }
    cv::rectangle(img, cv::Point(x0, top), cv::Point(x0 + side_w, bottom), black);
    cv::Point prev(-1, -1);
    for (const SweepPoint& p : points) {
      const double y = panel == 0 ? (p.trials ? static_cast<double>(p.successes) / p.trials : 0)
                                  : p.position_error_mm_mean;
      if (!std::isfinite(y)) continue;
      const cv::Point q(X(p.value), Y(y));
      if (panel == 0) {
        cv::line(img, cv::Point(q.x, Y(p.wilson_lo)), cv::Point(q.x, Y(p.wilson_hi)), blue, 2);
        cv::line(img, cv::Point(q.x - 5, Y(p.wilson_lo)), cv::Point(q.x + 5, Y(p.wilson_lo)), blue);
        cv::line(img, cv::Point(q.x - 5, Y(p.wilson_hi)), cv::Point(q.x + 5, Y(p.wilson_hi)), blue);
      } else if (std::isfinite(p.position_error_mm_p95)) {
        cv::drawMarker(img, cv::Point(q.x, Y(p.position_error_mm_p95)), red,
                       cv::MARKER_TILTED_CROSS, 8, 1, cv::LINE_AA);
      }
      if (prev.x >= 0) cv::line(img, prev, q, panel == 0 ? blue : red, 2, cv::LINE_AA);
      cv::circle(img, q, 4, panel == 0 ? blue : red, -1, cv::LINE_AA);
      prev = q;
    }
    text(panel == 0 ? "success rate (Wilson 95 % interval)"
                    : "position error, mm (dot: mean, cross: p95)",
         cv::Point(x0, top - 8));
  }
  text("pick-place sweep: " + param.name + " (" + param.unit + ")", cv::Point(10, 22), 0.55);
  return internal::WritePng(path, img);
}

/// Every kind of streamed sensor of the trial world.
std::array<sim::SensorStreamOptions*, 4> Streams(PickPlaceSuiteOptions* o) {
  sim::SensorStreamsOptions& s = o->trial.streams;
  return {&s.encoders, &s.hands, &s.force_torque, &s.tactile};
}

}  // namespace

const std::vector<SweepParameter>& PickPlaceSweepParameters() {
  static const std::vector<SweepParameter> params = {
      {"noise", "intensity levels", "camera pixel noise sigma", 0, 50,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.pixel_noise_sigma = v; }},
      {"drop-frames", "probability", "each camera frame lost with this probability", 0, 0.9,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.frame_drop_probability = v; }},
      {"sensor-lag-ms", "ms", "delivery lag of every streamed sensor (encoders, hand, F/T)", 0,
       1000,
       [](double v, PickPlaceSuiteOptions* o) {
         for (sim::SensorStreamOptions* s : Streams(o)) s->lag_s = v / 1000;
       }},
      {"sensor-drop", "probability", "each streamed sensor sample lost with this probability", 0,
       0.9,
       [](double v, PickPlaceSuiteOptions* o) {
         for (sim::SensorStreamOptions* s : Streams(o)) s->drop_probability = v;
       }},
      {"mount-error-mm", "mm",
       "every camera mount moved this far (random direction) after the robot calibrated it", 0, 100,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.faults.extra_mount_error_m = v / 1000; }},
      {"encoder-noise-mrad", "mrad", "Gaussian noise on every joint reading", 0, 100,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.faults.encoder_noise_rad = v / 1000; }},
      {"joint-friction-nm", "N m", "dry friction on every arm joint", 0, 100,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.faults.joint_friction_Nm = v; }},
      {"push-ns", "N s", "a horizontal push on the item when the robot first touches it", 0, 10,
       [](double v, PickPlaceSuiteOptions* o) { o->trial.faults.push_impulse_Ns = v; }},
      {"image-latency-ms", "ms", "every camera frame shows the world as it was this long ago", 0,
       500, [](double v, PickPlaceSuiteOptions* o) { o->trial.faults.image_latency_s = v / 1000; }},
      {"dead-finger", "actuator index",
       "the hand motor of this index takes no command (-1: none; a jaw's fingers are 0 and 1)", -1,
       31,
       [](double v, PickPlaceSuiteOptions* o) {
         o->trial.faults.dead_hand_actuator = static_cast<int>(v);
       }},
      {"mass-scale", "x nominal", "every item's true mass (instance errors: 0.7-1.4)", 0.1, 10,
       [](double v, PickPlaceSuiteOptions* o) {
         o->trial.instance_errors.mass_scale_min = o->trial.instance_errors.mass_scale_max = v;
       }},
      {"friction-scale", "x nominal",
       "every item's true sliding friction (instance errors: 0.5-1.2)", 0.05, 5,
       [](double v, PickPlaceSuiteOptions* o) {
         o->trial.instance_errors.friction_scale_min = o->trial.instance_errors.friction_scale_max =
             v;
       }},
  };
  return params;
}

Status SweepOptions::Check() const {
  const SweepParameter* p = FindParameter(parameter);
  if (!p) {
    std::string known;
    for (const SweepParameter& q : PickPlaceSweepParameters()) {
      known += (known.empty() ? "" : ", ") + q.name;
    }
    return InvalidInput("--param: unknown fault '" + parameter + "'; expected one of: " + known);
  }
  if (values.empty() || values.size() > 20) {
    return InvalidInput("--values: expected 1 to 20 values, got " + std::to_string(values.size()));
  }
  for (double v : values) {
    if (!(v >= p->min && v <= p->max)) {
      return InvalidInput("--values: " + Num(v) + " is outside " + p->name + "'s range [" +
                          Num(p->min) + ", " + Num(p->max) + "] (" + p->unit + ")");
    }
  }
  if (p->name == "dead-finger") {
    for (double v : values) {
      if (v != std::floor(v)) return InvalidInput("--values: dead-finger takes actuator indices");
    }
  }
  if (p->name == "mass-scale" || p->name == "friction-scale") {
    if (!suite.trial.instance_errors.enabled) {
      return InvalidInput("--param " + p->name +
                          " sets the instance errors' range: it needs "
                          "--instance-errors on");
    }
  }
  return suite.Check();
}

Result<std::vector<SweepPoint>> RunSweep(
    const SweepOptions& o, const std::function<void(int, const TrialRecord&)>& progress) {
  AG_RETURN_IF_ERROR(o.Check());
  const SweepParameter& param = *FindParameter(o.parameter);
  AG_RETURN_IF_ERROR(CreateDirectories(o.suite.out_dir, "output directory"));
  std::vector<SweepPoint> points;
  for (size_t k = 0; k < o.values.size(); ++k) {
    PickPlaceSuiteOptions so = o.suite;
    param.apply(o.values[k], &so);
    so.out_dir = o.suite.out_dir + "/" + param.name + "=" + Num(o.values[k]);
    Result<SuiteReport> r = RunPickPlaceSuite(so, [&](const TrialRecord& t) {
      if (progress) progress(static_cast<int>(k), t);
    });
    if (!r.ok()) return r.status();
    points.push_back(Point(o.values[k], *r));
  }
  AG_RETURN_IF_ERROR(WriteFileAtomic(o.suite.out_dir + "/sweep.json", SweepJson(o, param, points)));
  AG_RETURN_IF_ERROR(WriteSweepPlot(o.suite.out_dir + "/sweep.png", param, points));
  return points;
}

}  // namespace autograsp::eval
