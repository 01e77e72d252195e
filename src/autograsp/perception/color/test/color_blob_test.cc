#include "autograsp/perception/color/color_blob.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/test/synthetic_images.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/perception/color/stereo_box_locator.h"

namespace autograsp::perception {
namespace {

using testing::AddNoise;
using testing::FillRotatedRect;
using testing::Gray;

constexpr double kDeg = M_PI / 180;
const cv::Scalar kRed(200, 18, 24);    // hue ~179 (just below the wrap)
const cv::Scalar kGreen(20, 190, 30);  // hue ~62
const cv::Scalar kBlue(25, 30, 210);   // hue ~119

ColorBlobOptions Opts(HsvRange r) {
  ColorBlobOptions o;
  o.range = r;
  return o;
}

TEST(ColorBlobTest, RotatedRectangleCentroidAndAxis) {
  for (const double angle_deg : {0.0, 17.0, 30.0, 45.0, 100.0, 135.0, 172.0}) {
    robot::CameraImage im = Gray(640, 480);
    const Eigen::Vector2d c(321.37, 205.81);
    FillRotatedRect(&im, c, 90, 30, angle_deg * kDeg, kRed);
    AddNoise(&im, 6, 11);
    const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultRedRange()));
    ASSERT_TRUE(blob.ok()) << blob.status().ToString();
    EXPECT_LT((blob->centroid_px - c).norm(), 0.1) << "angle " << angle_deg;
    EXPECT_LT(PeriodicAngleDistance(blob->major_axis_angle_rad, angle_deg * kDeg, M_PI), 0.5 * kDeg)
        << "angle " << angle_deg << " got " << blob->major_axis_angle_rad / kDeg;
    EXPECT_GE(blob->major_axis_angle_rad, 0);
    EXPECT_LT(blob->major_axis_angle_rad, M_PI);
    EXPECT_NEAR(blob->area_px, 90 * 30, 0.03 * 90 * 30);
    EXPECT_NEAR(blob->elongation, 3.0, 0.15);
    const Eigen::Vector4i& b = blob->bbox_px;
    EXPECT_TRUE(c.x() > b[0] && c.x() < b[0] + b[2] && c.y() > b[1] && c.y() < b[1] + b[3]);
    EXPECT_GT(blob->contour_px.size(), 100u);
  }
}

TEST(ColorBlobTest, AxisAngleIncreasesTowardsImageDown) {
  // A bar going right and down (+u, +v) has a small positive angle.
  robot::CameraImage im = Gray(320, 240);
  FillRotatedRect(&im, {160, 120}, 100, 20, 20 * kDeg, kBlue);
  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultBlueRange()));
  ASSERT_TRUE(blob.ok());
  EXPECT_NEAR(blob->major_axis_angle_rad, 20 * kDeg, 0.5 * kDeg);
}

TEST(ColorBlobTest, RedRangeWrapsThroughZeroHue) {
  // Both sides of hue 0: a magenta-red (hue ~174) and an orange-red (hue ~4).
  robot::CameraImage im = Gray(640, 480);
  FillRotatedRect(&im, {200, 240}, 60, 60, 0, cv::Scalar(220, 0, 40));
  FillRotatedRect(&im, {230, 240}, 20, 60, 0, cv::Scalar(220, 30, 0));
  AddNoise(&im, 4, 5);
  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultRedRange()));
  ASSERT_TRUE(blob.ok());
  // One blob spanning both hues: [170, 240] x [210, 270].
  EXPECT_NEAR(blob->centroid_px.x(), 205, 0.1);
  EXPECT_NEAR(blob->centroid_px.y(), 240, 0.1);
  EXPECT_NEAR(blob->area_px, 70 * 60, 0.03 * 70 * 60);
  // Without the wrap only the orange part (hue 0..8) passes.
  ColorBlobOptions no_wrap = Opts({0, 8, 120, 40});
  const Result<ColorBlob> part = FindLargestColorBlob(im, no_wrap);
  ASSERT_TRUE(part.ok());
  EXPECT_NEAR(part->area_px, 20 * 60, 0.1 * 20 * 60);
}

