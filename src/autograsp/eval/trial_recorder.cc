#include "autograsp/eval/trial_recorder.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "autograsp/common/files.h"
#include "autograsp/eval/replay_page.h"
#include "autograsp/eval/report.h"

namespace autograsp::eval {
namespace {

cv::Mat ToBgr(const robot::CameraImage& img) {
  if (img.empty()) return cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void Draw(cv::Mat& bgr, const std::vector<task::ImageDetection>& dets) {
  for (const auto& d : dets) {
    std::vector<cv::Point> c;
    for (const auto& [u, v] : d.contour) c.emplace_back(u, v);
    if (!c.empty())
      cv::polylines(bgr, std::vector<std::vector<cv::Point>>{c}, true, {0, 255, 255}, 1);
    const cv::Point p(static_cast<int>(std::lround(d.u)), static_cast<int>(std::lround(d.v)));
    cv::drawMarker(bgr, p, {255, 255, 255}, cv::MARKER_CROSS, 12, 2);
    cv::putText(bgr, d.item, p + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255},
                1);
  }
}

/// Plots the planned and executed grasp-frame paths over the perceived items,
/// seen from behind the robot: top view (robot's right to the right, forward
/// up) and side view (robot's right to the right, up). Equal scale, 10 cm grid.
cv::Mat PlotPaths(const std::vector<Vec3>& planned, const std::vector<Vec3>& executed,
                  const std::vector<world::PerceivedItem>& items) {
  const int W = 1000, H = 520, panel_w = W / 2, top = 40, bottom = 40;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<Vec3> all = planned;
  all.insert(all.end(), executed.begin(), executed.end());
  for (const auto& it : items) {
    all.push_back(it.p_B + it.spec.size_m / 2);
    all.push_back(it.p_B - it.spec.size_m / 2);
  }
  if (all.empty()) return img;
  Vec3 lo = all[0], hi = all[0];
  for (const auto& p : all) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo -= Vec3::Constant(0.03);
  hi += Vec3::Constant(0.03);
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()});
  const double s = std::min((panel_w - 40) / span, (H - top - bottom) / span);
  // Horizontal axis: -y (robot's right); vertical: x (top view) or z (side view).
  auto panel = [&](int x0, int axis_v, const std::string& title) {
    auto to_px = [&](double minus_y, double v) {
      return cv::Point(x0 + 20 + static_cast<int>((minus_y + hi.y()) * s),
                       H - bottom - static_cast<int>((v - lo[axis_v]) * s));
    };
    auto pt = [&](const Vec3& p) { return to_px(-p.y(), p[axis_v]); };
    for (double g = std::ceil(-hi.y() * 10) / 10; g <= -lo.y(); g += 0.1) {
      cv::line(img, to_px(g, lo[axis_v]), to_px(g, lo[axis_v] + span), {235, 235, 235}, 1);
    }
    for (double g = std::ceil(lo[axis_v] * 10) / 10; g <= lo[axis_v] + span; g += 0.1) {
      cv::line(img, to_px(-hi.y(), g), to_px(-hi.y() + span, g), {235, 235, 235}, 1);
    }
    for (const auto& it : items) {
      const Vec3 a = it.p_B - it.spec.size_m / 2, b = it.p_B + it.spec.size_m / 2;
      const cv::Scalar color = it.spec.color == "red"    ? cv::Scalar(60, 60, 230)
                               : it.spec.color == "blue" ? cv::Scalar(230, 90, 60)
                                                         : cv::Scalar(60, 200, 60);
      if (axis_v == 2) {
        // Side view: the item's height is exact whatever its yaw.
        cv::rectangle(img, to_px(-a.y(), a[axis_v]), to_px(-b.y(), b[axis_v]), color, 1);
      } else {
        // Top view: the centre, and a circle as large as the footprint's half diagonal.
        const int r = static_cast<int>(it.spec.size_m.head<2>().norm() / 2 * s);
        cv::circle(img, pt(it.p_B), r, color, 1);
        cv::drawMarker(img, pt(it.p_B), color, cv::MARKER_CROSS, 8, 1);
      }
      cv::putText(img, it.spec.name, to_px(-b.y(), b[axis_v]) + cv::Point(3, -3),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, color, 1);
    }
    for (size_t i = 1; i < planned.size(); ++i)
      cv::line(img, pt(planned[i - 1]), pt(planned[i]), {200, 120, 0}, 2);
    for (size_t i = 1; i < executed.size(); ++i)
      cv::line(img, pt(executed[i - 1]), pt(executed[i]), {0, 0, 220}, 1);
    cv::putText(img, title, {x0 + 20, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  };
  panel(0, 0, "top: right = robot's right (-y), up = forward (x)");
  panel(panel_w, 2, "side, from behind: right = -y, up = z");
  cv::putText(img, "grasp frame G: planned (blue), executed (red); items as perceived; grid 10 cm",
              {20, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1);
  return img;
}

nlohmann::ordered_json Vec3Json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// What the robot believed: the items as perceived (robot base frame B, m,
/// rad) and the grasp frame's planned and executed paths (B, m).
nlohmann::ordered_json BeliefJson(const task::Diagnostics& d) {
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  for (const world::PerceivedItem& it : d.perceived) {
    nlohmann::ordered_json item = {{"name", it.spec.name},
                                   {"color", it.spec.color},
                                   {"size_m", Vec3Json(it.spec.size_m)},
                                   {"p_B_m", Vec3Json(it.p_B)},
                                   {"stamp_s", it.stamp_s}};
    if (it.yaw_B) item["yaw_B_rad"] = *it.yaw_B;
    items.push_back(item);
  }
  nlohmann::ordered_json planned = nlohmann::ordered_json::array(),
                         executed = nlohmann::ordered_json::array();
  for (const Vec3& p : d.planned_path_B) planned.push_back(Vec3Json(p));
  for (const Vec3& p : d.executed_path_B) executed.push_back(Vec3Json(p));
  return {{"frame", "robot base B (= world W in the shipped scenes)"},
          {"perceived_items", items},
          {"planned_grasp_path_B_m", planned},
          {"executed_grasp_path_B_m", executed}};
}

}  // namespace

Result<std::string> RecordTrial(const std::string& dir, const PickPlaceTrialResult& r,
                                const RecordOptions& options) {
  if (options.video) AG_RETURN_IF_ERROR(options.video_options.Check());
  AG_RETURN_IF_ERROR(CreateDirectories(dir, "record directory"));
  std::string written;
  const task::Diagnostics& d = r.diagnostics;
  cv::Mat a = ToBgr(d.image1), b = ToBgr(d.image2);
  Draw(a, d.detections1);
  Draw(b, d.detections2);
  if (a.rows != b.rows) cv::resize(b, b, a.size());
  cv::Mat pair;
  cv::hconcat(a, b, pair);
  const std::string pair_path = dir + "/stereo_pair.png";
  if (!cv::imwrite(pair_path, pair)) return Internal(pair_path + ": write failed");
  written += pair_path + "\n";
  if (!d.hand_image.empty()) {
    const std::string hand_path = dir + "/hand_camera.png";
    if (!cv::imwrite(hand_path, ToBgr(d.hand_image))) return Internal(hand_path + ": write failed");
    written += hand_path + "\n";
  }
  const std::string path_png = dir + "/path.png";
  if (!cv::imwrite(path_png, PlotPaths(d.planned_path_B, d.executed_path_B, d.perceived))) {
    return Internal(path_png + ": write failed");
  }
  written += path_png + "\n";
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(TrialToJsonLine(r.record));
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const auto& a : r.outcome.records) {
    actions.push_back({{"name", a.name},
                       {"status", a.status.ToString()},
                       {"start_time_s", a.start_time_s},
                       {"end_time_s", a.end_time_s},
                       {"compute_ms", a.compute_ms}});
  }
  j["actions"] = actions;
  // Every node status change on the robot clock, for replaying the tree.
  nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
  for (const auto& t : r.outcome.transitions) {
    transitions.push_back({{"time_s", t.time_s},
                           {"uid", t.uid},
                           {"path", t.path},
                           {"tag", t.tag},
                           {"from", task::NodeStatusName(t.from)},
                           {"to", task::NodeStatusName(t.to)}});
  }
  j["node_transitions"] = transitions;
  j["events"] = d.events;
  j["believed"] = BeliefJson(d);
  if (r.replay) j["replay_start_s"] = r.replay->start_s();
  const std::string json_path = dir + "/trial.json";
  AG_RETURN_IF_ERROR(WriteFileAtomic(json_path, j.dump(2) + "\n"));
  written += json_path + "\n";
  if (r.replay) {
    const std::string glb = dir + "/trial.glb";
    auto stats = r.replay->WriteGltf(glb);
    if (!stats.ok()) return stats.status();
    written += glb + "\n";
    AG_RETURN_IF_ERROR(WriteReplayPage(dir, j.dump(), {"stereo_pair.png", "hand_camera.png"}));
    written += dir + "/replay.html\n";
    if (options.video) {
      std::vector<sim::ReplayStage> stages;
      for (const auto& a : r.outcome.records) {
        stages.push_back({a.name, a.start_time_s, a.end_time_s});
      }
      const std::string mp4 = dir + "/trial.mp4";
      AG_RETURN_IF_ERROR(r.replay->WriteVideo(mp4, options.video_options, stages));
      written += mp4 + "\n";
    }
  }
  return written;
}

}  // namespace autograsp::eval
