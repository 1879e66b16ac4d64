#include "net/model.h"

namespace df::net {
namespace nn = torch::nn;
namespace F = torch::nn::functional;

namespace {
constexpr double kProximityInputScale = 8.0;
}  // namespace


DepthEncoderImpl::DepthEncoderImpl(const NetConfig& c) {
  const auto& fw = c.feature_channels;
  const int e = c.encoder_channels;
  // 1/4 → 1/8 → 1/16 → 1/32, concatenating the encoder-side features of each scale.
  const int feat[4] = {fw[1], fw[2], fw[3], fw[4]};
  int in = 1;
  for (int i = 0; i < 4; ++i) {
    convs->push_back(make_conv(in + feat[i], e, 3, i < 3 ? 2 : 1));
    in = e;
  }
  register_module("convs", convs);
  fc = register_module("fc", nn::Linear(e * (c.width / 32) * (c.height / 32), 2 * c.code_size));
}

std::pair<torch::Tensor, torch::Tensor> DepthEncoderImpl::forward(const torch::Tensor& p, const ImageFeatures& f) {
  // Proximity centred and scaled like the image input (the depth signal is its ±0.1 variation).
  torch::Tensor x = (F::avg_pool2d(p, F::AvgPool2dFuncOptions(4)) - 0.5) * kProximityInputScale;
  for (int i = 0; i < 4; ++i) x = torch::relu(convs[i]->as<nn::Conv2d>()->forward(torch::cat({x, f.enc[i]}, 1)));
  torch::Tensor out = fc->forward(x.flatten(1));
  auto parts = out.chunk(2, 1);
  return {parts[0], parts[1]};
}

CodePredictorImpl::CodePredictorImpl(const NetConfig& c) {
  const auto& fcw = c.feature_channels;
  const int e = c.encoder_channels;
  conv1 = register_module("conv1", make_conv(fcw[3], e, 3, 2));      // 1/16 → 1/32
  conv2 = register_module("conv2", make_conv(e + fcw[4], e, 3, 1));  // with the bottleneck
  fc = register_module("fc", nn::Linear(e * (c.width / 32) * (c.height / 32), 2 * c.code_size));
}

std::pair<torch::Tensor, torch::Tensor> CodePredictorImpl::forward(const ImageFeatures& f) {
  torch::Tensor x = torch::relu(conv1->forward(f.enc[2]));
  x = torch::relu(conv2->forward(torch::cat({x, f.enc[3]}, 1)));
  auto parts = fc->forward(x.flatten(1)).chunk(2, 1);
  return {parts[0], parts[1]};
}

}  // namespace df::net
