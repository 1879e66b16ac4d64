#pragma once
// Accumulation of a dense factor's Gauss–Newton system H = Σ aₓ aₓᵀ, g = Σ aₓ bₓ straight from
// per-residual rows (aₓ = √wₓ ∂rₓ/∂δ, bₓ = √wₓ rₓ), without a list of per-pixel Jacobians: each
// thread gathers up to `block` rows as the columns of a dim × block float matrix A and adds A·Aᵀ
// with one symmetric rank update (Eigen's vectorised kernel), then folds the block into a double
// accumulator so that tens of thousands of pixels lose no precision. Threads take fixed ranges
// (static schedule) and are reduced in thread order, so a result depends on the thread count only.
#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace df {

struct DenseSystem {
  Eigen::MatrixXd H;  ///< dim × dim, symmetric
  Eigen::VectorXd g;
  double error = 0;
  int used = 0;  ///< residuals that contributed
};

/// Calls `row(i, a, &b, &error)` for every i in [0, count): it returns false to skip i, otherwise
/// writes the dim entries of aᵢ to `a` and bᵢ to b and adds its error term to `error` (double).
/// Must be compiled with OpenMP (src/factors links it privately; this header is for its .cpp files).
template <typename RowFn>
DenseSystem accumulate_dense(int count, int dim, int threads, int block, RowFn&& row) {
  threads = std::max(1, threads);
  block = std::max(1, block);
  std::vector<DenseSystem> parts(threads);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    Eigen::MatrixXf A(dim, block), Hf(dim, dim);
    Eigen::VectorXf b(block);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dim, dim);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(dim);
    double error = 0;
    int used = 0, n = 0;
    const auto flush = [&] {
      if (n == 0) return;
      Hf.setZero();
      Hf.selfadjointView<Eigen::Lower>().rankUpdate(A.leftCols(n));
      H.triangularView<Eigen::Lower>() += Hf.cast<double>();
      g += (A.leftCols(n) * b.head(n)).cast<double>();
      used += n;
      n = 0;
    };
#pragma omp for schedule(static)
    for (int i = 0; i < count; ++i) {
      if (!row(i, A.col(n).data(), &b[n], &error)) continue;
      if (++n == block) flush();
    }
    flush();
    DenseSystem& part = parts[omp_get_thread_num()];
    part.H = std::move(H);
    part.g = std::move(g);
    part.error = error;
    part.used = used;
  }
  DenseSystem out;
  out.H = Eigen::MatrixXd::Zero(dim, dim);
  out.g = Eigen::VectorXd::Zero(dim);
  for (const DenseSystem& part : parts) {
    if (part.H.size() == 0) continue;  // a thread the runtime did not start
    out.H.triangularView<Eigen::Lower>() += part.H;
    out.g += part.g;
    out.error += part.error;
    out.used += part.used;
  }
  out.H = out.H.selfadjointView<Eigen::Lower>();
  return out;
}

}  // namespace df
