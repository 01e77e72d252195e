// The reachability figure on a map built by hand: the slice through the
// shoulder shows the one well-reached cell in Fig. 4's red where it is, and
// the union over two shoulder poses shows it twice, once per pose.
#include "autograsp/eval/reach_figure.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "autograsp/planning/sphere_directions.h"

namespace autograsp::eval {
namespace {

/// Pixels of `img` that are Fig. 4's red (BGR 40, 40, 220).
int RedPixels(const cv::Mat& img) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += p[0] == 40 && p[1] == 40 && p[2] == 220;
    }
  return n;
}

TEST(ReachabilityFigure, DrawsTheWellReachedCellInRedOncePerPose) {
  planning::ReachabilityMap map;
  map.robot = "test";
  map.chain = "arm";
  map.options.num_directions = 64;
  map.options.well_min_directions = 2;
  map.options.less_well_min_directions = 1;
  planning::ReachGrid& g = map.grid;
  g.nx = g.ny = g.nz = 10;
  g.cell_m = 0.02;
  g.origin_S = Vec3::Constant(-0.1);
  g.cells.assign(1000, planning::DirectionSet{});
  g.directions_S = planning::SaffKuijlaarsSpiral(64);
  // Cell (7, 5, 5): in the slice S z = 0 (layer 5) and in S y = 0 (layer 5).
  g.cells[g.Index(7, 5, 5)].set(3);
  g.cells[g.Index(7, 5, 5)].set(40);
  map.ClassifyCells();
  ASSERT_EQ(map.quality[g.Index(7, 5, 5)], planning::ReachQuality::kWell);

  const std::string dir =
      std::filesystem::temp_directory_path() / ("reach_figure_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(WriteReachabilityFigure(map, {}, dir + "/one.png").ok());
  const cv::Mat one = cv::imread(dir + "/one.png");
  ASSERT_FALSE(one.empty());
  // Two slices, one cell each (the legend's swatch is 14 x 14 more).
  const int px = 300 / 10;
  EXPECT_EQ(RedPixels(one), 2 * px * px + 14 * 14);

  std::vector<planning::ShoulderPose> poses(2);
  poses[0].name = "a";
  poses[1].name = "b";
  poses[1].X_B_S.translation() = Vec3(0, 0.1, 0);  // five cells to the left
  ASSERT_TRUE(WriteReachabilityFigure(map, poses, dir + "/two.png").ok());
  const cv::Mat two = cv::imread(dir + "/two.png");
  ASSERT_FALSE(two.empty());
  // The union: from above the cell once per pose; from the side both on one line of sight.
  EXPECT_EQ(RedPixels(two), (2 + 2 + 1) * px * px + 14 * 14);

  planning::ReachabilityMap empty;
  EXPECT_FALSE(WriteReachabilityFigure(empty, {}, dir + "/none.png").ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autograsp::eval
