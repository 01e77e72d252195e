#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/test/stereo_rig.h"

namespace autograsp::perception {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "perc_" + std::to_string(::getpid()) + "_" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteAll(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

StereoCalibration Sample() {
  const testing::StereoRig rig;
  StereoCalibration c = rig.TrueCalibration();
  c.cam1.dist << -0.1, 0.02, 0, 0, 0;
  EXPECT_TRUE(ComputeRectification(&c).ok());
  c.rms_px = 0.123456789012345;
  c.rms1_px = 0.1;
  c.rms2_px = 0.2;
  c.num_views = 14;
  c.skipped_views = {3, 9};
  c.reordered_views = {5};
  c.has_table = true;
  c.X_C1T = MakePose(RotX(2.3) * RotZ(0.4), Vec3(0.05, 0.2, 0.9));
  c.table_rms_px = 0.07;
  return c;
}

TEST(CalibrationIoTest, SaveThenLoadIsEqual) {
  const StereoCalibration c = Sample();
  const std::string path = TempPath("calib.yaml");
  ASSERT_TRUE(SaveStereoCalibration(path, c).ok());
  const Result<StereoCalibration> l = LoadStereoCalibration(path);
  ASSERT_TRUE(l.ok()) << l.status().ToString();
  EXPECT_EQ(l->camera1, c.camera1);
  EXPECT_EQ(l->camera2, c.camera2);
  EXPECT_EQ(l->cam1.K, c.cam1.K);
  EXPECT_EQ(l->cam1.dist, c.cam1.dist);
  EXPECT_EQ(l->cam2.K, c.cam2.K);
  EXPECT_EQ(l->cam1.width, c.cam1.width);
  EXPECT_EQ(l->cam2.height, c.cam2.height);
  EXPECT_EQ(l->R_21, c.R_21);
  EXPECT_EQ(l->t_21_m, c.t_21_m);
  EXPECT_EQ(l->R1, c.R1);
  EXPECT_EQ(l->R2, c.R2);
  EXPECT_EQ(l->P1, c.P1);
  EXPECT_EQ(l->P2, c.P2);
  EXPECT_EQ(l->Q, c.Q);
  EXPECT_EQ(l->rms_px, c.rms_px);
  EXPECT_EQ(l->rms1_px, c.rms1_px);
  EXPECT_EQ(l->rms2_px, c.rms2_px);
  EXPECT_EQ(l->num_views, c.num_views);
  EXPECT_EQ(l->skipped_views, c.skipped_views);
  EXPECT_EQ(l->reordered_views, c.reordered_views);
  EXPECT_EQ(l->has_table, c.has_table);
  EXPECT_EQ(l->X_C1T.matrix(), c.X_C1T.matrix());
  EXPECT_EQ(l->table_rms_px, c.table_rms_px);
  // No temporary file is left beside it.
  EXPECT_FALSE(std::ifstream(path + ".tmp." + std::to_string(::getpid())).good());
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, OverwritesAnExistingFile) {
  const std::string path = TempPath("over.yaml");
  WriteAll(path, "junk");
  StereoCalibration c = Sample();
  c.skipped_views.clear();
  ASSERT_TRUE(SaveStereoCalibration(path, c).ok());
  const Result<StereoCalibration> l = LoadStereoCalibration(path);
  ASSERT_TRUE(l.ok()) << l.status().ToString();
  EXPECT_TRUE(l->skipped_views.empty());
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, RejectsNonFiniteOnSave) {
  StereoCalibration c = Sample();
  c.Q(1, 1) = NAN;
  EXPECT_EQ(SaveStereoCalibration(TempPath("nan.yaml"), c).code(), StatusCode::kInvalidInput);
}

/// Saves Sample(), edits the text with `edit`, loads it back.
Result<StereoCalibration> LoadEdited(const std::string& name,
                                     const std::function<std::string(std::string)>& edit) {
  const std::string path = TempPath(name);
  EXPECT_TRUE(SaveStereoCalibration(path, Sample()).ok());
  WriteAll(path, edit(ReadAll(path)));
  Result<StereoCalibration> out = LoadStereoCalibration(path);
  std::remove(path.c_str());
  return out;
}

/// The YAML text with the top-level field `key` (and its block) removed.
std::string DropField(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  bool skipping = false;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) == 0) {
      skipping = true;
      continue;
    }
    if (skipping && !line.empty() && line[0] == ' ') continue;
    skipping = false;
    out << line << "\n";
  }
  return out.str();
}

