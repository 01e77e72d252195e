/// SaveStereoCalibration / LoadStereoCalibration: OpenCV FileStorage YAML.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace {

constexpr const char* kFormat = "autograsp_stereo_calibration_v1";

using internal::FromCvMat;
using internal::ToCvMat;

/// Field-level errors of one file.
class Reader {
 public:
  Reader(const cv::FileStorage& fs, const std::string& path) : fs_(fs), path_(path) {}

  Status Error(const std::string& field, const std::string& what) const {
    return InvalidInput("LoadStereoCalibration: " + path_ + ": field '" + field + "' " + what);
  }

  Status Node(const std::string& field, cv::FileNode* node) const {
    *node = fs_[field];
    if (node->empty() || node->isNone()) return Error(field, "is missing");
    return Status::Ok();
  }

  template <int R, int C>
  Status Mat(const std::string& field, Eigen::Matrix<double, R, C>* out) const {
    cv::FileNode node;
    AG_RETURN_IF_ERROR(Node(field, &node));
    // Check the declared size before OpenCV allocates it: a mangled file can
    // declare gigabytes (found by calibration_yaml_fuzz).
    if (!node.isMap() || !node["rows"].isInt() || !node["cols"].isInt()) {
      return Error(field, "is not an opencv-matrix");
    }
    const int rows = static_cast<int>(node["rows"]), cols = static_cast<int>(node["cols"]);
    if (rows != R || cols != C) {
      std::ostringstream os;
      os << "has size " << rows << "x" << cols << "; expected " << R << "x" << C;
      return Error(field, os.str());
    }
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception&) {
      return Error(field, "is not an opencv-matrix");
    }
    if (m.empty()) return Error(field, "is not an opencv-matrix");
    if (m.rows != R || m.cols != C || m.channels() != 1) {
      std::ostringstream os;
      os << "has size " << m.rows << "x" << m.cols << "x" << m.channels() << "; expected " << R
         << "x" << C;
      return Error(field, os.str());
    }
    if (!cv::checkRange(m, true)) return Error(field, "has a non-finite entry");
    *out = FromCvMat<R, C>(m);
    return Status::Ok();
  }

  Status Real(const std::string& field, double* out) const {
    cv::FileNode node;
    AG_RETURN_IF_ERROR(Node(field, &node));
    if (!node.isReal() && !node.isInt()) return Error(field, "is not a number");
    *out = node.real();
    if (!std::isfinite(*out)) return Error(field, "is not finite");
    return Status::Ok();
  }

  Status Int(const std::string& field, int* out) const {
    cv::FileNode node;
    AG_RETURN_IF_ERROR(Node(field, &node));
    if (!node.isInt()) return Error(field, "is not an integer");
    *out = static_cast<int>(node);
    return Status::Ok();
  }

  Status String(const std::string& field, std::string* out) const {
    cv::FileNode node;
    AG_RETURN_IF_ERROR(Node(field, &node));
    if (!node.isString()) return Error(field, "is not a string");
    *out = node.string();
    return Status::Ok();
  }

  Status Ints(const std::string& field, std::vector<int>* out) const {
    cv::FileNode node;
    AG_RETURN_IF_ERROR(Node(field, &node));
    if (!node.isSeq()) return Error(field, "is not a sequence");
    out->clear();
    for (cv::FileNodeIterator it = node.begin(); it != node.end(); ++it) {
      if (!(*it).isInt()) return Error(field, "has a non-integer entry");
      out->push_back(static_cast<int>(*it));
    }
    return Status::Ok();
  }

  Status Intrinsics(const std::string& prefix, CameraIntrinsics* out) const {
    AG_RETURN_IF_ERROR(Mat(prefix + "_K", &out->K));
    Eigen::Matrix<double, 1, 5> dist = Eigen::Matrix<double, 1, 5>::Zero();
    AG_RETURN_IF_ERROR(Mat(prefix + "_dist", &dist));
    out->dist = dist.transpose();
    AG_RETURN_IF_ERROR(Int(prefix + "_width", &out->width));
    AG_RETURN_IF_ERROR(Int(prefix + "_height", &out->height));
    if (out->width <= 0) return Error(prefix + "_width", "must be positive");
    if (out->height <= 0) return Error(prefix + "_height", "must be positive");
    return Status::Ok();
  }

 private:
  const cv::FileStorage& fs_;
  std::string path_;
};

bool IsRotation(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

bool AllFinite(const StereoCalibration& c) {
  return c.cam1.K.allFinite() && c.cam1.dist.allFinite() && c.cam2.K.allFinite() &&
         c.cam2.dist.allFinite() && c.R_21.allFinite() && c.t_21_m.allFinite() &&
         c.R1.allFinite() && c.R2.allFinite() && c.P1.allFinite() && c.P2.allFinite() &&
         c.Q.allFinite() && std::isfinite(c.rms_px) && std::isfinite(c.rms1_px) &&
         std::isfinite(c.rms2_px) && c.X_C1T.matrix().allFinite() && std::isfinite(c.table_rms_px) &&
         c.encoder_offsets_rad.allFinite() && std::all_of(c.mounts.begin(), c.mounts.end(), [](const CameraMount& m) {
           return m.X_MC.matrix().allFinite() && m.intrinsics.K.allFinite() &&
                  m.intrinsics.dist.allFinite() && std::isfinite(m.rms_px);
         });
}

void WriteIntrinsics(cv::FileStorage& fs, const std::string& prefix, const CameraIntrinsics& in) {
  fs << prefix + "_K" << ToCvMat(in.K);
  fs << prefix + "_dist" << ToCvMat(in.dist.transpose());
  fs << prefix + "_width" << in.width;
  fs << prefix + "_height" << in.height;
}

}  // namespace

