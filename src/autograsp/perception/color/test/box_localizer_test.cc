#include "autograsp/perception/color/box_localizer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "autograsp/perception/camera/test/stereo_rig.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/perception/color/stereo_box_locator.h"
#include "autograsp/perception/stereo/stereo.h"

namespace autograsp::perception {
namespace {

using testing::StereoRig;

/// Renders a red box (anti-aliased by 4x supersampling) on grey into `cam`.
robot::CameraImage RenderBox(const Eigen::Matrix3d& K, const Pose& X_CO, const Vec3& size) {
  const int s = 4, w = 640, h = 480;
  cv::Mat big(h * s, w * s, CV_8UC3, cv::Scalar(120, 120, 120));
  std::vector<cv::Point> pts;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                 (i & 4 ? 0.5 : -0.5) * size.z());
    const Vec3 p = X_CO * c;
    const double u = K(0, 0) * p.x() / p.z() + K(0, 2), v = K(1, 1) * p.y() / p.z() + K(1, 2);
    // Pixel centres at integers: supersampled coordinate (u + 0.5) * s - 0.5.
    pts.emplace_back(static_cast<int>(std::lround(((u + 0.5) * s - 0.5) * 16)),
                     static_cast<int>(std::lround(((v + 0.5) * s - 0.5) * 16)));
  }
  std::vector<cv::Point> hull;
  cv::convexHull(pts, hull);
  cv::fillConvexPoly(big, hull, cv::Scalar(230, 20, 20), cv::LINE_8, 4);
  cv::Mat small;
  cv::resize(big, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  robot::CameraImage img;
  img.camera = "synthetic";
  img.width = w;
  img.height = h;
  img.rgb.assign(small.data, small.data + small.total() * 3);
  return img;
}

BlobObservation Observe(const ColorBlob& b) { return ObserveBlob(b); }

TEST(BoxLocalizerTest, PolygonMomentsOfARectangle) {
  // A 4 x 2 rectangle centred at (3, 5): mu20/A = 16/12, mu02/A = 4/12, mu11 = 0.
  const BlobObservation o = PolygonObservation({{1, 4}, {5, 4}, {5, 6}, {1, 6}});
  EXPECT_NEAR(o.centroid_px.x(), 3, 1e-12);
  EXPECT_NEAR(o.centroid_px.y(), 5, 1e-12);
  EXPECT_NEAR(o.normalized_moments_px2[0], 16.0 / 12, 1e-12);
  EXPECT_NEAR(o.normalized_moments_px2[1], 0, 1e-12);
  EXPECT_NEAR(o.normalized_moments_px2[2], 4.0 / 12, 1e-12);
}

TEST(BoxLocalizerTest, RecoversTheCentreThatTriangulatedCentroidsMiss) {
  const StereoRig rig;
  StereoCalibration cal = rig.TrueCalibration();
  // A table 0.9 m in front of camera 1, seen at about 50 degrees; T z up (towards the cameras).
  const Mat3 R_C1T = RotX(-(90 + 50) * M_PI / 180);
  cal.X_C1T = MakePose(R_C1T, Vec3(0.15, 0.15, 0.9));
  cal.has_table = true;
  ASSERT_TRUE(ComputeRectification(&cal).ok());
  const Vec3 size(0.05, 0.05, 0.14);  // the tall obstacle
  const double yaw = 0.4;
  const Vec3 p_C1 = cal.X_C1T * Vec3(0.05, 0.02, size.z() / 2);
  const Pose X_C1O = MakePose(R_C1T * RotZ(yaw), p_C1);
  const robot::CameraImage img1 = RenderBox(rig.K1, X_C1O, size);
  const robot::CameraImage img2 = RenderBox(rig.K2, rig.X_C2C1() * X_C1O, size);
  ColorBlobOptions red;
  auto b1 = FindLargestColorBlob(img1, red);
  auto b2 = FindLargestColorBlob(img2, red);
  ASSERT_TRUE(b1.ok() && b2.ok());
  TriangulationOptions tri;
  tri.max_epipolar_error_px = 1e9;  // the two centroids are not one point: that is the point
  auto guess = TriangulateRectified(cal, b1->centroid_px, b2->centroid_px, tri);
  ASSERT_TRUE(guess.ok()) << guess.status().ToString();
  const double naive_mm = (*guess - p_C1).norm() * 1e3;
  auto fit = RefineBoxCentre(cal, size, *guess, Observe(*b1), Observe(*b2));
  ASSERT_TRUE(fit.ok()) << fit.status().ToString();
  const double fit_mm = (fit->p_C1 - p_C1).norm() * 1e3;
  EXPECT_GT(naive_mm, 3.0) << "the triangulated centroid should be biased";
  EXPECT_LT(fit_mm, 0.5) << "naive " << naive_mm << " mm";
  EXPECT_LT(fit->rms_px, 0.2);

  // Camera 2 dropped (as for a partly hidden blob): one camera and the table
  // plane still locate the box; without the plane the options are rejected.
  BoxLocalizerOptions one;
  one.camera2_weight = 0;
  EXPECT_EQ(RefineBoxCentre(cal, size, *guess, Observe(*b1), Observe(*b2), one).status().code(),
            StatusCode::kInvalidInput);
  one.support_plane_weight_px_per_m = 2000;
  BlobObservation garbage = Observe(*b2);
  garbage.centroid_px += Eigen::Vector2d(25, -10);  // what a hidden blob would report
  auto mono = RefineBoxCentre(cal, size, *guess, Observe(*b1), garbage, one);
  ASSERT_TRUE(mono.ok()) << mono.status().ToString();
  EXPECT_LT((mono->p_C1 - p_C1).norm() * 1e3, 1.0);
}

TEST(BoxLocalizerTest, BlobsTouch) {
  ColorBlob a, b;
  for (int y = 0; y <= 10; ++y) {
    a.contour_px.emplace_back(10, y);
    b.contour_px.emplace_back(12, y);
  }
  a.bbox_px << 0, 0, 11, 11;
  b.bbox_px << 12, 0, 11, 11;
  EXPECT_TRUE(BlobsTouch(a, b, 2.0));
  EXPECT_FALSE(BlobsTouch(a, b, 1.5));
  for (auto& c : b.contour_px) c.x() += 20;
  b.bbox_px[0] += 20;
  EXPECT_FALSE(BlobsTouch(a, b, 2.0));
}

TEST(BoxLocalizerTest, RejectsBadInput) {
  const StereoRig rig;
  StereoCalibration cal = rig.TrueCalibration();
  BlobObservation o;
  auto r = RefineBoxCentre(cal, Vec3(0.1, 0.1, 0.1), Vec3(0, 0, 1), o, o);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);  // no table frame
  cal.has_table = true;
  r = RefineBoxCentre(cal, Vec3(0.1, -1, 0.1), Vec3(0, 0, 1), o, o);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  r = RefineBoxCentre(cal, Vec3(0.1, 0.1, 0.1), Vec3(0, NAN, 1), o, o);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace autograsp::perception
