// Training of the orientation CNN (paper 002, Sec. 3.3).
#include "autograsp/learning/orientation_cnn_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "autograsp/common/rng.h"
#include "autograsp/perception/learned/orientation_cnn_internal.h"

namespace autograsp::learning {
namespace {

namespace internal = perception::internal;
using perception::ColorBlob;
using perception::ColorBlobOptions;
using perception::OrientationInputFromContour;
using perception::PeriodicAngleErrorDeg;

/// Eq. 6 per sample: min(d, 180 - d)^2, d = (predicted - truth) mod 180, deg^2, [N].
torch::Tensor PeriodicSquaredErrorDeg2(const torch::Tensor& predicted_deg,
                                       const torch::Tensor& true_deg) {
  const torch::Tensor d = torch::remainder(predicted_deg - true_deg, 180.0);
  const torch::Tensor e = torch::min(d, 180.0 - d);
  return e * e;
}

/// The training loss of a batch (mean): eq. 6 on the decoded angle for
/// kAngleModulo180; squared error of (cos 2t, sin 2t) for kDoubleAngleVector.
torch::Tensor TrainingLoss(const torch::Tensor& raw, const torch::Tensor& true_deg,
                           perception::OrientationCnnOutput output) {
  if (output == perception::OrientationCnnOutput::kAngleModulo180) {
    return PeriodicSquaredErrorDeg2(raw.select(1, 0), true_deg).mean();
  }
  const torch::Tensor t2 = true_deg * (M_PI / 90.0);
  const torch::Tensor target = torch::stack({torch::cos(t2), torch::sin(t2)}, 1);
  return (raw - target).pow(2).sum(1).mean();
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur.push_back(ch);
    }
  }
  out.push_back(cur);
  return out;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Errors of `net` (eval mode, no augmentation) on `samples`, deg, and the mean loss.
std::vector<double> Errors(internal::OrientationNet& net,
                           const std::vector<std::vector<float>>& inputs,
                           const std::vector<double>& labels_deg, double* mean_loss) {
  std::vector<double> errors;
  errors.reserve(inputs.size());
  double loss_sum = 0;
  net->eval();
  torch::NoGradGuard no_grad;
  constexpr size_t kBatch = 256;
  for (size_t i = 0; i < inputs.size(); i += kBatch) {
    const size_t n = std::min(kBatch, inputs.size() - i);
    std::vector<const std::vector<float>*> ptrs;
    for (size_t k = 0; k < n; ++k) ptrs.push_back(&inputs[i + k]);
    const torch::Tensor x = internal::InputBatch(ptrs);
    const torch::Tensor y = torch::tensor(
        std::vector<double>(labels_deg.begin() + i, labels_deg.begin() + i + n), torch::kFloat);
    const torch::Tensor raw = net->forward(x);
    loss_sum += TrainingLoss(raw, y, net->arch.output).item<double>() * n;
    const torch::Tensor pred = internal::DecodeAngleDeg(raw, net->arch.output);
    for (size_t k = 0; k < n; ++k) {
      errors.push_back(PeriodicAngleErrorDeg(pred[k].item<double>(), labels_deg[i + k]));
    }
  }
  if (mean_loss) *mean_loss = inputs.empty() ? 0 : loss_sum / inputs.size();
  net->train();
  return errors;
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double P95(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(0.95 * v.size())) - 1;
  return v[std::min(k, v.size() - 1)];
}

/// Unrotated inputs and labels of a split.
Status Prepare(const std::vector<OrientationTrainingSample>& samples,
               std::vector<std::vector<float>>* inputs, std::vector<double>* labels) {
  for (const auto& s : samples) {
    Result<std::vector<float>> in = OrientationInputFromContour(s.contour_px, 0);
    if (!in.ok()) return in.status();
    inputs->push_back(std::move(in).value());
    labels->push_back(s.angle_deg);
  }
  return Status::Ok();
}

/// Adamax (Kingma and Ba 2015, Algorithm 2; as PyTorch's torch.optim.Adamax,
/// betas 0.9 / 0.999, eps 1e-8): libtorch 1.13's C++ API has no Adamax.
class Adamax {
 public:
  Adamax(std::vector<torch::Tensor> params, double lr) : params_(std::move(params)), lr_(lr) {
    for (const auto& p : params_) {
      m_.push_back(torch::zeros_like(p));
      u_.push_back(torch::zeros_like(p));
    }
  }
  void zero_grad() {
    for (auto& p : params_) {
      if (p.grad().defined()) p.mutable_grad().zero_();
    }
  }
  void step() {
    torch::NoGradGuard no_grad;
    ++t_;
    const double clr = lr_ / (1.0 - std::pow(kBeta1, t_));
    for (size_t i = 0; i < params_.size(); ++i) {
      const torch::Tensor& g = params_[i].grad();
      if (!g.defined()) continue;
      m_[i].mul_(kBeta1).add_(g, 1.0 - kBeta1);
      u_[i] = torch::max(u_[i] * kBeta2, g.abs() + kEps);
      params_[i].addcdiv_(m_[i], u_[i], -clr);
    }
  }