TEST(ColorBlobTest, MorphologyRemovesSaltNoiseAndFillsHoles) {
  robot::CameraImage im = Gray(640, 480);
  const Eigen::Vector2d c(400.25, 300.75);
  FillRotatedRect(&im, c, 70, 40, 25 * kDeg, kGreen);
  // A specular highlight (white) inside the object.
  FillRotatedRect(&im, c + Eigen::Vector2d(8, -5), 6, 6, 0, cv::Scalar(250, 250, 250));
  AddNoise(&im, 6, 3);
  // Salt: 3000 isolated green pixels and 40 2x2 specks all over the image.
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> U(0, 639), V(0, 479);
  cv::Mat view = testing::View(&im);
  for (int i = 0; i < 3000; ++i) view.at<cv::Vec3b>(V(rng), U(rng)) = cv::Vec3b(20, 190, 30);
  for (int i = 0; i < 40; ++i)
    cv::rectangle(view, cv::Rect(U(rng) % 630, V(rng) % 470, 2, 2), kGreen, cv::FILLED);

  ColorBlobOptions raw = Opts(DefaultGreenRange());
  raw.open_kernel_px = 0;
  raw.close_kernel_px = 0;
  raw.min_area_px = 0;
  const Result<ColorBlob> unfiltered = FindLargestColorBlob(im, raw);
  ASSERT_TRUE(unfiltered.ok());

  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultGreenRange()));
  ASSERT_TRUE(blob.ok());
  // The cleaned blob is the object with its highlight filled in.
  EXPECT_LT((blob->centroid_px - c).norm(), 0.1);
  EXPECT_NEAR(blob->area_px, 70 * 40, 0.03 * 70 * 40);
  EXPECT_LT(PeriodicAngleDistance(blob->major_axis_angle_rad, 25 * kDeg, M_PI), 0.5 * kDeg);

  // Salt alone, with no object: nothing survives the opening.
  robot::CameraImage salt_only = Gray(640, 480);
  cv::Mat sview = testing::View(&salt_only);
  for (int i = 0; i < 3000; ++i) sview.at<cv::Vec3b>(V(rng), U(rng)) = cv::Vec3b(20, 190, 30);
  EXPECT_EQ(FindLargestColorBlob(salt_only, Opts(DefaultGreenRange())).status().code(),
            StatusCode::kNotFound);
  EXPECT_TRUE(FindLargestColorBlob(salt_only, raw).ok());
}

TEST(ColorBlobTest, PicksTheLargestBlob) {
  robot::CameraImage im = Gray(640, 480);
  FillRotatedRect(&im, {100, 100}, 40, 40, 0, kRed);
  FillRotatedRect(&im, {450.5, 320.5}, 60, 50, 0, kRed);
  FillRotatedRect(&im, {550, 80}, 30, 30, 0, kRed);
  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultRedRange()));
  ASSERT_TRUE(blob.ok());
  EXPECT_LT((blob->centroid_px - Eigen::Vector2d(450.5, 320.5)).norm(), 0.1);
}

TEST(ColorBlobTest, NothingFoundIsNotFound) {
  robot::CameraImage im = Gray(640, 480);
  AddNoise(&im, 8, 1);
  FillRotatedRect(&im, {300, 200}, 50, 50, 0, kBlue);
  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultRedRange()));
  EXPECT_EQ(blob.status().code(), StatusCode::kNotFound);
  // Too small for min_area_px is also NotFound.
  robot::CameraImage tiny = Gray(640, 480);
  FillRotatedRect(&tiny, {300, 200}, 6, 6, 0, kRed);
  ColorBlobOptions o = Opts(DefaultRedRange());
  o.min_area_px = 100;
  const Result<ColorBlob> small = FindLargestColorBlob(tiny, o);
  EXPECT_EQ(small.status().code(), StatusCode::kNotFound);
  EXPECT_NE(small.status().message().find("min_area_px"), std::string::npos);
}

