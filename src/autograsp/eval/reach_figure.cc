#include "autograsp/eval/reach_figure.h"

#include <algorithm>
#include <cstdio>
#include <functional>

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

/// A panel of nu x nv squares of `px` pixels, u to the right and v up,
/// square (u, v) coloured by quality(u, v).
cv::Mat Panel(int nu, int nv, int px, const std::function<ReachQuality(int, int)>& quality) {
  cv::Mat panel(nv * px, nu * px, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int u = 0; u < nu; ++u) {
    for (int v = 0; v < nv; ++v) {
      const ReachQuality q = quality(u, v);
      if (q == ReachQuality::kUnreachable) continue;
      cv::rectangle(panel, cv::Rect(u * px, (nv - 1 - v) * px, px, px), QualityColour(q),
                    cv::FILLED);
    }
  }
  return panel;
}

/// Marks the point at (u, v) cells from the panel's lower left corner.
void Mark(cv::Mat* panel, double u, double v, int px) {
  cv::drawMarker(*panel,
                 cv::Point(static_cast<int>(u * px), static_cast<int>(panel->rows - v * px)),
                 cv::Scalar(0, 0, 0), cv::MARKER_CROSS, 12, 2);
}

struct Titled {
  cv::Mat panel;
  std::string title, extent;
};

}  // namespace