 private:
  static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEps = 1e-8;
  std::vector<torch::Tensor> params_, m_, u_;
  double lr_;
  int t_ = 0;
};

Result<double> PairsCheck(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) {
    return InvalidInput("periodic error: expected two equal, non-empty lists, got " +
                        std::to_string(a.size()) + " and " + std::to_string(b.size()));
  }
  return 0.0;
}

}  // namespace

Result<OrientationTrainingSet> LoadOrientationTrainingSet(const std::string& dir,
                                                          const ColorBlobOptions& blob) {
  AG_RETURN_IF_ERROR(blob.Check());
  namespace fs = std::filesystem;
  const std::string csv_path = (fs::path(dir) / "labels.csv").string();
  std::ifstream in(csv_path);
  if (!in)
    return NotFound(csv_path + ": cannot open (expected `autograsp dataset orientation` output)");
  std::string line;
  if (!std::getline(in, line))
    return InvalidInput(csv_path + ": empty file, expected a header line");
  const std::vector<std::string> header = SplitCsvLine(line);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* name : {"file", "split", "angle_deg"}) {
    if (!col.count(name)) return InvalidInput(csv_path + ": header has no column '" + name + "'");
  }
  const size_t c_file = col["file"], c_split = col["split"], c_angle = col["angle_deg"];
  OrientationTrainingSet set;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    const std::string where = csv_path + ":" + std::to_string(line_no);
    if (f.size() != header.size()) {
      return InvalidInput(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                          std::to_string(f.size()));
    }
    double angle = 0;
    try {
      size_t used = 0;
      angle = std::stod(f[c_angle], &used);
      if (used != f[c_angle].size()) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      return InvalidInput(where + ": field 'angle_deg' is not a number: '" + f[c_angle] + "'");
    }
    if (!(angle >= 0 && angle <= 180)) {
      return InvalidInput(where + ": field 'angle_deg' must be in [0, 180], got " + f[c_angle]);
    }
    const std::string& split = f[c_split];
    std::vector<OrientationTrainingSample>* target = split == "train"  ? &set.train
                                                     : split == "val"  ? &set.val
                                                     : split == "test" ? &set.test
                                                                       : nullptr;
    if (!target)
      return InvalidInput(where + ": field 'split' must be train, val or test, got '" + split +
                          "'");
    const std::string image_path = (fs::path(dir) / f[c_file]).string();
    std::error_code ec;
    if (!fs::is_regular_file(image_path, ec))
      return NotFound(where + ": image " + image_path + " not found");
    cv::Mat bgr;
    try {
      bgr = cv::imread(image_path, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
      return InvalidInput(where + ": cannot read image " + image_path + ": " + e.what());
    }
    if (bgr.empty())
      return InvalidInput(where + ": cannot read image " + image_path + " (not an image?)");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    robot::CameraImage img;
    img.width = rgb.cols;
    img.height = rgb.rows;
    img.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    Result<ColorBlob> b = FindLargestColorBlob(img, blob);
    if (!b.ok()) {
      ++set.skipped;
      continue;
    }
    OrientationTrainingSample s;
    s.contour_px = std::move(b->contour_px);
    s.angle_deg = angle >= 180 ? angle - 180 : angle;
    target->push_back(std::move(s));
  }
  if (set.train.empty()) return InvalidInput(csv_path + ": no usable train sample");
  return set;
}

Status OrientationTrainingOptions::Check() const {
  AG_RETURN_IF_ERROR(architecture.Check());
  if (epochs < 1 || epochs > 100000)
    return InvalidInput("OrientationTrainingOptions.epochs: expected [1, 100000]");
  if (batch_size < 1 || batch_size > 100000) {
    return InvalidInput("OrientationTrainingOptions.batch_size: expected [1, 100000]");
  }
  if (!(learning_rate > 0 && std::isfinite(learning_rate))) {
    return InvalidInput("OrientationTrainingOptions.learning_rate: expected finite > 0");
  }
  if (max_steps_per_epoch < 0)
    return InvalidInput("OrientationTrainingOptions.max_steps_per_epoch: expected >= 0");
  return Status::Ok();
}

