#include "factors/geometric_factor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/robust_kernel.h"
#include "core/interpolation.h"
#include "factors/dense_accumulator.h"
#include "factors/depth_warp.h"
#include "factors/relative_pose.h"

namespace df {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

template <typename S>
struct GeometricSetup {
  using V3 = Eigen::Matrix<S, 3, 1>;
  using Code = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  const KeyframeLevel& li;
  const KeyframeLevel& lj;
  DepthWarp<S> warp;
  Code code_i, code_j;
  int C;

  GeometricSetup(const Keyframe& i, const Keyframe& j, int level, const Values& values, const std::vector<Key>& keys)
      : li(i.level(level)),
        lj(j.level(level)),
        warp(values.pose(keys[2]).inverse() * values.pose(keys[0]), li.camera, lj.camera, i.avg_depth()),
        code_i(values.vector(keys[1]).cast<S>()),
        code_j(values.vector(keys[3]).cast<S>()),
        C(i.code_size()) {
    if (code_i.size() != C || code_j.size() != C)
      throw std::invalid_argument("GeometricFactor: code variable size differs from the keyframes'");
  }

  /// r at pixel index idx; with `jac` (size 12 + 2C), also ∂r/∂δ times `scale` (set later).
  bool residual(int idx, typename DepthWarp<S>::Point* pt, S* r, Eigen::Matrix<S, 3, 1>* gq, S* pj,
                BilinearStencil<S>* stencil_out) const {
    const int w = li.width();
    const int x = idx % w, y = idx / w;
    const S p = decode_proximity<S>(li.p0.data()[idx], li.jacobian(idx, C), code_i, C);
    if (!warp.warp(S(x), S(y), p, pt)) return false;
    if (!in_interpolation_domain(lj.width(), lj.height(), pt->u, pt->v)) return false;
    const BilinearStencil<S> st(lj.width(), lj.height(), pt->u, pt->v);
    const int wj = lj.width();
    const int corner[4] = {st.y0 * wj + st.x0, st.y0 * wj + st.x0 + 1, (st.y0 + 1) * wj + st.x0,
                           (st.y0 + 1) * wj + st.x0 + 1};
    S pc[4];
    for (int k = 0; k < 4; ++k) {
      pc[k] = decode_proximity<S>(lj.p0.data()[corner[k]], lj.jacobian(corner[k], C), code_j, C);
      if (!valid_proximity(pc[k])) return false;
    }
    const Eigen::Matrix<S, 3, 1> pbar = st.interpolate(pc);
    if (!valid_proximity(pbar[0])) return false;
    const S a = warp.a;
    *r = pt->q.z() - proximity_to_depth(pbar[0], a);
    if (gq != nullptr) {
      // ∂r/∂q = e_z − ∂d_j/∂x̂ · ∂x̂/∂q, ∂d_j/∂x̂ = (−a/p̄²) ∇p̄.
      const S dd = depth_derivative(pbar[0], a);
      *gq = warp.through_projection(*pt, -dd * pbar[1], -dd * pbar[2]);
      (*gq)[2] += S(1);
      *pj = pbar[0];
      *stencil_out = st;
    }
    return true;
  }
};

}  // namespace

GeometricFactor::GeometricFactor(Key pose_i, Key code_i, Key pose_j, Key code_j, std::shared_ptr<const Keyframe> i,
                                 std::shared_ptr<const Keyframe> j, int level, const GeometricOptions& options,
                                 std::uint64_t epoch)
    : Factor({pose_i, code_i, pose_j, code_j}),
      i_(std::move(i)),
      j_(std::move(j)),
      level_(level),
      options_(options),
      epoch_(epoch) {
  if (!i_ || !j_) throw std::invalid_argument("GeometricFactor: null keyframe");
  if (level < 0 || level >= i_->num_levels() || level >= j_->num_levels())
    throw std::invalid_argument("GeometricFactor: level " + std::to_string(level) + " missing");
  if (!i_->has_depth() || !j_->has_depth()) throw std::invalid_argument("GeometricFactor: keyframes need depth");
  if (i_->code_size() != j_->code_size()) throw std::invalid_argument("GeometricFactor: code sizes differ");
  if (i_->avg_depth() != j_->avg_depth()) throw std::invalid_argument("GeometricFactor: avg_depth differs");
  if (options_.samples < 1) throw std::invalid_argument("GeometricFactor: samples must be >= 1");
}

std::shared_ptr<GeometricFactor> GeometricFactor::resampled() const {
  const std::vector<Key>& k = keys();
  return std::make_shared<GeometricFactor>(k[0], k[1], k[2], k[3], i_, j_, level_, options_, epoch_ + 1);
}

