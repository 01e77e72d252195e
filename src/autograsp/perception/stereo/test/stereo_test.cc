#include "autograsp/perception/stereo/stereo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/test/stereo_rig.h"

namespace autograsp::perception {
namespace {

using testing::Project;
using testing::StereoRig;

/// Projects p_C through K and distortion (OpenCV model), px.
Eigen::Vector2d ProjectDistorted(const CameraIntrinsics& in, const Vec3& p_C) {
  std::vector<cv::Point3d> obj{{p_C.x(), p_C.y(), p_C.z()}};
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), internal::KToCv(in),
                    internal::DistToCv(in), img);
  return {img[0].x, img[0].y};
}

std::vector<Vec3> TestPoints() {
  std::vector<Vec3> out;
  for (double x : {-0.1, 0.15, 0.35})
    for (double y : {-0.15, 0.0, 0.12})
      for (double z : {0.6, 1.0, 1.5}) out.emplace_back(x, y, z);
  return out;
}

TEST(StereoTest, TriangulatesProjectedPointsExactly) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  const Pose X_C2C1 = rig.X_C2C1();
  for (const Vec3& p_C1 : TestPoints()) {
    const Result<Eigen::Vector3d> p =
        TriangulateRectified(calib, Project(rig.K1, p_C1), Project(rig.K2, X_C2C1 * p_C1));
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_LT((*p - p_C1).norm(), 1e-3) << p_C1.transpose() << " -> " << p->transpose();
    EXPECT_LT((*p - p_C1).norm(), 1e-6);  // exact up to round-off
  }
}

TEST(StereoTest, RectifiedPointsShareARow) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  const Vec3 p_C1(0.1, -0.05, 0.9);
  const Eigen::Vector2d r1 = RectifyPixel(calib, 1, Project(rig.K1, p_C1));
  const Eigen::Vector2d r2 = RectifyPixel(calib, 2, Project(rig.K2, rig.X_C2C1() * p_C1));
  EXPECT_NEAR(r1.y(), r2.y(), 1e-6);
  // Eq. 5 by hand: z = f * B / d with B = |t_21|.
  EXPECT_NEAR(calib.P1(0, 0) * calib.t_21_m.norm() / (r1.x() - r2.x()), (calib.R1 * p_C1).z(),
              1e-6);
  EXPECT_THROW(RectifyPixel(calib, 3, r1), std::invalid_argument);
}

TEST(StereoTest, UndistortsBeforeTriangulating) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  calib.cam1.dist << -0.12, 0.06, 0.0005, -0.0003, 0;
  calib.cam2.dist << 0.08, -0.03, 0, 0, 0;
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  const Pose X_C2C1 = rig.X_C2C1();
  for (const Vec3& p_C1 : TestPoints()) {
    const Result<Eigen::Vector3d> p = TriangulateRectified(
        calib, ProjectDistorted(calib.cam1, p_C1), ProjectDistorted(calib.cam2, X_C2C1 * p_C1));
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_LT((*p - p_C1).norm(), 1e-3) << p_C1.transpose() << " -> " << p->transpose();
  }
}

TEST(StereoTest, VerticalPairUsesVerticalDisparity) {
  StereoRig rig;
  rig.X_C1C2 = MakePose(RotX(6 * M_PI / 180), Vec3(0.01, 0.3, 0));  // camera 2 below camera 1
  StereoCalibration calib = rig.TrueCalibration();
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  ASSERT_GT(std::abs(calib.P2(1, 3)), std::abs(calib.P2(0, 3)));
  const Pose X_C2C1 = rig.X_C2C1();
  for (const Vec3& p_C1 : {Vec3(0.0, 0.15, 1.0), Vec3(0.1, 0.2, 0.8)}) {
    const Result<Eigen::Vector3d> p =
        TriangulateRectified(calib, Project(rig.K1, p_C1), Project(rig.K2, X_C2C1 * p_C1));
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_LT((*p - p_C1).norm(), 1e-6);
  }
}

TEST(StereoTest, RejectsInconsistentMatches) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  const Vec3 p_C1(0.1, 0.0, 1.0);
  const Eigen::Vector2d px1 = Project(rig.K1, p_C1);
  const Eigen::Vector2d px2 = Project(rig.K2, rig.X_C2C1() * p_C1);
  // Off the epipolar line: a different object.
  const Result<Eigen::Vector3d> off =
      TriangulateRectified(calib, px1, px2 + Eigen::Vector2d(0, 12));
  EXPECT_EQ(off.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(off.status().message().find("epipolar"), std::string::npos);
  // A looser tolerance accepts it.
  TriangulationOptions loose;
  loose.max_epipolar_error_px = 20;
  EXPECT_TRUE(TriangulateRectified(calib, px1, px2 + Eigen::Vector2d(0, 12), loose).ok());
  // A point at infinity: zero rectified disparity.
  const Vec3 far_C1 = p_C1.normalized() * 1e6;
  const Result<Eigen::Vector3d> inf =
      TriangulateRectified(calib, Project(rig.K1, far_C1), Project(rig.K2, rig.X_C2C1() * far_C1));
  EXPECT_EQ(inf.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(inf.status().message().find("disparity"), std::string::npos);
  // Pixels of a point behind both cameras (projective geometry still pairs
  // them): negative disparity.
  const Vec3 back_C1(0.1, 0.05, -1.0);
  const Result<Eigen::Vector3d> behind = TriangulateRectified(
      calib, Project(rig.K1, back_C1), Project(rig.K2, rig.X_C2C1() * back_C1));
  EXPECT_EQ(behind.status().code(), StatusCode::kNoSolution);
  EXPECT_NE(behind.status().message().find("behind"), std::string::npos);
  // Non-finite input.
  EXPECT_EQ(TriangulateRectified(calib, Eigen::Vector2d(NAN, 1), px2).status().code(),
            StatusCode::kInvalidInput);
  TriangulationOptions bad;
  bad.min_depth_m = -1;
  EXPECT_EQ(TriangulateRectified(calib, px1, px2, bad).status().code(), StatusCode::kInvalidInput);
}

TEST(StereoTest, RectificationNeedsMatchingSizes) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  calib.cam2.width = 800;
  EXPECT_EQ(ComputeRectification(&calib).code(), StatusCode::kInvalidInput);
  calib = rig.TrueCalibration();
  calib.t_21_m.setZero();
  EXPECT_EQ(ComputeRectification(&calib).code(), StatusCode::kInvalidInput);
}

TEST(StereoTest, Camera2InCamera1InvertsTheExtrinsics) {
  const StereoRig rig;
  const StereoCalibration calib = rig.TrueCalibration();
  const Pose X = Camera2InCamera1(calib);
  EXPECT_LT((X.matrix() - rig.X_C1C2.matrix()).norm(), 1e-12);
}

}  // namespace
}  // namespace autograsp::perception
