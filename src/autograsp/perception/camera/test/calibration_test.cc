#include "autograsp/perception/camera/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/test/stereo_rig.h"
#include "autograsp/perception/stereo/stereo.h"

namespace autograsp::perception {
namespace {

using testing::Project;
using testing::RenderBoard;
using testing::StereoRig;

constexpr double kDeg = M_PI / 180;

/// One calibration of the synthetic rig from 15 rendered view pairs, shared
/// by the tests of this suite (it is the slow part).
class StereoCalibrationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rig_ = new StereoRig;
    poses_ = new std::vector<Pose>(rig_->BoardPoses(15, 42));
    views1_ = new std::vector<robot::CameraImage>;
    views2_ = new std::vector<robot::CameraImage>;
    for (const Pose& X_C1P : *poses_) {
      views1_->push_back(
          RenderBoard(rig_->K1, rig_->width, rig_->height, X_C1P, rig_->spec, "cam1"));
      views2_->push_back(RenderBoard(rig_->K2, rig_->width, rig_->height, rig_->X_C2C1() * X_C1P,
                                     rig_->spec, "cam2"));
    }
    Result<StereoCalibration> c = CalibrateStereo(*views1_, *views2_, rig_->spec);
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    calib_ = new StereoCalibration(std::move(c).value());
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete poses_;
    delete views1_;
    delete views2_;
    delete calib_;
  }
  static StereoRig* rig_;
  static std::vector<Pose>* poses_;
  static std::vector<robot::CameraImage>* views1_;
  static std::vector<robot::CameraImage>* views2_;
  static StereoCalibration* calib_;
};
StereoRig* StereoCalibrationTest::rig_ = nullptr;
std::vector<Pose>* StereoCalibrationTest::poses_ = nullptr;
std::vector<robot::CameraImage>* StereoCalibrationTest::views1_ = nullptr;
std::vector<robot::CameraImage>* StereoCalibrationTest::views2_ = nullptr;
StereoCalibration* StereoCalibrationTest::calib_ = nullptr;

TEST_F(StereoCalibrationTest, RecoversTheKnownRig) {
  ASSERT_NE(calib_, nullptr);
  const StereoCalibration& c = *calib_;
  EXPECT_EQ(c.num_views, 15);
  EXPECT_TRUE(c.skipped_views.empty());
  EXPECT_TRUE(c.reordered_views.empty());
  EXPECT_EQ(c.camera1, "cam1");
  EXPECT_EQ(c.camera2, "cam2");
  EXPECT_NEAR(c.cam1.K(0, 0), rig_->K1(0, 0), 0.005 * rig_->K1(0, 0));
  EXPECT_NEAR(c.cam2.K(0, 0), rig_->K2(0, 0), 0.005 * rig_->K2(0, 0));
  EXPECT_DOUBLE_EQ(c.cam1.K(0, 0), c.cam1.K(1, 1));  // fixed aspect ratio
  EXPECT_NEAR(c.cam1.K(0, 2), rig_->K1(0, 2), 3.0);
  EXPECT_NEAR(c.cam1.K(1, 2), rig_->K1(1, 2), 3.0);
  EXPECT_EQ(c.cam1.dist(2), 0);  // zero tangential
  EXPECT_EQ(c.cam1.dist(4), 0);  // k3 fixed
  const Pose X_C2C1 = rig_->X_C2C1();
  EXPECT_NEAR(c.t_21_m.norm(), X_C2C1.translation().norm(), 1e-3);
  EXPECT_LT((c.t_21_m - X_C2C1.translation()).norm(), 2e-3);
  EXPECT_LT(RotationAngle(c.R_21, X_C2C1.linear()), 0.1 * kDeg);
  EXPECT_LT(c.rms_px, 0.3);
  EXPECT_LT(c.rms1_px, 0.3);
  EXPECT_LT(c.rms2_px, 0.3);
  // The rectified pair: both rectified cameras share f and v0; eq. 5 layout of Q.
  EXPECT_DOUBLE_EQ(c.P1(0, 0), c.P2(0, 0));
  EXPECT_DOUBLE_EQ(c.P1(1, 2), c.P2(1, 2));
  EXPECT_NEAR(c.Q(2, 3), c.P1(0, 0), 1e-9);
  EXPECT_NEAR(c.Q(0, 3), -c.P1(0, 2), 1e-9);
  EXPECT_NEAR(c.Q(3, 2), -c.P2(0, 0) / c.P2(0, 3), 1e-9);
  std::printf(
      "calibration: fx1 %.3f (true %.1f) fx2 %.3f (true %.1f) c1 (%.2f %.2f) c2 (%.2f %.2f) k1 "
      "%.4f %.4f |t| %.5f m, t err %.2f mm, R err %.3f deg, rms %.3f px\n",
      c.cam1.K(0, 0), rig_->K1(0, 0), c.cam2.K(0, 0), rig_->K2(0, 0), c.cam1.K(0, 2),
      c.cam1.K(1, 2), c.cam2.K(0, 2), c.cam2.K(1, 2), c.cam1.dist(0), c.cam2.dist(0),
      c.t_21_m.norm(), 1e3 * (c.t_21_m - X_C2C1.translation()).norm(),
      RotationAngle(c.R_21, X_C2C1.linear()) / kDeg, c.rms_px);
}