TEST(CalibrationIoTest, MissingFieldIsNamed) {
  for (const std::string field : {"cam2_K", "t_21_m", "Q", "rms_px", "X_C1T", "has_table"}) {
    const Result<StereoCalibration> l =
        LoadEdited("missing.yaml", [&](std::string t) { return DropField(t, field); });
    ASSERT_EQ(l.status().code(), StatusCode::kInvalidInput) << field;
    EXPECT_NE(l.status().message().find("'" + field + "'"), std::string::npos)
        << l.status().message();
    EXPECT_NE(l.status().message().find("missing"), std::string::npos) << l.status().message();
    EXPECT_NE(l.status().message().find("missing.yaml"), std::string::npos);
  }
}

TEST(CalibrationIoTest, WrongSizeAndNanAreNamed) {
  // Q declared as 3 rows: a 3x4 view of the first 12 numbers is not readable
  // as the 4x4 Q, so replace Q by a 3x3 identity.
  const Result<StereoCalibration> size = LoadEdited("size.yaml", [](std::string t) {
    return DropField(t, "Q") +
           "Q: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 0., 0., 0., 1., "
           "0., 0., 0., 1. ]\n";
  });
  ASSERT_EQ(size.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(size.status().message().find("'Q'"), std::string::npos) << size.status().message();
  EXPECT_NE(size.status().message().find("3x3"), std::string::npos) << size.status().message();

  const Result<StereoCalibration> nan = LoadEdited("nan.yaml", [](std::string t) {
    return DropField(t, "t_21_m") +
           "t_21_m: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ .Nan, 0., 0. ]\n";
  });
  ASSERT_EQ(nan.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(nan.status().message().find("'t_21_m'"), std::string::npos) << nan.status().message();
  EXPECT_NE(nan.status().message().find("finite"), std::string::npos) << nan.status().message();

  const Result<StereoCalibration> rigid = LoadEdited("rigid.yaml", [](std::string t) {
    return DropField(t, "X_C1T") +
           "X_C1T: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n   data: [ 2., 0., 0., 0., "
           "0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n";
  });
  ASSERT_EQ(rigid.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(rigid.status().message().find("'X_C1T'"), std::string::npos);
}

TEST(CalibrationIoTest, MissingOrGarbageFileIsInvalidInput) {
  const Result<StereoCalibration> missing = LoadStereoCalibration(TempPath("does_not_exist.yaml"));
  ASSERT_EQ(missing.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(missing.status().message().find("does_not_exist.yaml"), std::string::npos);
  const std::string path = TempPath("garbage.yaml");
  WriteAll(path, "%YAML:1.0\n---\nfoo: [1, 2\n");
  EXPECT_EQ(LoadStereoCalibration(path).status().code(), StatusCode::kInvalidInput);
  WriteAll(path, "%YAML:1.0\n---\nformat: something_else\n");
  const Result<StereoCalibration> fmt = LoadStereoCalibration(path);
  EXPECT_EQ(fmt.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(fmt.status().message().find("'format'"), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace autograsp::perception

namespace autograsp::perception {
namespace {

TEST(CalibrationIoTest, WrongShapedYamlIsAnErrorNotACrash) {
  // Found by fuzz/calibration_yaml_fuzz: a top-level sequence made OpenCV throw.
  const std::string path = ::testing::TempDir() + "/sequence_calibration.yml";
  std::ofstream(path) << "%YAML:1.0\n---\n- 1\n- 2\n";
  Result<StereoCalibration> r = LoadStereoCalibration(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();

  // Also found by the fuzzer: OpenCV's parser threw std::length_error on a
  // mangled calibration file (kept in the fuzz corpus).
  const std::string garbage_path =
      std::string(AUTOGRASP_SOURCE_DIR) + "/fuzz/corpus/calibration_yaml_fuzz/length_error_crash";
  r = LoadStereoCalibration(garbage_path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);

  // Found by the fuzzer: OpenCV 4.6's reader never returns on a second YAML
  // document; the loader refuses it first (kept in the fuzz corpus).
  r = LoadStereoCalibration(std::string(AUTOGRASP_SOURCE_DIR) +
                            "/fuzz/corpus/calibration_yaml_fuzz/opencv_hang");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("opencv_hang"), std::string::npos) << r.status().message();
  std::ofstream(path) << "%YAML:1.0\n---\nformat: a\n---\nformat: b\n";  // two documents
  r = LoadStereoCalibration(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("more than one YAML document"), std::string::npos)
      << r.status().message();
  std::ofstream(path) << "calibration: 1\n";  // no header at all
  r = LoadStereoCalibration(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("header"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace autograsp::perception
