#pragma once
// The depth-code network (DESIGN.md section 4), internal to src/net: this header includes torch
// and must never be included from a public net header. One source file per part:
// feature_net.cpp, depth_decoder.cpp, code_encoders.cpp, convex_upsample.cpp, depth_code_model.cpp.
//
// Shapes: the input is B×1×H×W grayscale in [0, 1]; proximity outputs are B×1×(H/2^l)×(W/2^l) for
// levels l = 0, 1, 2; codes are B×C.
#include <torch/torch.h>

#include <vector>

#include "net/net_config.h"

namespace df::net {

/// What the feature U-Net gives the depth path (computed once per image).
struct ImageFeatures {
  std::vector<torch::Tensor> cond;     ///< decoder conditioning at 1/32, 1/16, 1/8 (decoder widths)
  std::vector<torch::Tensor> enc;      ///< encoder-side features at 1/4, 1/8, 1/16, 1/32
  std::vector<torch::Tensor> log_b;    ///< log Laplace scale per level 0..levels-1 (B×1×h×w)
  /// Convex upsampling weights, softmaxed over the 9 channels, at the fine resolution of each step:
  /// [0] 1/8→1/4, [1] 1/4→1/2, [2] 1/2→1 (B×9×h×w).
  std::vector<torch::Tensor> up_mask;
};

/// Grayscale U-Net: features at every scale the depth path uses, the uncertainty and the
/// convex-upsampling weights. Any non-linearity is allowed here (it is not on the code path).
struct FeatureNetImpl : torch::nn::Module {
  explicit FeatureNetImpl(const NetConfig& c);
  ImageFeatures forward(const torch::Tensor& gray);
  int levels;
  torch::nn::ModuleList down, up, cond_proj, log_b_head, mask_head;
};
TORCH_MODULE(FeatureNet);

/// Linear-in-the-code decoder. Each block, at 1/32, 1/16 and 1/8 resolution, computes
///   y = W_x * x + W_p · (x ⊙ g) [+ W_g * g + bias]
/// with g the image conditioning at that scale (W_x, W_g 3×3, W_p 1×1): the first two terms are
/// linear in x, the bracket is the constant that belongs to P0. Between blocks: bilinear ×2
/// (linear). A 1×1 head of the same form gives proximity at 1/8; the output levels (1/4, 1/2, 1)
/// come from convex upsampling (weights from the image, summing to 1), so the output is affine in
/// the code: P(c) = P0 + J·c.
struct DepthDecoderImpl : torch::nn::Module {
  explicit DepthDecoderImpl(const NetConfig& c);
  /// Proximity at 1/8 for codes `code` (N×C). `with_constant` adds the P0 terms; without it the
  /// result is the linear part J·code. Image features have batch 1 (broadcast over N) or N.
  torch::Tensor coarse(const torch::Tensor& code, const ImageFeatures& f, bool with_constant);
  /// Proximity per output level (0 = full resolution), through coarse() and convex upsampling.
  std::vector<torch::Tensor> forward(const torch::Tensor& code, const ImageFeatures& f, bool with_constant);
  int code_size, levels, grid_w, grid_h;
  torch::nn::Linear fc{nullptr};
  torch::nn::ModuleList w_x, w_p, w_g;
  torch::nn::Conv2d head_x{nullptr}, head_p{nullptr}, head_g{nullptr};
};
TORCH_MODULE(DepthDecoder);

/// Convex upsampling ×2: each fine pixel is a convex combination of the 3×3 coarse neighbours of
/// its parent (replicate border), with weights `mask` (B×9×2h×2w, summing to 1, neighbour
/// k = 3·(dy+1) + (dx+1)). Linear in `coarse` (N×K×h×w; mask batch 1 or N).
torch::Tensor convex_upsample(const torch::Tensor& coarse, const torch::Tensor& mask);

/// The same operation at inference on the Jacobian and P0 together: `j` is row-major (h·w)×c
/// (each pixel's c code columns contiguous), `p0` is h×w, `mask` 9×(2h)×(2w); the outputs
/// `fine_j` ((2h·2w)×c) and `fine_p0` (2h×2w) are written. A plain vectorised loop, specialised
/// for c = 32: the generic torch ops materialise 9 shifted copies of the whole basis.
void convex_upsample_jacobian(const float* j, const float* p0, int h, int w, int c, const float* mask, float* fine_j,
                              float* fine_p0, int threads);

/// Training-only depth encoder: proximity at 1/4 with the encoder features at each scale → code
/// mean and log-variance.
struct DepthEncoderImpl : torch::nn::Module {
  explicit DepthEncoderImpl(const NetConfig& c);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& proximity, const ImageFeatures& f);
  torch::nn::ModuleList convs;
  torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(DepthEncoder);

/// Code predictor: image features → code mean and log-variance (the single-image prediction).
struct CodePredictorImpl : torch::nn::Module {
  explicit CodePredictorImpl(const NetConfig& c);
  std::pair<torch::Tensor, torch::Tensor> forward(const ImageFeatures& f);
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(CodePredictor);

/// The whole conditional VAE.
struct DepthCodeModelImpl : torch::nn::Module {
  explicit DepthCodeModelImpl(const NetConfig& c);
  NetConfig config;
  FeatureNet features{nullptr};
  DepthEncoder encoder{nullptr};
  DepthDecoder decoder{nullptr};
  CodePredictor predictor{nullptr};
};
TORCH_MODULE(DepthCodeModel);

/// Small building blocks shared by the parts.
torch::nn::Conv2d make_conv(int in, int out, int k, int stride = 1, bool bias = true);
torch::Tensor upsample2_bilinear(const torch::Tensor& x);

}  // namespace df::net
