#include "factors/photometric_factor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/robust_kernel.h"
#include "core/interpolation.h"
#include "factors/dense_accumulator.h"
#include "factors/depth_warp.h"
#include "factors/relative_pose.h"

namespace df {
namespace {

/// Everything one evaluation needs, at one set of values.
template <typename S>
struct PhotometricSetup {
  const KeyframeLevel& li;
  const KeyframeLevel& lj;
  DepthWarp<S> warp;
  Eigen::Matrix<S, Eigen::Dynamic, 1> code;
  int C;
  bool exact_gradient;
  const double* decoded = nullptr;  ///< i's proximity at `code` per pixel, when decoded beforehand

  PhotometricSetup(const Keyframe& i, const Keyframe& j, int level, const Values& values, const std::vector<Key>& keys,
                   bool exact)
      : li(i.level(level)),
        lj(j.level(level)),
        warp(values.pose(keys[2]).inverse() * values.pose(keys[0]), li.camera, lj.camera, i.avg_depth()),
        code(values.vector(keys[1]).cast<S>()),
        C(i.code_size()),
        exact_gradient(exact) {
    if (code.size() != C)
      throw std::invalid_argument("PhotometricFactor: code variable size differs from the keyframe's");
  }

  /// r(x) at pixel index idx; with gu, gv also ∂I_j/∂x̂. False where the pixel is skipped.
  bool residual(int idx, typename DepthWarp<S>::Point* pt, S* r, S* gu, S* gv) const {
    const int w = li.width();
    const int x = idx % w, y = idx / w;
    const S p = decoded ? S(decoded[idx]) : decode_proximity<S>(li.p0.data()[idx], li.jacobian(idx, C), code, C);
    if (!warp.warp(S(x), S(y), p, pt)) return false;
    if (!in_interpolation_domain(lj.width(), lj.height(), pt->u, pt->v)) return false;
    if (gu == nullptr) {
      *r = S(li.image.data()[idx]) - bilinear(lj.image, pt->u, pt->v);
      return true;
    }
    const Eigen::Matrix<S, 3, 1> s = exact_gradient ? bilinear_with_gradient(lj.image, pt->u, pt->v)
                                                    : bilinear3(lj.image, lj.gx, lj.gy, pt->u, pt->v);
    *r = S(li.image.data()[idx]) - s[0];
    *gu = s[1];
    *gv = s[2];
    return true;
  }

  /// Starts loading pixel idx's code Jacobian row (C floats, two cache lines at C = 32): the
  /// selected pixels are scattered, so the hardware prefetcher misses their rows, and reading them
  /// is most of the time of linearize(). (error() reads a shared decode instead, proximity_cache.h.)
  void prefetch_jacobian(int idx) const {
    const char* row = reinterpret_cast<const char*>(li.jacobian(idx, C));
    for (int b = 0; b < C * int(sizeof(float)); b += 64) __builtin_prefetch(row + b);
  }
};

/// Pixels ahead of the current one whose code Jacobian rows are prefetched.
constexpr int kPrefetchAhead = 8;

}  // namespace

PhotometricFactor::PhotometricFactor(Key pose_i, Key code_i, Key pose_j, std::shared_ptr<const Keyframe> i,
                                     std::shared_ptr<const Keyframe> j, int level, const PhotometricOptions& options)
    : Factor({pose_i, code_i, pose_j}), i_(std::move(i)), j_(std::move(j)), level_(level), options_(options) {
  if (!i_ || !j_) throw std::invalid_argument("PhotometricFactor: null keyframe");
  if (level < 0 || level >= i_->num_levels() || level >= j_->num_levels())
    throw std::invalid_argument("PhotometricFactor: level " + std::to_string(level) + " missing");
  if (!i_->has_depth()) throw std::invalid_argument("PhotometricFactor: keyframe i has no depth");
  const KeyframeLevel& li = i_->level(level);
  if (options_.pixel_share < 1) {
    pixels_ = i_->strongest_pixels(level, options_.pixel_share);  // largest |∇I_i|, memory order
    every_pixel_ = false;
  }
  if (options_.uncertainty_power > 0 && li.has_uncertainty()) {
    // Relative confidence (b̄/b)^n with b̄ the geometric mean of b over the level: fixed per pixel,
    // so error() stays a function of the variables alone and its gradient is exact.
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < li.log_b.size(); ++k)
      if (std::isfinite(li.log_b.data()[k])) sum += li.log_b.data()[k], ++n;
    const double mean = n > 0 ? sum / n : 0.0;
    weights_.resize(li.log_b.size());
    for (std::size_t k = 0; k < weights_.size(); ++k) {
      const double lb = li.log_b.data()[k];
      weights_[k] =
          std::isfinite(lb)
              ? float(std::min(options_.max_uncertainty_weight, std::exp(options_.uncertainty_power * (mean - lb))))
              : 0.f;
    }
  }
}