TEST_F(StereoCalibrationTest, TriangulatesWithTheRecoveredCalibration) {
  ASSERT_NE(calib_, nullptr);
  const Pose X_C2C1 = rig_->X_C2C1();
  double worst = 0;
  for (const Vec3& p_C1 :
       {Vec3(0.1, 0.05, 0.8), Vec3(0.2, -0.1, 1.0), Vec3(0.0, 0.1, 1.1), Vec3(0.25, 0.0, 0.9)}) {
    const Result<Eigen::Vector3d> p =
        TriangulateRectified(*calib_, Project(rig_->K1, p_C1), Project(rig_->K2, X_C2C1 * p_C1));
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    worst = std::max(worst, (*p - p_C1).norm());
  }
  // Calibration error (fx, baseline) scales depth: a few mm at 1 m.
  EXPECT_LT(worst, 2e-3);
  std::printf("triangulation with calibrated rig: worst error %.3f mm\n", worst * 1e3);
}

TEST_F(StereoCalibrationTest, SkipsViewsWithoutTheBoardAndNeedsMinViews) {
  std::vector<robot::CameraImage> v1(views1_->begin(), views1_->begin() + 9);
  std::vector<robot::CameraImage> v2(views2_->begin(), views2_->begin() + 9);
  v2[1] = testing::Gray(rig_->width, rig_->height, 128, "cam2");
  v1[6] = testing::Gray(rig_->width, rig_->height, 128, "cam1");
  StereoCalibrationOptions o;
  o.min_views = 7;
  const Result<StereoCalibration> c = CalibrateStereo(v1, v2, rig_->spec, o);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->num_views, 7);
  EXPECT_EQ(c->skipped_views, (std::vector<int>{1, 6}));
  o.min_views = 8;
  const Result<StereoCalibration> too_few = CalibrateStereo(v1, v2, rig_->spec, o);
  EXPECT_EQ(too_few.status().code(), StatusCode::kNotFound);
  EXPECT_NE(too_few.status().message().find("only 7 of 9"), std::string::npos)
      << too_few.status().message();
}

TEST(StereoCalibrationOrderTest, CamerasThatDisagreeOnTheFirstCorner) {
  // Camera 2 rolled by 180 degrees about its axis: it sees every board upside
  // down, so its canonical first corner is the physically opposite one.
  StereoRig rig;
  rig.X_C1C2 = rig.X_C1C2 * MakePose(RotZ(M_PI), Vec3::Zero());
  std::vector<robot::CameraImage> v1, v2;
  for (const Pose& X_C1P : rig.BoardPoses(10, 5)) {
    v1.push_back(RenderBoard(rig.K1, rig.width, rig.height, X_C1P, rig.spec, "cam1"));
    v2.push_back(
        RenderBoard(rig.K2, rig.width, rig.height, rig.X_C2C1() * X_C1P, rig.spec, "cam2"));
  }
  const Result<StereoCalibration> c = CalibrateStereo(v1, v2, rig.spec);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->reordered_views.size(), 10u);
  EXPECT_LT(c->rms_px, 0.3);
  EXPECT_LT((c->t_21_m - rig.X_C2C1().translation()).norm(), 2e-3);
  EXPECT_LT(RotationAngle(c->R_21, rig.X_C2C1().linear()), 0.1 * kDeg);
}

