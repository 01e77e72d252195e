// The orientation CNN: periodic loss and error (eq. 6-7), preprocessing, weights files,
// data set parsing, and a short training run whose loss must fall.
#include "autograsp/perception/learned/orientation_cnn.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "autograsp/perception/learned/orientation_cnn_internal.h"
#include "autograsp/perception/learned/orientation_cnn_training.h"

namespace autograsp::perception {
namespace {

namespace fs = std::filesystem;

/// The outer contour of a filled w x h px rectangle rotated by angle_deg (image
/// convention) about (cx, cy), as FindLargestColorBlob would return it.
std::vector<Eigen::Vector2i> RectangleContour(double w, double h, double angle_deg, double cx = 100,
                                              double cy = 100) {
  cv::Mat mask = cv::Mat::zeros(200, 200, CV_8UC1);
  const cv::RotatedRect r(cv::Point2f(static_cast<float>(cx), static_cast<float>(cy)),
                          cv::Size2f(static_cast<float>(w), static_cast<float>(h)),
                          static_cast<float>(angle_deg));
  cv::Point2f p[4];
  r.points(p);
  std::vector<cv::Point> poly;
  for (const auto& q : p) poly.emplace_back(cvRound(q.x), cvRound(q.y));
  cv::fillConvexPoly(mask, poly, cv::Scalar(255));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Eigen::Vector2i> out;
  for (const auto& q : contours.at(0)) out.emplace_back(q.x, q.y);
  return out;
}

// A fresh directory of this process and test: ctest runs every test (and each
// parameter of TrainingTest) as its own process, in parallel, so shared
// paths would race (one process's remove_all under another's weights file).
fs::path TempDir(const std::string& name) {
  std::string test = "test";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    test = info->name();
    for (char& c : test) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
  }
  const fs::path d =
      fs::temp_directory_path() /
      ("autograsp_orientation_cnn_test_" + std::to_string(::getpid()) + "_" + test + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(PeriodicAngleError, HandComputedValues) {
  EXPECT_NEAR(PeriodicAngleErrorDeg(179, 1), 2, 1e-12);  // across the wrap
  EXPECT_NEAR(PeriodicAngleErrorDeg(1, 179), 2, 1e-12);
  EXPECT_NEAR(PeriodicAngleErrorDeg(0, 90), 90, 1e-12);  // the largest possible
  EXPECT_NEAR(PeriodicAngleErrorDeg(361, 0), 1, 1e-12);  // raw outputs outside [0, 180)
  EXPECT_NEAR(PeriodicAngleErrorDeg(-1, 1), 2, 1e-12);
  EXPECT_NEAR(PeriodicAngleErrorDeg(30, 40), 10, 1e-12);
}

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
}  // namespace autograsp::perception