LinearFactor PhotometricFactor::linearize(const Values& values) const {
  LinearFactor lf = zero_linear_factor(values);
  PhotometricSetup<float> s(*i_, *j_, level_, values, keys(), options_.exact_image_gradient);
  const auto proximity = i_->shared_proximity(level_, values.vector(keys()[1]), pixels_);
  s.decoded = proximity->data();
  const int C = s.C, count = used_pixels();
  const HuberKernel huber{options_.huber_delta};
  const float inv_var = float(1.0 / (options_.sigma * options_.sigma));
  const float* weights = weights_.empty() ? nullptr : weights_.data();
  const DenseSystem sys = accumulate_dense(
      count, 6 + C, options_.threads_for(count), options_.block_size, [&](int k, float* a, float* b, double* error) {
        const int idx = pixel(k);
        if (k + kPrefetchAhead < count) s.prefetch_jacobian(pixel(k + kPrefetchAhead));
        DepthWarp<float>::Point pt;
        float r, gu, gv;
        if (!s.residual(idx, &pt, &r, &gu, &gv)) return false;
        const float wx = (weights ? weights[idx] : 1.f) * inv_var;
        *error += double(wx) * huber.loss(double(r));
        const float scale = std::sqrt(wx * huber.weight(r));
        // r = I_i − I_j(x̂): ∂r/∂x̂ = −∇I_j.
        const Eigen::Vector3f gq = s.warp.through_projection(pt, -gu, -gv);
        s.warp.write_jacobian(pt, gq, s.li.jacobian(idx, C), C, scale, a, a + 6, nullptr);
        *b = scale * r;
        return true;
      });
  // Reduced (ξ_i, c_i) → full (ξ_i, c_i, ξ_j).
  std::vector<int> cols(6 + C);
  for (int k = 0; k < 6 + C; ++k) cols[k] = k;
  const SE3d T_ij = values.pose(keys()[0]).inverse() * values.pose(keys()[2]);
  const Eigen::MatrixXd M = relative_pose_expansion(T_ij, 12 + C, cols, 0, 6 + C);
  lf.H.noalias() = M * sys.H * M.transpose();
  lf.g.noalias() = M * sys.g;
  lf.error = sys.error;
  return lf;
}

double PhotometricFactor::error(const Values& values) const {
  PhotometricSetup<double> s(*i_, *j_, level_, values, keys(), options_.exact_image_gradient);
  // The factors from i evaluated at the same candidate step share one decode of i's proximity.
  const auto proximity = i_->shared_proximity(level_, values.vector(keys()[1]), pixels_);
  s.decoded = proximity->data();
  const int count = used_pixels();
  const HuberKernel huber{options_.huber_delta};
  const double inv_var = 1.0 / (options_.sigma * options_.sigma);
  double error = 0;
  const int threads = std::max(1, options_.threads_for(count));
#pragma omp parallel for num_threads(threads) if (threads > 1) reduction(+ : error) schedule(static)
  for (int k = 0; k < count; ++k) {
    const int idx = pixel(k);
    DepthWarp<double>::Point pt;
    double r;
    if (!s.residual(idx, &pt, &r, nullptr, nullptr)) continue;
    error += (weights_.empty() ? 1.0 : double(weights_[idx])) * inv_var * huber.loss(r);
  }
  return error;
}

