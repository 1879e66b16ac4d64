#include "net/losses.h"

namespace df::net {
namespace F = torch::nn::functional;

LevelTargets make_level_targets(const torch::Tensor& proximity, const torch::Tensor& mask, int levels) {
  LevelTargets t;
  t.proximity.push_back(proximity * mask);
  t.mask.push_back(mask);
  for (int l = 1; l < levels; ++l) {
    const auto opt = F::AvgPool2dFuncOptions(2);
    torch::Tensor m = F::avg_pool2d(t.mask.back(), opt);
    torch::Tensor s = F::avg_pool2d(t.proximity.back() * t.mask.back(), opt);
    torch::Tensor valid = (m > 0).to(torch::kFloat);
    t.proximity.push_back(s / m.clamp_min(1e-6) * valid);
    t.mask.push_back(valid);
  }
  return t;
}

namespace {
torch::Tensor masked_mean(const torch::Tensor& v, const torch::Tensor& m) {
  return (v * m).sum() / m.sum().clamp_min(1.0);
}
}  // namespace

torch::Tensor laplace_nll(const std::vector<torch::Tensor>& pred, const std::vector<torch::Tensor>& log_b,
                          const LevelTargets& t) {
  torch::Tensor loss = torch::zeros({}, pred[0].options());
  for (std::size_t l = 0; l < pred.size(); ++l)
    loss = loss + masked_mean((pred[l] - t.proximity[l]).abs() * torch::exp(-log_b[l]) + log_b[l], t.mask[l]);
  return loss;
}

torch::Tensor masked_l1(const std::vector<torch::Tensor>& pred, const LevelTargets& t) {
  torch::Tensor loss = torch::zeros({}, pred[0].options());
  for (std::size_t l = 0; l < pred.size(); ++l) loss = loss + masked_mean((pred[l] - t.proximity[l]).abs(), t.mask[l]);
  return loss;
}

torch::Tensor kl_to_standard_normal(const torch::Tensor& mu, const torch::Tensor& logvar) {
  return (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp())).sum(1).mean();
}

}  // namespace df::net
