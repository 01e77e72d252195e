// The orientation data set: rendered samples are seeded, labelled consistently with the
// image, written in the documented layout, and read back by the trainer's loader.
#include "autograsp/sim/scenarios/orientation_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "autograsp/learning/orientation_cnn_training.h"
#include "autograsp/perception/color/orientation_estimator.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::sim::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(OrientationDataset, SeededAndLabelMatchesTheImage) {
  OrientationSceneOptions o;
  o.max_noise_sigma = 0;
  Result<std::unique_ptr<OrientationSampleRenderer>> r = OrientationSampleRenderer::Create(o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  Result<OrientationSample> a = (*r)->Render(11);
  Result<OrientationSample> a2 = (*r)->Render(11);
  Result<OrientationSample> b = (*r)->Render(12);
  ASSERT_TRUE(a.ok() && a2.ok() && b.ok());
  EXPECT_EQ(a->image.rgb, a2->image.rgb);
  EXPECT_NE(a->image.rgb, b->image.rgb);
  EXPECT_EQ(a->angle_rad, a2->angle_rad);
  // The moments of the red blob agree with the truth label to a few degrees (they see
  // side faces under perspective, so not exactly), on several samples.
  perception::MomentsOrientationEstimator moments;
  for (uint64_t seed = 20; seed < 26; ++seed) {
    Result<OrientationSample> s = (*r)->Render(seed);
    ASSERT_TRUE(s.ok());
    EXPECT_GE(s->angle_rad, 0);
    EXPECT_LT(s->angle_rad, M_PI);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(s->size_m[i], o.object_size_m[i] * (1 - o.size_jitter) - 1e-12);
      EXPECT_LE(s->size_m[i], o.object_size_m[i] * (1 + o.size_jitter) + 1e-12);
    }
    Result<double> m = moments.EstimateAngle(s->image);
    ASSERT_TRUE(m.ok()) << m.status().ToString();
    EXPECT_LT(perception::PeriodicAngleErrorDeg(*m * 180 / M_PI, s->angle_rad * 180 / M_PI), 5)
        << "seed " << seed;
  }
}

TEST(OrientationDataset, WritesImagesAndLabelsTheTrainerReads) {
  const fs::path dir = fs::temp_directory_path() / "autograsp_orientation_dataset_test";
  fs::remove_all(dir);
  OrientationDatasetOptions o;
  o.num_samples = 12;
  o.seed = 3;
  o.out_dir = dir.string();
  o.val_fraction = 0.25;
  o.test_fraction = 0.25;
  ASSERT_TRUE(GenerateOrientationDataset(o).ok());
  std::ifstream csv(dir / "labels.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 12);
  EXPECT_TRUE(fs::is_regular_file(dir / "images" / "000011.png"));
  Result<learning::OrientationTrainingSet> set = learning::LoadOrientationTrainingSet(dir.string());
  ASSERT_TRUE(set.ok()) << set.status().ToString();
  EXPECT_EQ(set->train.size() + set->val.size() + set->test.size() + set->skipped, 12u);
  EXPECT_GT(set->train.size(), 0u);
  o.num_samples = 0;
  EXPECT_FALSE(GenerateOrientationDataset(o).ok());
}

}  // namespace
}  // namespace autograsp::sim::scenarios
