#include "net/model.h"

namespace df::net {
namespace nn = torch::nn;

namespace {
constexpr double kHeadInitGain = 0.1;
}  // namespace

DepthDecoderImpl::DepthDecoderImpl(const NetConfig& c)
    : code_size(c.code_size), levels(c.levels), grid_w(c.width / 32), grid_h(c.height / 32) {
  const auto& dc = c.decoder_channels;
  fc = register_module("fc", nn::Linear(nn::LinearOptions(c.code_size, dc[0] * grid_w * grid_h).bias(false)));
  for (int i = 0; i < 3; ++i) {
    const int out = i + 1 < 3 ? dc[i + 1] : dc[2];
    w_x->push_back(make_conv(dc[i], out, 3, 1, false));
    w_p->push_back(make_conv(dc[i], out, 1, 1, false));
    w_g->push_back(make_conv(dc[i], out, 3, 1, true));
  }
  head_x = register_module("head_x", make_conv(dc[2], 1, 1, 1, false));
  head_p = register_module("head_p", make_conv(dc[2], 1, 1, 1, false));
  head_g = register_module("head_g", make_conv(dc[2], 1, 1, 1, true));
  register_module("w_x", w_x);
  register_module("w_p", w_p);
  register_module("w_g", w_g);
  // Start near p = 0.5 (d = a): the constant head's bias is the P0 offset. The heads are scaled so
  // that, at initialisation, a unit code changes the proximity by about 0.1 and P0 varies by a
  // similar amount: far smaller and training sat at a saddle (code and Jacobian both near zero),
  // far larger and the decoded proximity leaves (0, 1) everywhere (docs/net.md).
  torch::NoGradGuard ng;
  head_g->bias.fill_(0.5);
  head_x->weight.mul_(kHeadInitGain);
  head_p->weight.mul_(kHeadInitGain);
  head_g->weight.mul_(kHeadInitGain);
}

torch::Tensor DepthDecoderImpl::coarse(const torch::Tensor& code, const ImageFeatures& f, bool with_constant) {
  // One affine recursion: with the constant terms it is P(c); without them the linear part J·c.
  // Every operation on x is linear (convolutions without bias, products with image-only g,
  // bilinear upsampling), so no activation ever touches the code.
  const auto n = code.size(0);
  torch::Tensor x = fc->forward(code).view({n, -1, grid_h, grid_w});
  for (int i = 0; i < 3; ++i) {
    const torch::Tensor& g = f.cond[i];
    torch::Tensor y = w_x[i]->as<nn::Conv2d>()->forward(x) + w_p[i]->as<nn::Conv2d>()->forward(x * g);
    if (with_constant) y = y + w_g[i]->as<nn::Conv2d>()->forward(g);
    x = i < 2 ? upsample2_bilinear(y) : y;
  }
  const torch::Tensor& g = f.cond[2];
  torch::Tensor p = head_x->forward(x) + head_p->forward(x * g);
  if (with_constant) p = p + head_g->forward(g);
  return p;
}

std::vector<torch::Tensor> DepthDecoderImpl::forward(const torch::Tensor& code, const ImageFeatures& f,
                                                     bool with_constant) {
  torch::Tensor p = coarse(code, f, with_constant);
  std::vector<torch::Tensor> fine;  // 1/4, 1/2, 1
  for (int i = 0; i < 3; ++i) {
    p = convex_upsample(p, f.up_mask[i]);
    fine.push_back(p);
  }
  // Levels count from full resolution: out[l] is 1/2^l.
  std::vector<torch::Tensor> out(levels);
  for (int l = 0; l < levels; ++l) out[l] = fine[2 - l];
  return out;
}

}  // namespace df::net
