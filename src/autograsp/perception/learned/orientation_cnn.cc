// The orientation CNN of paper 002, Sec. 3.3: preprocessing, network, weights file, inference.
#include "autograsp/perception/learned/orientation_cnn.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "autograsp/common/check.h"
#include "autograsp/perception/learned/orientation_cnn_internal.h"

namespace autograsp::perception {

double PeriodicAngleErrorDeg(double a_deg, double b_deg) {
  double d = std::fmod(a_deg - b_deg, 180.0);
  if (d < 0) d += 180.0;
  return std::min(d, 180.0 - d);
}

Result<std::vector<float>> OrientationInputFromContour(
    const std::vector<Eigen::Vector2i>& contour_px, double rotation_rad) {
  if (contour_px.size() < 3) {
    return InvalidInput("OrientationInputFromContour: expected a contour of >= 3 points, got " +
                        std::to_string(contour_px.size()));
  }
  if (!std::isfinite(rotation_rad))
    return InvalidInput("OrientationInputFromContour: rotation not finite");
  int lo_u = contour_px[0].x(), hi_u = lo_u, lo_v = contour_px[0].y(), hi_v = lo_v;
  for (const auto& p : contour_px) {
    lo_u = std::min(lo_u, p.x());
    hi_u = std::max(hi_u, p.x());
    lo_v = std::min(lo_v, p.y());
    hi_v = std::max(hi_v, p.y());
  }
  const double cu = 0.5 * (lo_u + hi_u), cv = 0.5 * (lo_v + hi_v);
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  std::vector<cv::Point2d> pts;
  pts.reserve(contour_px.size());
  double mu = 1e300, mv = 1e300, Mu = -1e300, Mv = -1e300;
  for (const auto& p : contour_px) {
    const double du = p.x() - cu, dv = p.y() - cv;
    const cv::Point2d q(cu + c * du - s * dv, cv + s * du + c * dv);
    mu = std::min(mu, q.x);
    Mu = std::max(Mu, q.x);
    mv = std::min(mv, q.y);
    Mv = std::max(Mv, q.y);
    pts.push_back(q);
  }
  // Pixels covered: centres from (mu, mv) to (Mu, Mv), each one pixel wide.
  const double w = Mu - mu + 1, h = Mv - mv + 1;
  const int side = static_cast<int>(std::ceil(std::max(w, h)));
  // Place the object's box centred in a side x side canvas (pixel centres at integers).
  const double ou = 0.5 * (side - 1) - 0.5 * (mu + Mu);
  const double ov = 0.5 * (side - 1) - 0.5 * (mv + Mv);
  constexpr int kShift = 8;  // sub-pixel bits of fillPoly
  std::vector<cv::Point> poly;
  poly.reserve(pts.size());
  for (const auto& q : pts) {
    poly.emplace_back(static_cast<int>(std::lround((q.x + ou) * (1 << kShift))),
                      static_cast<int>(std::lround((q.y + ov) * (1 << kShift))));
  }
  cv::Mat canvas = cv::Mat::zeros(side, side, CV_8UC1);
  const cv::Point* ptr = poly.data();
  const int n = static_cast<int>(poly.size());
  cv::fillPoly(canvas, &ptr, &n, 1, cv::Scalar(255), cv::LINE_8, kShift);
  cv::Mat small;
  cv::resize(canvas, small, cv::Size(kOrientationInputPx, kOrientationInputPx), 0, 0,
             side > kOrientationInputPx ? cv::INTER_AREA : cv::INTER_LINEAR);
  std::vector<float> out(kOrientationInputPx * kOrientationInputPx);
  double sum = 0;
  for (int r = 0; r < kOrientationInputPx; ++r) {
    const uint8_t* row = small.ptr<uint8_t>(r);
    for (int k = 0; k < kOrientationInputPx; ++k) {
      out[r * kOrientationInputPx + k] = row[k] / 255.0f;
      sum += out[r * kOrientationInputPx + k];
    }
  }
  const float mean = static_cast<float>(sum / out.size());
  for (float& v : out) v -= mean;
  return out;
}

Result<std::vector<float>> OrientationInputFromImage(const robot::CameraImage& image,
                                                     const ColorBlobOptions& blob) {
  Result<ColorBlob> b = FindLargestColorBlob(image, blob);
  if (!b.ok()) return b.status();
  return OrientationInputFromContour(b->contour_px, 0);
}

ColorBlobOptions CnnBlobOptions() {
  ColorBlobOptions o;
  o.subpixel_edges = false;
  return o;
}

std::string OrientationCnnOutputName(OrientationCnnOutput output) {
  return output == OrientationCnnOutput::kAngleModulo180 ? "modulo180" : "vector";
}

Result<OrientationCnnOutput> ParseOrientationCnnOutput(const std::string& name) {
  if (name == "modulo180") return OrientationCnnOutput::kAngleModulo180;
  if (name == "vector") return OrientationCnnOutput::kDoubleAngleVector;
  return InvalidInput("orientation CNN output: expected 'modulo180' or 'vector', got '" + name +
                      "'");
}

Status OrientationCnnArchitecture::Check() const {
  if (conv_channels.size() != 3 || dense_widths.size() != 5) {
    return InvalidInput(
        "OrientationCnnArchitecture: expected 3 conv_channels and 5 dense_widths, got " +
        std::to_string(conv_channels.size()) + " and " + std::to_string(dense_widths.size()));
  }
  for (int w : conv_channels) {
    if (w < 1 || w > 4096)
      return InvalidInput("OrientationCnnArchitecture.conv_channels: each in [1, 4096]");
  }
  for (int w : dense_widths) {
    if (w < 1 || w > 4096)
      return InvalidInput("OrientationCnnArchitecture.dense_widths: each in [1, 4096]");
  }
  return Status::Ok();
}

void SetCnnThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

namespace internal {

OrientationNetImpl::OrientationNetImpl(const OrientationCnnArchitecture& a) : arch(a) {
  body = torch::nn::Sequential();
  int in = 1;
  for (int ch : arch.conv_channels) {
    body->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(in, ch, 3).padding(1)));
    body->push_back(torch::nn::Tanh());
    body->push_back(torch::nn::MaxPool2d(torch::nn::MaxPool2dOptions(2)));
    in = ch;
  }
  body->push_back(torch::nn::Flatten());
  int width = in * (kOrientationInputPx / 8) * (kOrientationInputPx / 8);
  for (int d : arch.dense_widths) {
    body->push_back(torch::nn::Linear(width, d));
    body->push_back(torch::nn::Tanh());
    width = d;
  }
  register_module("body", body);
  head = register_module(
      "head",
      torch::nn::Linear(width, arch.output == OrientationCnnOutput::kAngleModulo180 ? 1 : 2));
}

