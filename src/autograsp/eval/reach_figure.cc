#include "autograsp/eval/reach_figure.h"

#include <algorithm>
#include <cstdio>

#include "autograsp/eval/plot_internal.h"

namespace autograsp::eval {
namespace {

using planning::ReachQuality;

/// Fig. 4's colours (BGR).
cv::Scalar QualityColour(ReachQuality q) {
  switch (q) {
    case ReachQuality::kWell:
      return {40, 40, 220};
    case ReachQuality::kLessWell:
      return {220, 90, 40};
    case ReachQuality::kBadly:
      return {60, 170, 60};
    case ReachQuality::kUnreachable:
      break;
  }
  return {255, 255, 255};
}

/// One projection: the best quality over axis `depth` of every (u, v) cell,
/// u to the right and v up in the panel.
cv::Mat Projection(const planning::ReachabilityMap& map, int u_axis, int v_axis, int depth_axis,
                   int px) {
  const planning::ReachGrid& g = map.grid;
  const int n[3] = {g.nx, g.ny, g.nz};
  cv::Mat panel(n[v_axis] * px, n[u_axis] * px, CV_8UC3, cv::Scalar(255, 255, 255));
  int ijk[3];
  for (ijk[u_axis] = 0; ijk[u_axis] < n[u_axis]; ++ijk[u_axis]) {
    for (ijk[v_axis] = 0; ijk[v_axis] < n[v_axis]; ++ijk[v_axis]) {
      ReachQuality best = ReachQuality::kUnreachable;
      for (ijk[depth_axis] = 0; ijk[depth_axis] < n[depth_axis]; ++ijk[depth_axis])
        best = std::max(best, map.quality[g.Index(ijk[0], ijk[1], ijk[2])]);
      if (best == ReachQuality::kUnreachable) continue;
      const int x = ijk[u_axis] * px, y = (n[v_axis] - 1 - ijk[v_axis]) * px;
      cv::rectangle(panel, cv::Rect(x, y, px, px), QualityColour(best), cv::FILLED);
    }
  }
  // The shoulder (S's origin) as a cross.
  const double cu = -g.origin_S[u_axis] / g.cell_m * px;
  const double cv_ = n[v_axis] * px + g.origin_S[v_axis] / g.cell_m * px;
  cv::drawMarker(panel, cv::Point(static_cast<int>(cu), static_cast<int>(cv_)), cv::Scalar(0, 0, 0),
                 cv::MARKER_CROSS, 14, 2);
  cv::rectangle(panel, cv::Rect(0, 0, panel.cols, panel.rows), cv::Scalar(0, 0, 0), 1);
  return panel;
}

}  // namespace

Status WriteReachabilityFigure(const planning::ReachabilityMap& map, const std::string& png_path) {
  const planning::ReachGrid& g = map.grid;
  if (g.num_cells() == 0 || map.quality.size() != g.cells.size())
    return InvalidInput(png_path + ": the reachability map has no cells to draw");
  const int px = std::max(2, 360 / std::max({g.nx, g.ny, g.nz}));
  const char* axis_name = "xyz";
  struct View {
    const char* title;
    int u, v, depth;
  };
  const View views[3] = {{"top (S x right, y up)", 0, 1, 2},
                         {"front (S y right, z up)", 1, 2, 0},
                         {"side (S x right, z up)", 0, 2, 1}};
  std::vector<cv::Mat> panels;
  for (const View& v : views) panels.push_back(Projection(map, v.u, v.v, v.depth, px));
  const int margin = 30, top = 70, bottom = 60;
  int width = margin;
  int height = 0;
  for (const cv::Mat& p : panels) {
    width += p.cols + margin;
    height = std::max(height, p.rows);
  }
  cv::Mat img(top + height + bottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  char title[256];
  std::snprintf(
      title, sizeof title,
      "reachability map: %s chain '%s', %d of %d cells of %.0f mm reachable, %d directions",
      map.robot.c_str(), map.chain.c_str(), map.reachable_cells(), g.num_cells(), g.cell_m * 1000,
      static_cast<int>(g.directions_S.size()));
  internal::PutLabel(&img, title, cv::Point(margin, 25), 0.55);
  int x = margin;
  for (int i = 0; i < 3; ++i) {
    panels[i].copyTo(img(cv::Rect(x, top, panels[i].cols, panels[i].rows)));
    internal::PutLabel(&img, views[i].title, cv::Point(x, top - 10));
    char extent[96];
    std::snprintf(extent, sizeof extent, "%c %.0f..%.0f cm", axis_name[views[i].u],
                  g.origin_S[views[i].u] * 100,
                  (g.origin_S[views[i].u] + g.cell_m * (i == 1 ? g.ny : g.nx)) * 100);
    internal::PutLabel(&img, extent, cv::Point(x, top + panels[i].rows + 18));
    x += panels[i].cols + margin;
  }
  int lx = margin;
  const int ly = top + height + 45;
  for (ReachQuality q : {ReachQuality::kWell, ReachQuality::kLessWell, ReachQuality::kBadly}) {
    cv::rectangle(img, cv::Rect(lx, ly - 12, 14, 14), QualityColour(q), cv::FILLED);
    char label[96];
    const int min_dirs = q == ReachQuality::kWell       ? map.options.well_min_directions
                         : q == ReachQuality::kLessWell ? map.options.less_well_min_directions
                                                        : 1;
    std::snprintf(label, sizeof label, "%s (>= %d directions)", planning::ReachQualityName(q),
                  min_dirs);
    internal::PutLabel(&img, label, cv::Point(lx + 20, ly));
    lx += 250;
  }
  internal::PutLabel(&img, "+ shoulder", cv::Point(lx, ly));
  return internal::WritePng(png_path, img);
}

}  // namespace autograsp::eval
