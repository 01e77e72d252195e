#include "autograsp/eval/trial_recorder.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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
    if (!c.empty()) cv::polylines(bgr, std::vector<std::vector<cv::Point>>{c}, true, {0, 255, 255}, 1);
    const cv::Point p(static_cast<int>(std::lround(d.u)), static_cast<int>(std::lround(d.v)));
    cv::drawMarker(bgr, p, {255, 255, 255}, cv::MARKER_CROSS, 12, 2);
    cv::putText(bgr, d.item, p + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1);
  }
}

/// Plots two views of the paths: top (x right... y up in B) and side (x, z).
cv::Mat PlotPaths(const std::vector<Vec3>& planned, const std::vector<Vec3>& executed) {
  const int W = 1000, H = 500;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<Vec3> all = planned;
  all.insert(all.end(), executed.begin(), executed.end());
  if (all.empty()) return img;
  Vec3 lo = all[0], hi = all[0];
  for (const auto& p : all) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 pad = Vec3::Constant(0.02);
  lo -= pad;
  hi += pad;
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()});
  auto panel = [&](int x0, int axis_u, int axis_v, const std::string& title) {
    const double s = (W / 2 - 40) / span;
    auto to_px = [&](const Vec3& p) {
      return cv::Point(x0 + 20 + static_cast<int>((p[axis_u] - lo[axis_u]) * s),
                       H - 30 - static_cast<int>((p[axis_v] - lo[axis_v]) * s));
    };
    for (size_t i = 1; i < planned.size(); ++i)
      cv::line(img, to_px(planned[i - 1]), to_px(planned[i]), {200, 120, 0}, 2);
    for (size_t i = 1; i < executed.size(); ++i)
      cv::line(img, to_px(executed[i - 1]), to_px(executed[i]), {0, 0, 220}, 1);
    cv::putText(img, title, {x0 + 20, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  };
  panel(0, 1, 0, "top view: B y (right = +y) vs B x");
  panel(W / 2, 0, 2, "side view: B x vs B z (up)");
  cv::putText(img, "planned (blue), executed (red); grid-free, equal scale", {20, H - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1);
  return img;
}

}  // namespace

Result<std::string> RecordTrial(const std::string& dir, const PickPlaceTrialResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return InvalidInput(dir + ": cannot create record directory: " + ec.message());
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
  if (!cv::imwrite(path_png, PlotPaths(d.planned_path_B, d.executed_path_B))) {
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
  j["events"] = d.events;
  const std::string json_path = dir + "/trial.json";
  AG_RETURN_IF_ERROR(WriteFileAtomic(json_path, j.dump(2) + "\n"));
  written += json_path + "\n";
  return written;
}

}  // namespace autograsp::eval