TEST_F(StereoCalibrationTest, BadInputsAreInvalidInput) {
  std::vector<robot::CameraImage> v1(views1_->begin(), views1_->begin() + 3);
  std::vector<robot::CameraImage> v2(views2_->begin(), views2_->begin() + 2);
  EXPECT_EQ(CalibrateStereo(v1, v2, rig_->spec).status().code(), StatusCode::kInvalidInput);
  v2.push_back(testing::Gray(320, 240));
  const Result<StereoCalibration> size = CalibrateStereo(v1, v2, rig_->spec);
  EXPECT_EQ(size.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(size.status().message().find("320x240"), std::string::npos);
  StereoCalibrationOptions o;
  o.min_views = 2;
  EXPECT_EQ(o.Check().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ChessboardSpec({7, 7, 0.03}).Check().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ChessboardSpec({7, 5, -1}).Check().code(), StatusCode::kInvalidInput);
}

TEST_F(StereoCalibrationTest, CornersAreAccurateAndInCanonicalOrder) {
  const ChessboardSpec& spec = rig_->spec;
  const std::vector<Eigen::Vector3d> board = ChessboardObjectPoints(spec);
  ASSERT_EQ(board.size(), 54u);
  EXPECT_EQ(board[1], Eigen::Vector3d(spec.square_m, 0, 0));
  EXPECT_EQ(board[spec.cols], Eigen::Vector3d(0, spec.square_m, 0));
  for (int v = 0; v < 3; ++v) {
    const Result<std::vector<Eigen::Vector2d>> corners = FindChessboardCorners((*views1_)[v], spec);
    ASSERT_TRUE(corners.ok());
    double sq = 0;
    for (size_t i = 0; i < board.size(); ++i)
      sq += ((*corners)[i] - Project(rig_->K1, (*poses_)[v] * board[i])).squaredNorm();
    EXPECT_LT(std::sqrt(sq / board.size()), 0.1) << "view " << v;
  }
  // A board turned upside down in the image: the first corner reported is
  // still the top-left one (the physically last corner).
  const Pose X_C1P = (*poses_)[0] * MakePose(RotZ(M_PI), Vec3((spec.cols - 1) * spec.square_m,
                                                              (spec.rows - 1) * spec.square_m, 0));
  const robot::CameraImage flipped =
      RenderBoard(rig_->K1, rig_->width, rig_->height, X_C1P, spec, "cam1");
  const Result<std::vector<Eigen::Vector2d>> c0 = FindChessboardCorners((*views1_)[0], spec);
  const Result<std::vector<Eigen::Vector2d>> c1 = FindChessboardCorners(flipped, spec);
  ASSERT_TRUE(c0.ok());
  ASSERT_TRUE(c1.ok());
  for (size_t i = 0; i < board.size(); ++i) EXPECT_LT(((*c0)[i] - (*c1)[i]).norm(), 0.1);
}

TEST(ChessboardTest, CanonicalOrderUndoesReversalAndMirroring) {
  // A perspective grid, tilted a little.
  const int cols = 5, rows = 4;
  std::vector<cv::Point2f> grid;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      grid.emplace_back(100 + 30 * c + 3 * r + 0.2f * c * r, 80 + 28 * r - 2 * c);
  auto canon = [&](std::vector<cv::Point2f> p) {
    internal::CanonicalizeCornerOrder(cols, rows, &p);
    return p;
  };
  const std::vector<cv::Point2f> reference = canon(grid);
  EXPECT_EQ(reference, grid);  // already canonical
  std::vector<cv::Point2f> reversed(grid.rbegin(), grid.rend());
  std::vector<cv::Point2f> mirrored = grid;
  for (int r = 0; r < rows; ++r)
    std::reverse(mirrored.begin() + r * cols, mirrored.begin() + (r + 1) * cols);
  std::vector<cv::Point2f> flipped_rows;  // mirrored about the other axis
  for (int r = rows - 1; r >= 0; --r)
    flipped_rows.insert(flipped_rows.end(), grid.begin() + r * cols, grid.begin() + (r + 1) * cols);
  EXPECT_EQ(canon(reversed), reference);
  EXPECT_EQ(canon(mirrored), reference);
  EXPECT_EQ(canon(flipped_rows), reference);
}

TEST(ChessboardTest, NoBoardIsNotFound) {
  const robot::CameraImage im = testing::Gray(640, 480);
  EXPECT_EQ(FindChessboardCorners(im, {9, 6, 0.04}).status().code(), StatusCode::kNotFound);
  robot::CameraImage bad = im;
  bad.height = 0;
  EXPECT_EQ(FindChessboardCorners(bad, {9, 6, 0.04}).status().code(), StatusCode::kInvalidInput);
}

TEST(BoardPoseTest, PnpRecoversAKnownPose) {
  const StereoRig rig;
  CameraIntrinsics in{rig.K1, Eigen::Matrix<double, 5, 1>::Zero(), rig.width, rig.height};
  for (const Pose& X_CP : rig.BoardPoses(3, 7)) {
    const robot::CameraImage im = RenderBoard(rig.K1, rig.width, rig.height, X_CP, rig.spec);
    const Result<Pose> X = EstimateBoardPose(im, in, rig.spec);
    ASSERT_TRUE(X.ok()) << X.status().ToString();
    EXPECT_LT((X->translation() - X_CP.translation()).norm(), 1e-3);
    EXPECT_LT(RotationAngle(X->linear(), X_CP.linear()), 0.1 * kDeg);
  }
  CameraIntrinsics wrong = in;
  wrong.width = 800;
  const robot::CameraImage im =
      RenderBoard(rig.K1, rig.width, rig.height, rig.BoardPoses(1, 8)[0], rig.spec);
  EXPECT_EQ(EstimateBoardPose(im, wrong, rig.spec).status().code(), StatusCode::kInvalidInput);
}

TEST(BoardPoseTest, TableFrameHasZUpTowardsTheCamera) {
  const StereoRig rig;
  StereoCalibration calib = rig.TrueCalibration();
  ASSERT_TRUE(ComputeRectification(&calib).ok());
  // Camera 1 looks down at the table at 50 degrees, 0.9 m away; the board
  // lies flat with its rows along the image's u.
  // World z up; camera x = world x, optical axis pitched 50 deg below horizontal.
  const Mat3 R_C1W = RotX(-(90 + 50) * kDeg).transpose();
  const Vec3 p_C1_board_centre(0.0, 0.0, 0.9);
  const ChessboardSpec& s = rig.spec;
  const Vec3 centre_P((s.cols - 1) * s.square_m / 2, (s.rows - 1) * s.square_m / 2, 0);
  // Board frame: x along world x, y along world -y (so it looks upright from
  // the camera), z into the table (world -z).
  const Mat3 R_WP = RotX(M_PI);
  const Mat3 R_C1P = R_C1W * R_WP;
  const Pose X_C1P = MakePose(R_C1P, p_C1_board_centre - R_C1P * centre_P);
  ASSERT_TRUE(testing::BoardVisible(rig.K1, rig.width, rig.height, X_C1P, s));
  const robot::CameraImage im = RenderBoard(rig.K1, rig.width, rig.height, X_C1P, s, "cam1");

  EXPECT_THROW(TableFromCamera1(calib, Vec3::Zero()), std::invalid_argument);
  ASSERT_TRUE(AddTableFrame(&calib, im, s).ok());
  EXPECT_TRUE(calib.has_table);
  EXPECT_LT(calib.table_rms_px, 0.2);
  // The table frame is the board frame turned about x: z = world up.
  const Pose X_C1T_true = X_C1P * MakePose(RotX(M_PI), Vec3::Zero());
  EXPECT_LT((calib.X_C1T.translation() - X_C1T_true.translation()).norm(), 1e-3);
  EXPECT_LT(RotationAngle(calib.X_C1T.linear(), X_C1T_true.linear()), 0.1 * kDeg);
  const Vec3 up_C1 = R_C1W * Vec3::UnitZ();
  EXPECT_GT(calib.X_C1T.linear().col(2).dot(up_C1), 0.999);
  // A point 0.1 m above the board's first corner is at table z = +0.1.
  const Vec3 p_C1 = X_C1P.translation() + 0.1 * up_C1;
  const Vec3 p_T = TableFromCamera1(calib, p_C1);
  EXPECT_NEAR(p_T.z(), 0.1, 1e-3);
  EXPECT_NEAR(p_T.head<2>().norm(), 0, 1e-3);
}

}  // namespace
}  // namespace autograsp::perception
