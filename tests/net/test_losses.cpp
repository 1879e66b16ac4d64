// The training losses ignore pixels without ground truth.
#include <gtest/gtest.h>

#include "net/losses.h"

namespace df::net {
namespace {

TEST(Losses, MaskedPixelsAreIgnored) {
  torch::manual_seed(0);
  const torch::Tensor gt = torch::rand({2, 1, 16, 16});
  torch::Tensor mask = torch::ones({2, 1, 16, 16});
  mask.index_put_({torch::indexing::Slice(), torch::indexing::Slice(), torch::indexing::Slice(0, 8)}, 0.0);
  const LevelTargets t = make_level_targets(gt, mask, 2);
  torch::Tensor pred0 = gt.clone();
  // Garbage where the mask is 0 must not change anything.
  torch::Tensor pred1 = gt + (1 - mask) * 100.0;
  const auto lb = std::vector<torch::Tensor>{torch::zeros({2, 1, 16, 16}), torch::zeros({2, 1, 8, 8})};
  const auto down = [](const torch::Tensor& x) { return torch::nn::functional::avg_pool2d(x, torch::nn::functional::AvgPool2dFuncOptions(2)); };
  EXPECT_NEAR(masked_l1({pred1, down(gt)}, t).item<double>(), masked_l1({pred0, down(gt)}, t).item<double>(), 1e-6);
  EXPECT_NEAR(masked_l1({pred1, down(gt)}, t).item<double>(), 0.0, 1e-5);
  EXPECT_NEAR(laplace_nll({pred1, down(gt)}, lb, t).item<double>(), 0.0, 1e-5);
  // A real error where there is ground truth is seen.
  EXPECT_GT(masked_l1({pred0 + mask * 0.1, down(gt)}, t).item<double>(), 0.09);
}

TEST(Losses, KlIsZeroAtTheStandardNormal) {
  EXPECT_NEAR(kl_to_standard_normal(torch::zeros({3, 8}), torch::zeros({3, 8})).item<double>(), 0.0, 1e-7);
  EXPECT_GT(kl_to_standard_normal(torch::ones({3, 8}), torch::zeros({3, 8})).item<double>(), 3.9);
}

}  // namespace
}  // namespace df::net