Result<OrientationTrainingResult> TrainOrientationCnn(
    const OrientationTrainingSet& set, const OrientationTrainingOptions& o,
    const std::string& out_path,
    const std::function<void(const OrientationEpochReport&)>& progress) {
  AG_RETURN_IF_ERROR(o.Check());
  if (set.train.empty()) return InvalidInput("TrainOrientationCnn: the train split is empty");
  const auto t_start = std::chrono::steady_clock::now();
  torch::manual_seed(o.seed);
  Rng rng(o.seed);
  internal::OrientationNet net(o.architecture);
  net->train();
  Adamax optimizer(net->parameters(), o.learning_rate);

  std::vector<std::vector<float>> train_in, val_in, test_in;
  std::vector<double> train_y, val_y, test_y;
  AG_RETURN_IF_ERROR(Prepare(set.train, &train_in, &train_y));
  AG_RETURN_IF_ERROR(Prepare(set.val, &val_in, &val_y));
  AG_RETURN_IF_ERROR(Prepare(set.test, &test_in, &test_y));

  OrientationTrainingResult result;
  Errors(net, train_in, train_y, &result.initial_train_loss);
  const std::string best_tmp = out_path + ".best";
  double best_val = 1e300;
  std::vector<size_t> order(set.train.size());
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = order.size(); i > 1; --i) {
      std::swap(order[i - 1],
                order[static_cast<size_t>(rng.UniformInt(0, static_cast<int>(i) - 1))]);
    }
    double loss_sum = 0, err_sum = 0;
    size_t seen = 0;
    int steps = 0;
    for (size_t b = 0; b < order.size(); b += o.batch_size) {
      if (o.max_steps_per_epoch > 0 && steps >= o.max_steps_per_epoch) break;
      const size_t n = std::min<size_t>(o.batch_size, order.size() - b);
      std::vector<std::vector<float>> batch;
      std::vector<double> labels;
      batch.reserve(n);
      for (size_t k = 0; k < n; ++k) {
        const OrientationTrainingSample& s = set.train[order[b + k]];
        double rot_deg = o.augment_rotation ? rng.Uniform(-180, 180) : 0;
        Result<std::vector<float>> in =
            OrientationInputFromContour(s.contour_px, rot_deg * M_PI / 180);
        if (!in.ok()) return in.status();
        batch.push_back(std::move(in).value());
        labels.push_back(std::fmod(s.angle_deg + rot_deg + 360.0, 180.0));
      }
      std::vector<const std::vector<float>*> ptrs;
      for (const auto& v : batch) ptrs.push_back(&v);
      const torch::Tensor x = internal::InputBatch(ptrs);
      const torch::Tensor y = torch::tensor(labels, torch::kFloat);
      optimizer.zero_grad();
      const torch::Tensor raw = net->forward(x);
      const torch::Tensor loss = TrainingLoss(raw, y, o.architecture.output);
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>() * n;
      {
        torch::NoGradGuard no_grad;
        const torch::Tensor pred = internal::DecodeAngleDeg(raw.detach(), o.architecture.output);
        for (size_t k = 0; k < n; ++k)
          err_sum += PeriodicAngleErrorDeg(pred[k].item<double>(), labels[k]);
      }
      seen += n;
      ++steps;
    }
    OrientationEpochReport rep;
    rep.epoch = epoch;
    rep.train_loss = seen ? loss_sum / seen : 0;
    rep.train_mean_error_deg = seen ? err_sum / seen : 0;
    const std::vector<double> val_err = Errors(net, val_in, val_y, nullptr);
    rep.val_mean_error_deg = Mean(val_err);
    rep.val_p95_error_deg = P95(val_err);
    rep.seconds = Seconds(t0);
    result.epochs.push_back(rep);
    // Keep the epoch with the least val error (the last one if there is no val split).
    const double score = val_err.empty() ? -epoch : rep.val_mean_error_deg;
    if (score < best_val) {
      best_val = score;
      result.best_epoch = epoch;
      AG_RETURN_IF_ERROR(internal::SaveOrientationNet(net, best_tmp));
    }
    if (progress) progress(rep);
  }
  std::error_code ec;
  std::filesystem::rename(best_tmp, out_path, ec);
  if (ec) return Internal("cannot rename " + best_tmp + " to " + out_path + ": " + ec.message());
  Result<internal::OrientationNet> loaded = internal::LoadOrientationNet(out_path);
  if (!loaded.ok()) return loaded.status();
  internal::OrientationNet best = std::move(loaded).value();
  Errors(best, train_in, train_y, &result.final_train_loss);
  const std::vector<double> test_err = Errors(best, test_in, test_y, nullptr);
  result.test_mean_error_deg = Mean(test_err);
  result.test_p95_error_deg = P95(test_err);
  result.seconds = Seconds(t_start);
  return result;
}

Result<double> PeriodicMseDeg2(const std::vector<double>& predicted_deg,
                               const std::vector<double>& true_deg) {
  AG_RETURN_IF_ERROR(PairsCheck(predicted_deg, true_deg).status());
  const torch::Tensor p = torch::tensor(predicted_deg, torch::kDouble);
  const torch::Tensor t = torch::tensor(true_deg, torch::kDouble);
  return PeriodicSquaredErrorDeg2(p, t).mean().item<double>();
}

Result<double> PeriodicMeanErrorDeg(const std::vector<double>& predicted_deg,
                                    const std::vector<double>& true_deg) {
  AG_RETURN_IF_ERROR(PairsCheck(predicted_deg, true_deg).status());
  double sum = 0;
  for (size_t i = 0; i < predicted_deg.size(); ++i)
    sum += PeriodicAngleErrorDeg(predicted_deg[i], true_deg[i]);
  return sum / predicted_deg.size();
}

}  // namespace autograsp::learning
