#pragma once
// Training losses (DESIGN.md section 4), internal (torch). All per-pixel terms are means over
// the pixels with ground truth (mask = 1); pixels without depth contribute nothing.
#include <torch/torch.h>

#include <vector>

namespace df::net {

/// Ground-truth proximity and validity at each output level: level 0 as given, coarser levels by
/// masked 2×2 averaging (a coarse pixel is valid when any of its fine pixels is).
struct LevelTargets {
  std::vector<torch::Tensor> proximity, mask;  ///< B×1×h×w each
};
LevelTargets make_level_targets(const torch::Tensor& proximity, const torch::Tensor& mask, int levels);

/// Σ_levels mean_valid(|P − P̂| / b + log b): Laplace negative log-likelihood (up to a constant).
torch::Tensor laplace_nll(const std::vector<torch::Tensor>& pred, const std::vector<torch::Tensor>& log_b,
                          const LevelTargets& t);
/// Σ_levels mean_valid |P − P̂|.
torch::Tensor masked_l1(const std::vector<torch::Tensor>& pred, const LevelTargets& t);
/// KL(N(μ, diag e^logvar) ‖ N(0, I)), summed over the code, averaged over the batch.
torch::Tensor kl_to_standard_normal(const torch::Tensor& mu, const torch::Tensor& logvar);

}  // namespace df::net