std::vector<int> GeometricFactor::sample_of(std::uint64_t epoch) const {
  const KeyframeLevel& li = i_->level(level_);
  const std::uint64_t n = std::uint64_t(li.width()) * li.height();
  const std::uint64_t base = splitmix64(splitmix64(std::uint64_t(options_.seed)) ^ (epoch * 0xD1B54A32D192ED03ull));
  std::vector<int> out(options_.samples);
  for (int k = 0; k < options_.samples; ++k) out[k] = int(splitmix64(base + std::uint64_t(k)) % n);
  return out;
}

LinearFactor GeometricFactor::linearize(const Values& values) const {
  LinearFactor lf = zero_linear_factor(values);
  const std::vector<int> sample = sample_of(epoch_);
  const GeometricSetup<float> s(*i_, *j_, level_, values, keys());
  const int C = s.C;
  const HuberKernel huber{options_.huber_delta};
  const float inv_var = float(1.0 / (options_.sigma * options_.sigma));
  const DenseSystem sys =
      accumulate_dense(int(sample.size()), 6 + 2 * C, options_.threads, options_.block_size,
                       [&](int k, float* a, float* b, double* error) {
                         DepthWarp<float>::Point pt;
                         float r, pj;
                         Eigen::Vector3f gq;
                         BilinearStencil<float> st(2, 2, 0.f, 0.f);
                         if (!s.residual(sample[k], &pt, &r, &gq, &pj, &st)) return false;
                         *error += double(inv_var) * huber.loss(double(r));
                         const float scale = std::sqrt(inv_var * huber.weight(r));
                         // Reduced layout (ξ_i, c_i, c_j); ξ_j follows from ξ_i (relative_pose.h).
                         s.warp.write_jacobian(pt, gq, s.li.jacobian(sample[k], C), C, scale, a, a + 6, nullptr);
                         // ∂r/∂c_j = −∂d_j/∂p̄ · Σ w_k J_j(x_k) = (a/p̄²) Σ w_k J_j(x_k).
                         const Eigen::Vector4f wk = st.weights();
                         const int wj = s.lj.width();
                         const int corner[4] = {st.y0 * wj + st.x0, st.y0 * wj + st.x0 + 1, (st.y0 + 1) * wj + st.x0,
                                                (st.y0 + 1) * wj + st.x0 + 1};
                         const float c = -scale * depth_derivative(pj, s.warp.a);
                         Eigen::Map<Eigen::VectorXf> code_j(a + 6 + C, C);
                         code_j.setZero();
                         for (int q = 0; q < 4; ++q)
                           code_j += (c * wk[q]) * Eigen::Map<const Eigen::VectorXf>(s.lj.jacobian(corner[q], C), C);
                         *b = scale * r;
                         return true;
                       });
  // Reduced (ξ_i, c_i, c_j) → full (ξ_i, c_i, ξ_j, c_j).
  std::vector<int> cols(6 + 2 * C);
  for (int k = 0; k < 6 + C; ++k) cols[k] = k;
  for (int k = 0; k < C; ++k) cols[6 + C + k] = 12 + C + k;
  const SE3d T_ij = values.pose(keys()[0]).inverse() * values.pose(keys()[2]);
  const Eigen::MatrixXd M = relative_pose_expansion(T_ij, 12 + 2 * C, cols, 0, 6 + C);
  lf.H.noalias() = M * sys.H * M.transpose();
  lf.g.noalias() = M * sys.g;
  lf.error = sys.error;
  return lf;
}

double GeometricFactor::error(const Values& values) const {
  const std::vector<int> sample = sample_of(epoch_);
  const GeometricSetup<double> s(*i_, *j_, level_, values, keys());
  const HuberKernel huber{options_.huber_delta};
  const double inv_var = 1.0 / (options_.sigma * options_.sigma);
  double error = 0;
  for (int idx : sample) {
    DepthWarp<double>::Point pt;
    double r;
    if (s.residual(idx, &pt, &r, nullptr, nullptr, nullptr)) error += inv_var * huber.loss(r);
  }
  return error;
}

Eigen::VectorXd GeometricFactor::whitened_residuals(const Values& values) const {
  const std::vector<int> sample = sample_of(epoch_);
  const GeometricSetup<double> s(*i_, *j_, level_, values, keys());
  Eigen::VectorXd out = Eigen::VectorXd::Zero(int(sample.size()));
  for (std::size_t k = 0; k < sample.size(); ++k) {
    DepthWarp<double>::Point pt;
    double r;
    if (s.residual(sample[k], &pt, &r, nullptr, nullptr, nullptr)) out[int(k)] = r / options_.sigma;
  }
  return out;
}

}  // namespace df
