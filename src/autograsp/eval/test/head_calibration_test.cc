// The mug scenes' stereo head calibrated from rendered chessboards, against
// the renderer's cameras; the rig file the mug evals read.
#include "autograsp/eval/head_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/sim/scene_renderer.h"

namespace ag = autograsp;
namespace ev = autograsp::eval;
namespace pc = autograsp::perception;

namespace {

const std::string kRoot = AUTOGRASP_SOURCE_DIR;
const std::string kRigFile = "data/calibration/stereo_mug_head.yml";

// The renderer's ideal cameras of mug_clutter.xml: 640 x 480, fovy 47.6 deg,
// principal point at the image centre, 6 cm baseline along x_L.
struct IdealHead {
  double f = 240 / std::tan(0.5 * 47.6 * M_PI / 180);
  double cx = 319.5, cy = 239.5;
  ag::Vec3 t_LR{0.06, 0, 0};
};

}  // namespace

TEST(HeadCalibration, RecoversTheRendererCameras) {
  ev::HeadCalibrationOptions o;
  o.seed = 3;
  auto r = ev::CalibrateStereoHead(o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const IdealHead ideal;
  const pc::StereoCalibration& c = r->calibration;
  EXPECT_GE(c.num_views, 20);
  EXPECT_LT(c.rms_px, 0.5);
  // Independent answer: the MJCF camera's fovy and the scene's 6 cm baseline.
  for (const pc::CameraIntrinsics* K : {&c.cam1, &c.cam2}) {
    EXPECT_NEAR(K->K(0, 0), ideal.f, 2.0);
    EXPECT_NEAR(K->K(1, 1), ideal.f, 2.0);
    EXPECT_NEAR(K->K(0, 2), ideal.cx, 2.0);
    EXPECT_NEAR(K->K(1, 2), ideal.cy, 2.0);
    EXPECT_EQ(K->dist.norm(), 0.0) << "pinhole: distortion held at zero";
  }
  EXPECT_LT((pc::Camera2InCamera1(c).translation() - ideal.t_LR).norm(), 0.5e-3);
  EXPECT_LT(r->translation_error_mm, 0.5);
  EXPECT_LT(r->rotation_error_deg, 0.1);
  EXPECT_LT(r->focal_error_px, 2.0);
}

TEST(HeadCalibration, TheEvalsRigFileMatchesTheRenderer) {
  auto rig = ev::LoadHeadRig(kRoot, kRigFile);
  ASSERT_TRUE(rig.ok()) << rig.status().ToString();
  const IdealHead ideal;
  EXPECT_NEAR(rig->left.K(0, 0), ideal.f, 2.0);
  EXPECT_NEAR(rig->right.K(1, 1), ideal.f, 2.0);
  EXPECT_NEAR(rig->left.K(0, 2), ideal.cx, 2.0);
  EXPECT_LT((rig->X_LR.translation() - ideal.t_LR).norm(), 0.5e-3);
  EXPECT_EQ(rig->left.width, 640);
}

TEST(HeadCalibration, BadInputIsRefused) {
  ev::HeadCalibrationOptions o;
  o.num_views = 3;
  EXPECT_EQ(ev::CalibrateStereoHead(o).status().code(), ag::StatusCode::kInvalidInput);
  o = {};
  o.head_body = "mug";  // has a free joint: no fixed mount
  EXPECT_EQ(ev::CalibrateStereoHead(o).status().code(), ag::StatusCode::kInvalidInput);
  auto missing = ev::LoadHeadRig(kRoot, "data/calibration/no_such_file.yml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no_such_file.yml"), std::string::npos);
  // A calibration with distortion is not a pinhole rig.
  pc::StereoCalibration distorted;
  distorted.camera1 = "left";
  distorted.cam1.width = distorted.cam2.width = 640;
  distorted.cam1.height = distorted.cam2.height = 480;
  distorted.cam1.dist[0] = 0.01;
  auto rig = pc::StereoRigFromCalibration(distorted);
  ASSERT_FALSE(rig.ok());
  EXPECT_NE(rig.status().message().find("'left'"), std::string::npos) << rig.status().message();
}
