#pragma once
/// The orientation network as a libtorch module, shared by inference
/// (orientation_cnn.cc) and training (learning/orientation_cnn_training.cc). Heavy
/// header (torch): include from .cc files only.
#include <torch/torch.h>

#include <string>

#include "autograsp/common/status.h"
#include "autograsp/perception/learned/orientation_cnn.h"

namespace autograsp::perception::internal {

/// conv(3x3, pad 1) -> tanh -> maxpool(2), three times; flatten; five dense
/// layers with tanh; the linear head. forward() returns the head's raw output
/// [N, 1 or 2]; for kAngleModulo180 already times 180 (deg before the modulo).
struct OrientationNetImpl : torch::nn::Module {
  explicit OrientationNetImpl(const OrientationCnnArchitecture& arch);
  torch::Tensor forward(torch::Tensor x);
  OrientationCnnArchitecture arch;
  torch::nn::Sequential body{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(OrientationNet);

/// Angles (deg, [0, 180)) from forward()'s output, [N].
torch::Tensor DecodeAngleDeg(const torch::Tensor& raw, OrientationCnnOutput output);

/// Writes the network and its architecture to `path` (torch archive).
Status SaveOrientationNet(OrientationNet& net, const std::string& path);
/// Reads SaveOrientationNet's file. Errors: NotFound / InvalidInput naming the file.
Result<OrientationNet> LoadOrientationNet(const std::string& path);

/// Tensor [N, 1, 48, 48] from N inputs of kOrientationInputPx^2 values each.
torch::Tensor InputBatch(const std::vector<const std::vector<float>*>& inputs);

}  // namespace autograsp::perception::internal
