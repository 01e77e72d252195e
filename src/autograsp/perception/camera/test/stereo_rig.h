#pragma once
/// Test-only synthetic stereo rig: two ideal pinhole cameras 0.3 m apart
/// (camera 2 to the right of camera 1, toed in), and seeded chessboard poses
/// that both cameras see whole.
#include <random>
#include <vector>

#include "autograsp/perception/camera/test/synthetic_images.h"

namespace autograsp::perception::testing {

struct StereoRig {
  int width = 640, height = 480;
  Eigen::Matrix3d K1 = MakeK(600, 319.5, 239.5);
  Eigen::Matrix3d K2 = MakeK(610, 322.0, 236.0);
  /// Camera 2 in camera 1: 0.3 m along +x, turned 7 deg towards camera 1's axis.
  Pose X_C1C2 = MakePose(RotY(-7 * M_PI / 180) * RotX(1 * M_PI / 180), Vec3(0.3, 0.01, -0.005));
  ChessboardSpec spec{9, 6, 0.04};

  Pose X_C2C1() const { return X_C1C2.inverse(); }

  /// `n` board poses X_C1P, roughly upright and facing the cameras, in front
  /// of both, each seen whole by both cameras.
  std::vector<Pose> BoardPoses(int n, uint32_t seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> tilt(-0.7, 0.7), roll(-0.2, 0.2), depth(0.6, 1.1),
        lateral(-0.12, 0.12);
    std::vector<Pose> out;
    const Vec3 centre_P((spec.cols - 1) * spec.square_m / 2, (spec.rows - 1) * spec.square_m / 2,
                        0);
    while (static_cast<int>(out.size()) < n) {
      const Mat3 R = RotX(tilt(rng)) * RotY(tilt(rng)) * RotZ(roll(rng));
      const Vec3 centre_C1(0.15 + lateral(rng), lateral(rng), depth(rng));
      const Pose X_C1P = MakePose(R, centre_C1 - R * centre_P);
      if (BoardVisible(K1, width, height, X_C1P, spec) &&
          BoardVisible(K2, width, height, X_C2C1() * X_C1P, spec))
        out.push_back(X_C1P);
    }
    return out;
  }

  /// Ground-truth calibration (no distortion) with rectification filled in.
  StereoCalibration TrueCalibration() const {
    StereoCalibration c;
    c.camera1 = "cam1";
    c.camera2 = "cam2";
    c.cam1 = {K1, Eigen::Matrix<double, 5, 1>::Zero(), width, height};
    c.cam2 = {K2, Eigen::Matrix<double, 5, 1>::Zero(), width, height};
    const Pose X_C2C1 = this->X_C2C1();
    c.R_21 = X_C2C1.linear();
    c.t_21_m = X_C2C1.translation();
    return c;
  }
};

}  // namespace autograsp::perception::testing