Eigen::VectorXd PhotometricFactor::whitened_residuals(const Values& values) const {
  const PhotometricSetup<double> s(*i_, *j_, level_, values, keys(), options_.exact_image_gradient);
  const int count = s.li.width() * s.li.height();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(count);
  for (int k = 0; k < used_pixels(); ++k) {
    const int idx = pixel(k);
    DepthWarp<double>::Point pt;
    double r;
    if (!s.residual(idx, &pt, &r, nullptr, nullptr)) continue;
    out[idx] = std::sqrt(weights_.empty() ? 1.0 : double(weights_[idx])) * r / options_.sigma;
  }
  return out;
}

PhotometricFactor::PhotometricFactor(const PhotometricFactor& base, std::vector<int> pixels, int occluded)
    : Factor(base.keys()),
      i_(base.i_),
      j_(base.j_),
      level_(base.level_),
      options_(base.options_),
      weights_(base.weights_),
      every_pixel_(false),
      pixels_(std::make_shared<const std::vector<int>>(std::move(pixels))),
      occluded_(occluded) {}

std::shared_ptr<PhotometricFactor> PhotometricFactor::without_occluded(const Values& values,
                                                                     const Eigen::VectorXd& code_j) const {
  const int count = used_pixels();
  std::vector<int> kept;
  kept.reserve(static_cast<std::size_t>(count));
  if (!j_->has_depth()) {
    for (int k = 0; k < count; ++k) kept.push_back(pixel(k));
    return std::shared_ptr<PhotometricFactor>(new PhotometricFactor(*this, std::move(kept), occluded_));
  }
  if (code_j.size() != j_->code_size())
    throw std::invalid_argument("PhotometricFactor::without_occluded: code_j size differs from keyframe j's");
  const PhotometricSetup<double> s(*i_, *j_, level_, values, keys(), options_.exact_image_gradient);
  const ImageF pj = j_->proximity_image(level_, code_j);
  const double margin = 1.0 + options_.occlusion_tolerance, a = j_->avg_depth();
  const int wj = pj.width();
  for (int k = 0; k < count; ++k) {
    const int idx = pixel(k);
    DepthWarp<double>::Point pt;
    double r;
    if (s.residual(idx, &pt, &r, nullptr, nullptr)) {
      const BilinearStencil<double> st(pj.width(), pj.height(), pt.u, pt.v);
      // The nearest surface of j around x̂: the largest valid proximity of the stencil.
      double p_max = 0;
      for (int c = 0; c < 4; ++c) {
        const float p = pj.data()[(st.y0 + c / 2) * wj + st.x0 + c % 2];
        if (valid_proximity(p)) p_max = std::max(p_max, double(p));
      }
      if (p_max > 0 && pt.q.z() > margin * proximity_to_depth(p_max, a)) continue;
    }
    kept.push_back(idx);
  }
  const int occluded = occluded_ + (count - int(kept.size()));
  return std::shared_ptr<PhotometricFactor>(new PhotometricFactor(*this, std::move(kept), occluded));
}

int PhotometricFactor::valid_pixels(const Values& values) const {
  const PhotometricSetup<double> s(*i_, *j_, level_, values, keys(), options_.exact_image_gradient);
  int n = 0;
  for (int k = 0; k < used_pixels(); ++k) {
    DepthWarp<double>::Point pt;
    double r;
    n += s.residual(pixel(k), &pt, &r, nullptr, nullptr);
  }
  return n;
}

}  // namespace df
