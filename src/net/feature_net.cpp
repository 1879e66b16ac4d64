#include "net/model.h"

namespace df::net {
namespace nn = torch::nn;
namespace F = torch::nn::functional;

namespace {
constexpr double kInputScale = 4.0;  ///< grayscale [0, 1] spreads ~±0.25 around 0.5 in indoor images
}  // namespace

nn::Conv2d make_conv(int in, int out, int k, int stride, bool bias) {
  nn::Conv2d conv(nn::Conv2dOptions(in, out, k).stride(stride).padding(k / 2).bias(bias));
  // He initialisation: torch's default (uniform with a = √5) shrinks the signal ~3× per layer, and
  // without normalisation layers the U-Net's deep features started near zero and trained very
  // slowly (docs/net.md).
  torch::NoGradGuard ng;
  nn::init::kaiming_normal_(conv->weight, 0.0, torch::kFanIn, torch::kReLU);
  if (bias) conv->bias.zero_();
  return conv;
}

torch::Tensor upsample2_bilinear(const torch::Tensor& x) {
  return F::interpolate(x, F::InterpolateFuncOptions()
                               .scale_factor(std::vector<double>{2.0, 2.0})
                               .mode(torch::kBilinear)
                               .align_corners(false));
}

FeatureNetImpl::FeatureNetImpl(const NetConfig& c) : levels(c.levels) {
  const auto& fc = c.feature_channels;
  int in = 1;
  for (int i = 0; i < 5; ++i) {  // 1/2 ... 1/32
    down->push_back(make_conv(in, fc[i], 3, 2));
    in = fc[i];
  }
  // Up path: 1/16, 1/8, 1/4, 1/2; each takes the upsampled coarser map and the skip. Nothing runs
  // at full resolution: what the full-resolution outputs need (the last upsampling's weights and
  // log b at level 0) is predicted at 1/2 as 4 sub-pixel sets and pixel-shuffled, as RAFT does.
  const int skip[4] = {fc[3], fc[2], fc[1], fc[0]};
  int prev = fc[4];
  for (int i = 0; i < 4; ++i) {
    up->push_back(make_conv(prev + skip[i], skip[i], 3));
    prev = skip[i];
  }
  // Conditioning for the decoder blocks at 1/32 (from the bottleneck), 1/16, 1/8.
  const int src[3] = {fc[4], fc[3], fc[2]};
  for (int i = 0; i < 3; ++i) cond_proj->push_back(make_conv(src[i], c.decoder_channels[i], 1));
  // Uncertainty at levels 0 (from 1/2, 4 sub-pixels), 1 (1/2), 2 (1/4).
  const int lb_src[3] = {fc[0], fc[0], fc[1]};
  const int lb_out[3] = {4, 1, 1};
  for (int l = 0; l < 3; ++l) log_b_head->push_back(make_conv(lb_src[l], lb_out[l], 3));
  // Convex upsampling weights of 1/8→1/4, 1/4→1/2, 1/2→1, predicted on the coarse side
  // (9 weights × 4 sub-pixels, 1×1 convolutions over features that already see 3×3 and more).
  const int mask_src[3] = {fc[2], fc[1], fc[0]};
  for (int i = 0; i < 3; ++i) mask_head->push_back(make_conv(mask_src[i], 36, 1));
  register_module("down", down);
  register_module("up", up);
  register_module("cond_proj", cond_proj);
  register_module("log_b_head", log_b_head);
  register_module("mask_head", mask_head);
}

ImageFeatures FeatureNetImpl::forward(const torch::Tensor& gray) {
  std::vector<torch::Tensor> d;  // 1/2 ... 1/32
  // Centred and scaled to about unit spread (the features' scale follows the input's: no
  // normalisation layers).
  torch::Tensor x = (gray - 0.5) * kInputScale;
  for (auto& m : *down) {
    x = torch::relu(m->as<nn::Conv2d>()->forward(x));
    d.push_back(x);
  }
  std::vector<torch::Tensor> u;  // 1/16, 1/8, 1/4, 1/2
  const torch::Tensor skips[4] = {d[3], d[2], d[1], d[0]};
  for (int i = 0; i < 4; ++i) {
    x = torch::relu(up[i]->as<nn::Conv2d>()->forward(torch::cat({upsample2_bilinear(x), skips[i]}, 1)));
    u.push_back(x);
  }
  ImageFeatures f;
  const torch::Tensor cond_src[3] = {d[4], u[0], u[1]};
  for (int i = 0; i < 3; ++i) f.cond.push_back(torch::relu(cond_proj[i]->as<nn::Conv2d>()->forward(cond_src[i])));
  f.enc = {u[2], u[1], u[0], d[4]};
  const torch::Tensor lb_src[3] = {u[3], u[3], u[2]};
  for (int l = 0; l < levels; ++l) {
    torch::Tensor lb = log_b_head[l]->as<nn::Conv2d>()->forward(lb_src[l]);
    if (l == 0) lb = torch::pixel_shuffle(lb, 2);
    // Bounded log b keeps the Laplace NLL from diverging on pixels the net is sure about.
    f.log_b.push_back(torch::clamp(lb, -8.0, 2.0));
  }
  const torch::Tensor mask_src[3] = {u[1], u[2], u[3]};
  for (int i = 0; i < 3; ++i) {
    const torch::Tensor m = torch::pixel_shuffle(mask_head[i]->as<nn::Conv2d>()->forward(mask_src[i]), 2);
    f.up_mask.push_back(torch::softmax(m, 1).contiguous());
  }
  return f;
}

}  // namespace df::net
