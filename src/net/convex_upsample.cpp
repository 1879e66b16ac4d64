#include <algorithm>

#include "net/model.h"

namespace df::net {
namespace F = torch::nn::functional;

torch::Tensor convex_upsample(const torch::Tensor& coarse, const torch::Tensor& mask) {
  // RAFT-style: 3×3 neighbourhoods of every coarse pixel (replicate border so a constant map stays
  // constant), each fine pixel (2y+a, 2x+b) weighting its parent (y, x)'s neighbourhood.
  const auto n = coarse.size(0), k = coarse.size(1), h = coarse.size(2), w = coarse.size(3);
  const torch::Tensor padded = F::pad(coarse, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReplicate));
  const torch::Tensor neigh = F::unfold(padded, F::UnfoldFuncOptions({3, 3})).view({n, k, 9, h, 1, w, 1});
  const torch::Tensor m = mask.view({mask.size(0), 1, 9, h, 2, w, 2});
  return (m * neigh).sum(2).view({n, k, 2 * h, 2 * w});
}

namespace {
template <int kFixed>
void upsample_impl(const float* j, const float* p0, int h, int w, int c_runtime, const float* mask, float* fine_j,
                   float* fine_p0, int threads) {
  const int c = kFixed > 0 ? kFixed : c_runtime;
  const int W = 2 * w, H = 2 * h;
  const std::size_t plane = static_cast<std::size_t>(W) * H;
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
  for (int Y = 0; Y < H; ++Y) {
    const int y = Y / 2;
    const int rows[3] = {std::max(y - 1, 0), y, std::min(y + 1, h - 1)};
    for (int X = 0; X < W; ++X) {
      const int x = X / 2;
      const int cols[3] = {std::max(x - 1, 0), x, std::min(x + 1, w - 1)};
      const std::size_t pix = static_cast<std::size_t>(Y) * W + X;
      float* out = fine_j + pix * c;
      for (int k = 0; k < c; ++k) out[k] = 0.f;
      float p = 0.f;
      for (int dy = 0; dy < 3; ++dy)
        for (int dx = 0; dx < 3; ++dx) {
          const float wt = mask[(dy * 3 + dx) * plane + pix];
          const std::size_t src = static_cast<std::size_t>(rows[dy]) * w + cols[dx];
          const float* in = j + src * c;
          for (int k = 0; k < c; ++k) out[k] += wt * in[k];  // contiguous: vectorised by the compiler
          p += wt * p0[src];
        }
      fine_p0[pix] = p;
    }
  }
}
}  // namespace

void convex_upsample_jacobian(const float* j, const float* p0, int h, int w, int c, const float* mask, float* fine_j,
                              float* fine_p0, int threads) {
  if (c == 32)
    upsample_impl<32>(j, p0, h, w, c, mask, fine_j, fine_p0, threads);
  else
    upsample_impl<0>(j, p0, h, w, c, mask, fine_j, fine_p0, threads);
}

}  // namespace df::net
