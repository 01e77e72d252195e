// The orientation CNN's inference side: periodic error (eq. 7), preprocessing
// and weights files.
#include "autograsp/perception/learned/orientation_cnn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "autograsp/perception/learned/orientation_cnn_internal.h"
#include "autograsp/perception/learned/test/orientation_cnn_test_util.h"

namespace autograsp::perception {
namespace {

namespace fs = std::filesystem;
using testing::RectangleContour;
using testing::TempDir;

TEST(PeriodicAngleError, HandComputedValues) {
  EXPECT_NEAR(PeriodicAngleErrorDeg(179, 1), 2, 1e-12);  // across the wrap
  EXPECT_NEAR(PeriodicAngleErrorDeg(1, 179), 2, 1e-12);
  EXPECT_NEAR(PeriodicAngleErrorDeg(0, 90), 90, 1e-12);  // the largest possible
  EXPECT_NEAR(PeriodicAngleErrorDeg(361, 0), 1, 1e-12);  // raw outputs outside [0, 180)
  EXPECT_NEAR(PeriodicAngleErrorDeg(-1, 1), 2, 1e-12);
  EXPECT_NEAR(PeriodicAngleErrorDeg(30, 40), 10, 1e-12);
}

TEST(OrientationInput, SquareCropMeanZeroAndRotation) {
  Result<std::vector<float>> flat = OrientationInputFromContour(RectangleContour(120, 40, 0));
  ASSERT_TRUE(flat.ok()) << flat.status().ToString();
  ASSERT_EQ(flat->size(), static_cast<size_t>(kOrientationInputPx * kOrientationInputPx));
  double sum = 0;
  for (float v : *flat) sum += v;
  EXPECT_NEAR(sum / flat->size(), 0, 1e-5);
  // The long side fills the square's width: the middle row is object end to end,
  // the top row is background.
  const int mid = kOrientationInputPx / 2;
  const float lo = (*flat)[0], hi = (*flat)[mid * kOrientationInputPx + mid];
  EXPECT_GT(hi - lo, 0.9f);
  EXPECT_NEAR((*flat)[mid * kOrientationInputPx + 0], hi, 0.1f);
  EXPECT_NEAR((*flat)[mid * kOrientationInputPx + kOrientationInputPx - 1], hi, 0.1f);
  // Rotating a horizontal rectangle by +90 deg gives (nearly) a vertical one: the transpose.
  Result<std::vector<float>> rotated =
      OrientationInputFromContour(RectangleContour(120, 40, 0), M_PI / 2);
  ASSERT_TRUE(rotated.ok());
  double diff = 0;
  for (int r = 0; r < kOrientationInputPx; ++r)
    for (int c = 0; c < kOrientationInputPx; ++c)
      diff +=
          std::abs((*rotated)[r * kOrientationInputPx + c] - (*flat)[c * kOrientationInputPx + r]);
  EXPECT_LT(diff / flat->size(), 0.03);
  EXPECT_FALSE(OrientationInputFromContour({{0, 0}, {1, 1}}).ok());
}

TEST(OrientationCnnWeights, InferencePathMatchesTheTrainingPath) {
  // The committed weights; inference (InferenceMode: direct oneDNN convolutions)
  // must give the angles of the training code's forward (grad mode off).
  const std::string path = std::string(AUTOGRASP_SOURCE_DIR) + "/data/orientation_cnn.pt";
  Result<std::unique_ptr<CnnOrientationEstimator>> cnn = CnnOrientationEstimator::Load(path);
  ASSERT_TRUE(cnn.ok()) << cnn.status().ToString();
  Result<internal::OrientationNet> loaded = internal::LoadOrientationNet(path);
  ASSERT_TRUE(loaded.ok());
  internal::OrientationNet net = std::move(loaded).value();
  for (double angle : {3.0, 47.0, 91.0, 150.0}) {
    Result<std::vector<float>> in = OrientationInputFromContour(RectangleContour(120, 40, angle));
    ASSERT_TRUE(in.ok());
    Result<double> fast = (*cnn)->PredictDeg(*in);
    ASSERT_TRUE(fast.ok());
    torch::NoGradGuard no_grad;
    const torch::Tensor raw = net->forward(internal::InputBatch({&*in}));
    const double slow = internal::DecodeAngleDeg(raw, net->arch.output)[0].item<double>();
    EXPECT_LT(PeriodicAngleErrorDeg(*fast, slow), 1e-3) << angle;
    EXPECT_LT(PeriodicAngleErrorDeg(*fast, angle), 2.0) << angle;  // and it is about right
  }
}

TEST(OrientationCnnWeights, MissingAndCorruptFilesAreClearErrors) {
  const fs::path dir = TempDir("weights");
  Result<std::unique_ptr<CnnOrientationEstimator>> missing =
      CnnOrientationEstimator::Load((dir / "none.pt").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("none.pt"), std::string::npos);
  const fs::path bad = dir / "bad.pt";
  std::ofstream(bad) << "this is not a torch archive";
  Result<std::unique_ptr<CnnOrientationEstimator>> corrupt =
      CnnOrientationEstimator::Load(bad.string());
  ASSERT_FALSE(corrupt.ok());
  EXPECT_EQ(corrupt.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(corrupt.status().message().find("bad.pt"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::perception