torch::Tensor OrientationNetImpl::forward(torch::Tensor x) {
  // Under InferenceMode (CnnOrientationEstimator) the convolutions run through
  // oneDNN directly: for these small batch-1 inputs libtorch's Conv2d takes its
  // im2col path, about 7x slower. Same arithmetic up to float rounding (~1e-6);
  // training (grad mode, and its NoGrad validation) keeps Conv2d's own forward.
  const bool direct = at::hasMKLDNN() && c10::InferenceMode::is_enabled();
  for (auto& layer : *body) {
    if (direct) {
      if (auto* conv = layer.ptr()->as<torch::nn::Conv2dImpl>()) {
        x = at::mkldnn_convolution(x, conv->weight, conv->bias, /*padding=*/{1, 1},
                                   /*stride=*/{1, 1}, /*dilation=*/{1, 1}, /*groups=*/1);
        continue;
      }
    }
    x = layer.forward(x);
  }
  torch::Tensor y = head->forward(x);
  if (arch.output == OrientationCnnOutput::kAngleModulo180) return y * 180.0;
  return y;
}

torch::Tensor DecodeAngleDeg(const torch::Tensor& raw, OrientationCnnOutput output) {
  if (output == OrientationCnnOutput::kAngleModulo180) {
    return torch::remainder(raw.select(1, 0), 180.0);
  }
  const torch::Tensor a = torch::atan2(raw.select(1, 1), raw.select(1, 0)) * (90.0 / M_PI);
  return torch::remainder(a, 180.0);
}

namespace {
constexpr int64_t kFormatVersion = 1;
}