Status WriteReachabilityFigure(const planning::ReachabilityMap& map,
                               const std::vector<planning::ShoulderPose>& poses,
                               const std::string& png_path) {
  const planning::ReachGrid& g = map.grid;
  if (g.num_cells() == 0 || map.quality.size() != g.cells.size())
    return InvalidInput(png_path + ": the reachability map has no cells to draw");
  const int px = std::max(2, 300 / std::max({g.nx, g.ny, g.nz}));
  auto cell_q = [&](int i, int j, int k) { return map.quality[g.Index(i, j, k)]; };
  // The layers holding S's origin.
  const int j0 = std::clamp(static_cast<int>(-g.origin_S.y() / g.cell_m), 0, g.ny - 1);
  const int k0 = std::clamp(static_cast<int>(-g.origin_S.z() / g.cell_m), 0, g.nz - 1);
  auto cm = [](double m) { return static_cast<int>(std::lround(m * 100)); };
  char buf[160];
  std::vector<Titled> panels;
  {
    Titled t{Panel(g.nx, g.ny, px, [&](int u, int v) { return cell_q(u, v, k0); }),
             "slice S z = 0 (x right, y up)", ""};
    Mark(&t.panel, -g.origin_S.x() / g.cell_m, -g.origin_S.y() / g.cell_m, px);
    std::snprintf(buf, sizeof buf, "x %d..%d cm, y %d..%d cm", cm(g.origin_S.x()),
                  cm(g.origin_S.x() + g.nx * g.cell_m), cm(g.origin_S.y()),
                  cm(g.origin_S.y() + g.ny * g.cell_m));
    t.extent = buf;
    panels.push_back(t);
  }
  {
    Titled t{Panel(g.nx, g.nz, px, [&](int u, int v) { return cell_q(u, j0, v); }),
             "slice S y = 0 (x right, z up)", ""};
    Mark(&t.panel, -g.origin_S.x() / g.cell_m, -g.origin_S.z() / g.cell_m, px);
    std::snprintf(buf, sizeof buf, "x %d..%d cm, z %d..%d cm", cm(g.origin_S.x()),
                  cm(g.origin_S.x() + g.nx * g.cell_m), cm(g.origin_S.z()),
                  cm(g.origin_S.z() + g.nz * g.cell_m));
    t.extent = buf;
    panels.push_back(t);
  }
  if (!poses.empty()) {
    // The union in B: a grid of the map's cell size over every pose's cube.
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    const Vec3 extent(g.nx * g.cell_m, g.ny * g.cell_m, g.nz * g.cell_m);
    for (const planning::ShoulderPose& p : poses) {
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner = g.origin_S + Vec3(c & 1 ? extent.x() : 0, c & 2 ? extent.y() : 0,
                                              c & 4 ? extent.z() : 0);
        const Vec3 b = p.X_B_S * corner;
        lo = lo.cwiseMin(b);
        hi = hi.cwiseMax(b);
      }
    }
    const double cell = g.cell_m;
    const int n[3] = {static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)),
                      static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)),
                      static_cast<int>(std::ceil((hi.z() - lo.z()) / cell))};
    std::vector<Pose> X_S_B;
    for (const planning::ShoulderPose& p : poses) X_S_B.push_back(p.X_B_S.inverse());
    std::vector<ReachQuality> uni(static_cast<size_t>(n[0]) * n[1] * n[2]);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec3 c_B = lo + cell * Vec3(i + 0.5, j + 0.5, k + 0.5);
          ReachQuality best = ReachQuality::kUnreachable;
          for (const Pose& X : X_S_B) best = std::max(best, map.QualityAt(X * c_B));
          uni[i + n[0] * (j + n[1] * k)] = best;
        }
    auto best_along = [&](int i, int j, int k, int axis) {
      ReachQuality best = ReachQuality::kUnreachable;
      int ijk[3] = {i, j, k};
      for (ijk[axis] = 0; ijk[axis] < n[axis]; ++ijk[axis])
        best = std::max(best, uni[ijk[0] + n[0] * (ijk[1] + n[1] * ijk[2])]);
      return best;
    };
    std::string names;
    for (const planning::ShoulderPose& p : poses) names += (names.empty() ? "" : ", ") + p.name;
    Titled top{Panel(n[0], n[1], px, [&](int u, int v) { return best_along(u, v, 0, 2); }),
               "union over " + std::to_string(poses.size()) + " shoulder poses, B from above", ""};
    Titled side{Panel(n[0], n[2], px, [&](int u, int v) { return best_along(u, 0, v, 1); }),
                "the union, B from the side (x right, z up)", ""};
    for (const planning::ShoulderPose& p : poses) {
      const Vec3 s = (p.X_B_S.translation() - lo) / cell;
      Mark(&top.panel, s.x(), s.y(), px);
      Mark(&side.panel, s.x(), s.z(), px);
    }
    std::snprintf(buf, sizeof buf, "x %d..%d cm, y %d..%d cm; %s", cm(lo.x()), cm(hi.x()),
                  cm(lo.y()), cm(hi.y()), names.c_str());
    top.extent = buf;
    std::snprintf(buf, sizeof buf, "x %d..%d cm, z %d..%d cm", cm(lo.x()), cm(hi.x()), cm(lo.z()),
                  cm(hi.z()));
    side.extent = buf;
    panels.push_back(top);
    panels.push_back(side);
  }

  const int margin = 30, top = 70, bottom = 60;
  int width = margin, height = 0;
  for (const Titled& t : panels) {
    width += std::max(t.panel.cols, 260) + margin;
    height = std::max(height, t.panel.rows);
  }
  cv::Mat img(top + height + bottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  std::snprintf(buf, sizeof buf,
                "reachability map: %s chain '%s', %d of %d cells of %.0f mm reachable, %d "
                "directions",
                map.robot.c_str(), map.chain.c_str(), map.reachable_cells(), g.num_cells(),
                g.cell_m * 1000, static_cast<int>(g.directions_S.size()));
  internal::PutLabel(&img, buf, cv::Point(margin, 25), 0.55);
  int x = margin;
  for (Titled& t : panels) {
    cv::rectangle(t.panel, cv::Rect(0, 0, t.panel.cols, t.panel.rows), cv::Scalar(0, 0, 0), 1);
    t.panel.copyTo(img(cv::Rect(x, top, t.panel.cols, t.panel.rows)));
    internal::PutLabel(&img, t.title, cv::Point(x, top - 10), 0.4);
    internal::PutLabel(&img, t.extent, cv::Point(x, top + t.panel.rows + 18), 0.4);
    x += std::max(t.panel.cols, 260) + margin;
  }
  int lx = margin;
  const int ly = top + height + 48;
  for (ReachQuality q : {ReachQuality::kWell, ReachQuality::kLessWell, ReachQuality::kBadly}) {
    cv::rectangle(img, cv::Rect(lx, ly - 12, 14, 14), QualityColour(q), cv::FILLED);
    const int min_dirs = q == ReachQuality::kWell       ? map.options.well_min_directions
                         : q == ReachQuality::kLessWell ? map.options.less_well_min_directions
                                                        : 1;
    std::snprintf(buf, sizeof buf, "%s (>= %d directions)", planning::ReachQualityName(q),
                  min_dirs);
    internal::PutLabel(&img, buf, cv::Point(lx + 20, ly));
    lx += 250;
  }
  internal::PutLabel(&img, "+ shoulder", cv::Point(lx, ly));
  return internal::WritePng(png_path, img);
}

}  // namespace autograsp::eval
