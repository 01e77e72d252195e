// Training of the orientation CNN: periodic loss (eq. 6-7), data set parsing,
// and a short training run whose loss must fall.
#include "autograsp/learning/orientation_cnn_training.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "autograsp/perception/learned/orientation_cnn.h"
#include "autograsp/perception/learned/test/orientation_cnn_test_util.h"

namespace autograsp::learning {
namespace {

namespace fs = std::filesystem;
using perception::CnnOrientationEstimator;
using perception::OrientationCnnOutput;
using perception::OrientationInputFromContour;
using perception::SetCnnThreads;
using perception::testing::RectangleContour;
using perception::testing::TempDir;

TEST(PeriodicLoss, Eq6AndEq7AgainstHandComputedValues) {
  // Errors 2 (179 vs 1), 3 (10 vs 13) and 1 (365 = 5 mod 180 vs 4).
  Result<double> mse = PeriodicMseDeg2({179, 10, 365}, {1, 13, 4});
  ASSERT_TRUE(mse.ok()) << mse.status().ToString();
  EXPECT_NEAR(*mse, (4.0 + 9.0 + 1.0) / 3, 1e-9);
  Result<double> me = PeriodicMeanErrorDeg({179, 10, 365}, {1, 13, 4});
  ASSERT_TRUE(me.ok());
  EXPECT_NEAR(*me, (2.0 + 3.0 + 1.0) / 3, 1e-12);
  EXPECT_FALSE(PeriodicMseDeg2({1, 2}, {1}).ok());
  EXPECT_FALSE(PeriodicMeanErrorDeg({}, {}).ok());
}

/// A synthetic set of rectangles (random angle, size, aspect 2.5-3.5).
OrientationTrainingSet SyntheticSet(int n_train, int n_val, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 180), len(70, 110), aspect(2.5, 3.5),
      off(-10, 10);
  OrientationTrainingSet set;
  for (int i = 0; i < n_train + n_val; ++i) {
    OrientationTrainingSample s;
    s.angle_deg = angle(rng);
    const double l = len(rng);
    s.contour_px =
        RectangleContour(l, l / aspect(rng), s.angle_deg, 100 + off(rng), 100 + off(rng));
    (i < n_train ? set.train : set.val).push_back(std::move(s));
  }
  return set;
}

class TrainingTest : public ::testing::TestWithParam<OrientationCnnOutput> {};

TEST_P(TrainingTest, LossFallsAndWeightsLoad) {
  SetCnnThreads(1);
  const OrientationTrainingSet set = SyntheticSet(96, 16, 3);
  OrientationTrainingOptions o;
  o.architecture.output = GetParam();
  o.epochs = 8;
  o.batch_size = 16;
  o.seed = 5;
  const fs::path out = TempDir("train") / "w.pt";
  std::vector<OrientationEpochReport> seen;
  Result<OrientationTrainingResult> r = TrainOrientationCnn(
      set, o, out.string(), [&](const OrientationEpochReport& e) { seen.push_back(e); });
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(seen.size(), 8u);
  ASSERT_EQ(r->epochs.size(), 8u);
  // The loss on the (unaugmented) train split with the saved weights is well below the start.
  EXPECT_LT(r->final_train_loss, 0.7 * r->initial_train_loss)
      << "initial " << r->initial_train_loss << " final " << r->final_train_loss;
  EXPECT_GE(r->best_epoch, 1);
  Result<std::unique_ptr<CnnOrientationEstimator>> cnn =
      CnnOrientationEstimator::Load(out.string());
  ASSERT_TRUE(cnn.ok()) << cnn.status().ToString();
  EXPECT_EQ((*cnn)->architecture().output, GetParam());
  Result<std::vector<float>> in = OrientationInputFromContour(set.val[0].contour_px);
  ASSERT_TRUE(in.ok());
  Result<double> deg = (*cnn)->PredictDeg(*in);
  ASSERT_TRUE(deg.ok());
  EXPECT_GE(*deg, 0);
  EXPECT_LT(*deg, 180);
  EXPECT_FALSE((*cnn)->PredictDeg(std::vector<float>(10)).ok());
  // Same seed, same data: the same weights (one thread).
  const fs::path out2 = TempDir("train2") / "w.pt";
  Result<OrientationTrainingResult> r2 = TrainOrientationCnn(set, o, out2.string());
  ASSERT_TRUE(r2.ok());
  EXPECT_DOUBLE_EQ(r2->final_train_loss, r->final_train_loss);
}

INSTANTIATE_TEST_SUITE_P(BothHeads, TrainingTest,
                         ::testing::Values(OrientationCnnOutput::kAngleModulo180,
                                           OrientationCnnOutput::kDoubleAngleVector));

TEST(OrientationTrainingSet, MalformedCsvNamesFileLineAndField) {
  const fs::path dir = TempDir("csv");
  fs::create_directories(dir / "images");
  cv::Mat img(60, 80, CV_8UC3, cv::Scalar(120, 130, 140));
  cv::rectangle(img, cv::Rect(10, 20, 50, 16), cv::Scalar(0, 0, 255), cv::FILLED);  // BGR red
  ASSERT_TRUE(cv::imwrite((dir / "images" / "a.png").string(), img));
  const std::string header = "file,split,angle_deg\n";
  std::ofstream(dir / "labels.csv") << header << "images/a.png,train,0.0\n";
  Result<OrientationTrainingSet> ok = LoadOrientationTrainingSet(dir.string());
  ASSERT_TRUE(ok.ok()) << ok.status().ToString();
  EXPECT_EQ(ok->train.size(), 1u);
  EXPECT_FALSE(ok->train[0].contour_px.empty());

  std::ofstream(dir / "labels.csv") << header << "images/a.png,train,zero\n";
  Result<OrientationTrainingSet> bad_angle = LoadOrientationTrainingSet(dir.string());
  ASSERT_FALSE(bad_angle.ok());
  EXPECT_NE(bad_angle.status().message().find("labels.csv:2"), std::string::npos);
  EXPECT_NE(bad_angle.status().message().find("angle_deg"), std::string::npos);

  std::ofstream(dir / "labels.csv") << header << "images/a.png,holdout,10\n";
  Result<OrientationTrainingSet> bad_split = LoadOrientationTrainingSet(dir.string());
  ASSERT_FALSE(bad_split.ok());
  EXPECT_NE(bad_split.status().message().find("split"), std::string::npos);

  std::ofstream(dir / "labels.csv") << "file,angle_deg\nimages/a.png,10\n";
  Result<OrientationTrainingSet> no_col = LoadOrientationTrainingSet(dir.string());
  ASSERT_FALSE(no_col.ok());
  EXPECT_NE(no_col.status().message().find("'split'"), std::string::npos);

  std::ofstream(dir / "labels.csv") << header << "images/missing.png,train,10\n";
  Result<OrientationTrainingSet> no_img = LoadOrientationTrainingSet(dir.string());
  ASSERT_FALSE(no_img.ok());
  EXPECT_NE(no_img.status().message().find("missing.png"), std::string::npos);

  EXPECT_EQ(LoadOrientationTrainingSet((dir / "nowhere").string()).status().code(),
            StatusCode::kNotFound);
}

}  // namespace
}  // namespace autograsp::learning