Status SaveOrientationNet(OrientationNet& net, const std::string& path) {
  try {
    torch::serialize::OutputArchive archive;
    net->save(archive);
    archive.write("meta_format_version", torch::tensor({kFormatVersion}));
    archive.write("meta_output", torch::tensor({static_cast<int64_t>(net->arch.output)}));
    std::vector<int64_t> conv(net->arch.conv_channels.begin(), net->arch.conv_channels.end());
    std::vector<int64_t> dense(net->arch.dense_widths.begin(), net->arch.dense_widths.end());
    archive.write("meta_conv_channels", torch::tensor(conv));
    archive.write("meta_dense_widths", torch::tensor(dense));
    const std::string tmp = path + ".tmp";
    archive.save_to(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return Internal("cannot rename " + tmp + " to " + path + ": " + ec.message());
  } catch (const std::exception& e) {
    return Internal("cannot write orientation CNN weights " + path + ": " + e.what());
  }
  return Status::Ok();
}

Result<OrientationNet> LoadOrientationNet(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return NotFound("orientation CNN weights " + path + ": no such file");
  }
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    auto read = [&](const char* key) {
      torch::Tensor t;
      if (!archive.try_read(key, t))
        throw std::runtime_error(std::string("missing field '") + key + "'");
      return t.to(torch::kLong).flatten();
    };
    const int64_t version = read("meta_format_version")[0].item<int64_t>();
    if (version != kFormatVersion) {
      throw std::runtime_error("field 'meta_format_version' is " + std::to_string(version) +
                               ", expected " + std::to_string(kFormatVersion));
    }
    OrientationCnnArchitecture arch;
    const int64_t out = read("meta_output")[0].item<int64_t>();
    if (out != 0 && out != 1)
      throw std::runtime_error("field 'meta_output' is " + std::to_string(out));
    arch.output = static_cast<OrientationCnnOutput>(out);
    const torch::Tensor conv = read("meta_conv_channels"), dense = read("meta_dense_widths");
    arch.conv_channels.clear();
    arch.dense_widths.clear();
    for (int64_t i = 0; i < conv.numel(); ++i)
      arch.conv_channels.push_back(static_cast<int>(conv[i].item<int64_t>()));
    for (int64_t i = 0; i < dense.numel(); ++i)
      arch.dense_widths.push_back(static_cast<int>(dense[i].item<int64_t>()));
    const Status s = arch.Check();
    if (!s.ok()) throw std::runtime_error(s.message());
    OrientationNet net(arch);
    net->load(archive);
    net->eval();
    return net;
  } catch (const std::exception& e) {
    std::string what = e.what();
    // c10 messages carry a long C++ backtrace after the first line.
    const size_t nl = what.find('\n');
    if (nl != std::string::npos) what = what.substr(0, nl);
    return InvalidInput("orientation CNN weights " + path + ": not a valid weights file (" + what +
                        ")");
  }
}

torch::Tensor InputBatch(const std::vector<const std::vector<float>*>& inputs) {
  constexpr int kPx = kOrientationInputPx * kOrientationInputPx;
  torch::Tensor t = torch::empty(
      {static_cast<int64_t>(inputs.size()), 1, kOrientationInputPx, kOrientationInputPx});
  float* dst = t.data_ptr<float>();
  for (size_t i = 0; i < inputs.size(); ++i) {
    AG_CHECK(inputs[i]->size() == static_cast<size_t>(kPx), "InputBatch: input of the wrong size");
    std::copy(inputs[i]->begin(), inputs[i]->end(), dst + i * kPx);
  }
  return t;
}

}  // namespace internal

struct CnnOrientationEstimator::Impl {
  internal::OrientationNet net{nullptr};
  ColorBlobOptions blob;
};

CnnOrientationEstimator::CnnOrientationEstimator() : impl_(std::make_unique<Impl>()) {}
CnnOrientationEstimator::~CnnOrientationEstimator() = default;

Result<std::unique_ptr<CnnOrientationEstimator>> CnnOrientationEstimator::Load(
    const std::string& weights_path, ColorBlobOptions blob) {
  AG_RETURN_IF_ERROR(blob.Check());
  Result<internal::OrientationNet> net = internal::LoadOrientationNet(weights_path);
  if (!net.ok()) return net.status();
  std::unique_ptr<CnnOrientationEstimator> e(new CnnOrientationEstimator());
  e->impl_->net = std::move(net).value();
  e->impl_->blob = blob;
  return e;
}

std::string CnnOrientationEstimator::name() const { return "cnn"; }

const OrientationCnnArchitecture& CnnOrientationEstimator::architecture() const {
  return impl_->net->arch;
}

Result<double> CnnOrientationEstimator::PredictDeg(const std::vector<float>& input) const {
  if (input.size() != static_cast<size_t>(kOrientationInputPx * kOrientationInputPx)) {
    return InvalidInput("CnnOrientationEstimator: expected an input of " +
                        std::to_string(kOrientationInputPx * kOrientationInputPx) +
                        " values, got " + std::to_string(input.size()));
  }
  c10::InferenceMode guard;
  const torch::Tensor x = torch::from_blob(const_cast<float*>(input.data()),
                                           {1, 1, kOrientationInputPx, kOrientationInputPx});
  const torch::Tensor raw = impl_->net->forward(x);
  return internal::DecodeAngleDeg(raw, impl_->net->arch.output)[0].item<double>();
}

Result<double> CnnOrientationEstimator::EstimateAngle(const robot::CameraImage& image) {
  Result<std::vector<float>> input = OrientationInputFromImage(image, impl_->blob);
  if (!input.ok()) return input.status();
  Result<double> deg = PredictDeg(*input);
  if (!deg.ok()) return deg.status();
  double rad = *deg * M_PI / 180.0;
  if (rad >= M_PI) rad -= M_PI;
  if (rad < 0) rad += M_PI;
  return rad;
}

}  // namespace autograsp::perception