Status SaveStereoCalibration(const std::string& path, const StereoCalibration& c) {
  if (!AllFinite(c))
    return InvalidInput("SaveStereoCalibration: " + path + ": calibration has non-finite values");
  std::string text;
  try {
    cv::FileStorage fs(
        ".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs << "format" << kFormat;
    fs << "camera1" << c.camera1 << "camera2" << c.camera2;
    WriteIntrinsics(fs, "cam1", c.cam1);
    WriteIntrinsics(fs, "cam2", c.cam2);
    fs << "R_21" << ToCvMat(c.R_21) << "t_21_m" << ToCvMat(c.t_21_m);
    fs << "R1" << ToCvMat(c.R1) << "R2" << ToCvMat(c.R2);
    fs << "P1" << ToCvMat(c.P1) << "P2" << ToCvMat(c.P2) << "Q" << ToCvMat(c.Q);
    fs << "rms_px" << c.rms_px << "rms1_px" << c.rms1_px << "rms2_px" << c.rms2_px;
    fs << "num_views" << c.num_views << "skipped_views" << c.skipped_views;
    fs << "reordered_views" << c.reordered_views;
    fs << "has_table" << static_cast<int>(c.has_table);
    fs << "X_C1T" << ToCvMat(c.X_C1T.matrix()) << "table_rms_px" << c.table_rms_px;
    fs << "num_mounts" << static_cast<int>(c.mounts.size());
    for (size_t i = 0; i < c.mounts.size(); ++i) {
      const CameraMount& m = c.mounts[i];
      const std::string k = "mount" + std::to_string(i);
      fs << k + "_camera" << m.camera << k + "_body" << m.body;
      fs << k + "_X_MC" << ToCvMat(m.X_MC.matrix()) << k + "_rms_px" << m.rms_px;
      WriteIntrinsics(fs, k, m.intrinsics);
    }
    fs << "encoder_offsets_rad" << "[";
    for (Eigen::Index i = 0; i < c.encoder_offsets_rad.size(); ++i) fs << c.encoder_offsets_rad[i];
    fs << "]";
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return Internal("SaveStereoCalibration: " + path + ": OpenCV FileStorage failed: " + e.what());
  }
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out.good()) {
      std::remove(tmp.c_str());
      return Internal("SaveStereoCalibration: cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return Internal("SaveStereoCalibration: cannot rename " + tmp + " to " + path);
  }
  return Status::Ok();
}

namespace {
Result<StereoCalibration> LoadStereoCalibrationUnguarded(const std::string& path);
}  // namespace

Result<StereoCalibration> LoadStereoCalibration(const std::string& path) {
  // OpenCV's FileStorage throws on some malformed files: cv::Exception when a
  // node has the wrong shape (a sequence where a map is expected), and even
  // std::length_error from its parser on a few bytes of garbage (both found by
  // fuzz/calibration_yaml_fuzz). That is bad input, not a crash.
  try {
    return LoadStereoCalibrationUnguarded(path);
  } catch (const std::exception& e) {
    return InvalidInput("LoadStereoCalibration: " + path + ": malformed file: " + e.what());
  }
}

namespace {
Result<StereoCalibration> LoadStereoCalibrationUnguarded(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in.good()) {
    return InvalidInput("LoadStereoCalibration: " + path + ": file missing or unreadable");
  }
  constexpr std::streamsize kMaxBytes = 1 << 20;
  std::string text(static_cast<size_t>(kMaxBytes) + 1, '\0');
  in.read(&text[0], kMaxBytes + 1);
  text.resize(static_cast<size_t>(in.gcount()));
  if (static_cast<std::streamsize>(text.size()) > kMaxBytes) {
    return InvalidInput("LoadStereoCalibration: " + path + ": larger than 1 MiB");
  }
  // OpenCV 4.6's YAML reader never returns on some malformed multi-document
  // inputs (a second "%YAML" directive or "---" marker: found by
  // fuzz/calibration_yaml_fuzz), so only the one-document layout that
  // SaveStereoCalibration writes is handed to it.
  const std::string kHeader = "%YAML:1.0\n---\n";
  if (text.compare(0, kHeader.size(), kHeader) != 0) {
    return InvalidInput("LoadStereoCalibration: " + path +
                        ": does not start with the OpenCV YAML header '%YAML:1.0' and '---'");
  }
  if (text.find("---", kHeader.size()) != std::string::npos ||
      text.find("\n%", kHeader.size() - 1) != std::string::npos) {
    return InvalidInput("LoadStereoCalibration: " + path +
                        ": more than one YAML document or directive (one is expected)");
  }
  cv::FileStorage fs;
  try {
    if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY))
      return InvalidInput("LoadStereoCalibration: " + path + ": not an OpenCV FileStorage file");
  } catch (const cv::Exception& e) {
    return InvalidInput("LoadStereoCalibration: " + path + ": cannot parse: " + e.what());
  }
  const Reader r(fs, path);
  StereoCalibration c;
  std::string format;
  AG_RETURN_IF_ERROR(r.String("format", &format));
  if (format != kFormat) return r.Error("format", "is '" + format + "'; expected " + kFormat);
  AG_RETURN_IF_ERROR(r.String("camera1", &c.camera1));
  AG_RETURN_IF_ERROR(r.String("camera2", &c.camera2));
  AG_RETURN_IF_ERROR(r.Intrinsics("cam1", &c.cam1));
  AG_RETURN_IF_ERROR(r.Intrinsics("cam2", &c.cam2));
  AG_RETURN_IF_ERROR(r.Mat("R_21", &c.R_21));
  if (!IsRotation(c.R_21)) return r.Error("R_21", "is not a rotation matrix");
  AG_RETURN_IF_ERROR(r.Mat("t_21_m", &c.t_21_m));
  AG_RETURN_IF_ERROR(r.Mat("R1", &c.R1));
  AG_RETURN_IF_ERROR(r.Mat("R2", &c.R2));
  AG_RETURN_IF_ERROR(r.Mat("P1", &c.P1));
  AG_RETURN_IF_ERROR(r.Mat("P2", &c.P2));
  AG_RETURN_IF_ERROR(r.Mat("Q", &c.Q));
  AG_RETURN_IF_ERROR(r.Real("rms_px", &c.rms_px));
  AG_RETURN_IF_ERROR(r.Real("rms1_px", &c.rms1_px));
  AG_RETURN_IF_ERROR(r.Real("rms2_px", &c.rms2_px));
  AG_RETURN_IF_ERROR(r.Int("num_views", &c.num_views));
  AG_RETURN_IF_ERROR(r.Ints("skipped_views", &c.skipped_views));
  AG_RETURN_IF_ERROR(r.Ints("reordered_views", &c.reordered_views));
  int has_table = 0;
  AG_RETURN_IF_ERROR(r.Int("has_table", &has_table));
  if (has_table != 0 && has_table != 1) return r.Error("has_table", "must be 0 or 1");
  c.has_table = has_table == 1;
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  AG_RETURN_IF_ERROR(r.Mat("X_C1T", &X));
  if (!IsRotation(X.topLeftCorner<3, 3>()) ||
      (X.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    return r.Error("X_C1T", "is not a rigid transform");
  c.X_C1T.matrix() = X;
  AG_RETURN_IF_ERROR(r.Real("table_rms_px", &c.table_rms_px));
  // Encoder offsets and camera mounts (hand-eye calibration); older files have none.
  if (!fs["encoder_offsets_rad"].empty()) {
    const cv::FileNode node = fs["encoder_offsets_rad"];
    if (!node.isSeq()) return r.Error("encoder_offsets_rad", "is not a sequence");
    if (node.size() > 64) return r.Error("encoder_offsets_rad", "has more than 64 entries");
    std::vector<double> v;
    for (cv::FileNodeIterator it = node.begin(); it != node.end(); ++it) {
      if (!(*it).isReal() && !(*it).isInt()) return r.Error("encoder_offsets_rad", "has a non-number");
      const double x = (*it).real();
      if (!std::isfinite(x) || std::fabs(x) > 0.5) {
        return r.Error("encoder_offsets_rad", "has an entry that is not finite or beyond 0.5 rad");
      }
      v.push_back(x);
    }
    c.encoder_offsets_rad = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  if (!fs["num_mounts"].empty()) {
    int n = 0;
    AG_RETURN_IF_ERROR(r.Int("num_mounts", &n));
    if (n < 0 || n > 64) return r.Error("num_mounts", "must be in [0, 64]");
    for (int i = 0; i < n; ++i) {
      const std::string k = "mount" + std::to_string(i);
      CameraMount m;
      AG_RETURN_IF_ERROR(r.String(k + "_camera", &m.camera));
      AG_RETURN_IF_ERROR(r.String(k + "_body", &m.body));
      Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
      AG_RETURN_IF_ERROR(r.Mat(k + "_X_MC", &M));
      if (!IsRotation(M.topLeftCorner<3, 3>()) ||
          (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
        return r.Error(k + "_X_MC", "is not a rigid transform");
      }
      m.X_MC.matrix() = M;
      AG_RETURN_IF_ERROR(r.Real(k + "_rms_px", &m.rms_px));
      AG_RETURN_IF_ERROR(r.Intrinsics(k, &m.intrinsics));
      if (c.FindMount(m.camera)) return r.Error(k + "_camera", "names camera " + m.camera + " twice");
      c.mounts.push_back(std::move(m));
    }
  }
  return c;
}
}  // namespace

}  // namespace autograsp::perception