TEST(ColorBlobTest, BadImagesAndOptionsAreInvalidInput) {
  robot::CameraImage im = Gray(640, 480);
  im.rgb.resize(im.rgb.size() - 3);
  const Result<ColorBlob> short_buffer = FindLargestColorBlob(im, ColorBlobOptions{});
  EXPECT_EQ(short_buffer.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(short_buffer.status().message().find("RGB bytes"), std::string::npos)
      << short_buffer.status().message();
  robot::CameraImage empty;
  EXPECT_EQ(FindLargestColorBlob(empty, ColorBlobOptions{}).status().code(),
            StatusCode::kInvalidInput);

  ColorBlobOptions bad;
  bad.range.h_hi = 180;
  EXPECT_EQ(bad.Check().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(FindLargestColorBlob(Gray(64, 48), bad).status().code(), StatusCode::kInvalidInput);
  bad = ColorBlobOptions{};
  bad.open_kernel_px = -1;
  EXPECT_FALSE(bad.Check().ok());
  bad = ColorBlobOptions{};
  bad.min_area_px = std::nan("");
  EXPECT_FALSE(bad.Check().ok());
  EXPECT_TRUE(ColorBlobOptions{}.Check().ok());
}

TEST(ColorBlobTest, MultiColourMatchesSingleColour) {
  robot::CameraImage im = Gray(640, 480);
  FillRotatedRect(&im, {150.3, 120.6}, 80, 30, 10 * kDeg, kRed);
  FillRotatedRect(&im, {350.1, 300.2}, 50, 50, 0, kGreen);
  AddNoise(&im, 6, 9);
  const std::vector<ColorBlobOptions> opts{Opts(DefaultRedRange()), Opts(DefaultGreenRange()),
                                           Opts(DefaultBlueRange())};
  const std::vector<Result<ColorBlob>> all = FindLargestColorBlobs(im, opts);
  ASSERT_EQ(all.size(), 3u);
  ASSERT_TRUE(all[0].ok());
  ASSERT_TRUE(all[1].ok());
  EXPECT_EQ(all[2].status().code(), StatusCode::kNotFound);
  EXPECT_LT((all[0]->centroid_px - Eigen::Vector2d(150.3, 120.6)).norm(), 0.1);
  EXPECT_LT((all[1]->centroid_px - Eigen::Vector2d(350.1, 300.2)).norm(), 0.1);
  for (int i = 0; i < 2; ++i) {
    const Result<ColorBlob> one = FindLargestColorBlob(im, opts[i]);
    ASSERT_TRUE(one.ok());
    EXPECT_EQ(one->centroid_px, all[i]->centroid_px);
    EXPECT_EQ(one->contour_px.size(), all[i]->contour_px.size());
  }
  // A bad image fails every entry.
  robot::CameraImage bad = Gray(10, 10);
  bad.width = 11;
  for (const auto& r : FindLargestColorBlobs(bad, opts))
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
}

TEST(ColorBlobTest, EachDefaultRangeTakesOnlyItsOwnColour) {
  // Five saturated squares, as MuJoCo renders the items' pure colours
  // (shaded); every default range finds its own square and no other.
  const std::vector<std::pair<HsvRange, cv::Scalar>> colours{
      {DefaultRedRange(), kRed},
      {DefaultGreenRange(), kGreen},
      {DefaultBlueRange(), kBlue},
      {DefaultYellowRange(), cv::Scalar(190, 185, 20)},    // hue ~29
      {DefaultMagentaRange(), cv::Scalar(180, 15, 190)}};  // hue ~151
  robot::CameraImage im = Gray(640, 480);
  std::vector<Eigen::Vector2d> centres;
  for (size_t i = 0; i < colours.size(); ++i) {
    centres.emplace_back(70.4 + 120 * i, 240.3);
    FillRotatedRect(&im, centres.back(), 60, 60, 0, colours[i].second);
  }
  AddNoise(&im, 6, 13);
  for (size_t i = 0; i < colours.size(); ++i) {
    const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(colours[i].first));
    ASSERT_TRUE(blob.ok()) << "colour " << i << ": " << blob.status().ToString();
    EXPECT_LT((blob->centroid_px - centres[i]).norm(), 0.15) << "colour " << i;
    // Only its own square: one square's area.
    EXPECT_NEAR(blob->area_px, 3600, 0.03 * 3600) << "colour " << i;
  }
  for (const std::string name : {"yellow", "magenta"}) {
    EXPECT_TRUE(DefaultRangeForColor(name).ok()) << name;
  }
  EXPECT_EQ(DefaultRangeForColor("cyan").status().code(), StatusCode::kInvalidInput);
}

TEST(ColorBlobTest, BinaryMomentsAreGridQuantized) {
  // The paper's plain mask moments on a hard-edged shape: right to the
  // pixel grid; the edge weighting changes nothing on hard edges.
  robot::CameraImage im = Gray(640, 480);
  const Eigen::Vector2d c(321.37, 205.81);
  FillRotatedRect(&im, c, 90, 30, 0, kRed, /*ss=*/1);
  ColorBlobOptions o = Opts(DefaultRedRange());
  o.subpixel_edges = false;
  const Result<ColorBlob> plain = FindLargestColorBlob(im, o);
  ASSERT_TRUE(plain.ok());
  // Pixel centres inside: u 277..366, v 191..220.
  EXPECT_NEAR(plain->centroid_px.x(), 321.5, 1e-9);
  EXPECT_NEAR(plain->centroid_px.y(), 205.5, 1e-9);
  EXPECT_NEAR(plain->area_px, 90 * 30, 12);  // the opening rounds the corners
  const Result<ColorBlob> weighted = FindLargestColorBlob(im, Opts(DefaultRedRange()));
  ASSERT_TRUE(weighted.ok());
  EXPECT_LT((weighted->centroid_px - plain->centroid_px).norm(), 1e-6);
}

TEST(ColorBlobTest, BlobTouchingTheImageBorder) {
  robot::CameraImage im = Gray(320, 240);
  FillRotatedRect(&im, {10, 120.3}, 40, 30, 0, kRed);  // covers u in [-10, 30]
  const Result<ColorBlob> blob = FindLargestColorBlob(im, Opts(DefaultRedRange()));
  ASSERT_TRUE(blob.ok());
  EXPECT_EQ(blob->bbox_px[0], 0);
  // Visible part u in [-0.5, 30]: the border column counts whole.
  EXPECT_NEAR(blob->centroid_px.x(), 14.75, 0.1);
  EXPECT_NEAR(blob->centroid_px.y(), 120.3, 0.1);
  EXPECT_NEAR(blob->area_px, 30.5 * 30, 0.03 * 30.5 * 30);
}

TEST(OrientationEstimatorTest, MomentsEstimatorUsesTheRedBlob) {
  MomentsOrientationEstimator est;
  EXPECT_EQ(est.name(), "moments");
  robot::CameraImage im = Gray(640, 480);
  FillRotatedRect(&im, {300, 250}, 100, 35, 123 * kDeg, kRed);
  FillRotatedRect(&im, {100, 100}, 100, 35, 10 * kDeg, kGreen);  // ignored
  AddNoise(&im, 6, 2);
  OrientationEstimator& iface = est;
  const Result<double> angle = iface.EstimateAngle(im);
  ASSERT_TRUE(angle.ok());
  EXPECT_LT(PeriodicAngleDistance(*angle, 123 * kDeg, M_PI), 0.5 * kDeg);
  EXPECT_EQ(iface.EstimateAngle(Gray(64, 48)).status().code(), StatusCode::kNotFound);
  ColorBlobOptions bad;
  bad.range.s_min = 300;
  EXPECT_THROW(MomentsOrientationEstimator{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace autograsp::perception
