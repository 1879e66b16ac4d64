#pragma once
// The dense photometric factor (paper section III-A, DESIGN.md section 5) on keys (T_i, c_i, T_j):
// over every pixel x of keyframe i at one pyramid level,
//   r(x) = I_i(x) − I_j(ω_ji(x)),   ω_ji(x) = π_j(T_ji · π_i⁻¹(x, d_i(x))),   T_ji = T_jw · T_wi,
// with d_i decoded from c_i (factors/keyframe.h), I_j sampled bilinearly, and the error
//   e = Σₓ wₓ · ρ_Huber(r(x)) / σ²    [intensity², σ and the Huber threshold from PhotometricOptions],
// wₓ the optional fixed uncertainty weight (b̄/bₓ)^n (docs/factors.md). Pixels whose proximity is
// invalid, whose point is behind camera j, or whose warp leaves j's interpolation domain are skipped.
// linearize() accumulates H = Σ w ρ'(r)/r · aaᵀ/σ² and g = Σ w ρ'(r) a/σ² (a = ∂r/∂δ) directly, on
// PhotometricOptions::threads threads; nothing per pixel is kept (docs/factors.md). The code variable
// must have the keyframe's code size (std::invalid_argument otherwise).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "factors/factor_options.h"
#include "factors/keyframe.h"
#include "graph/factor.h"

namespace df {

class PhotometricFactor : public Factor {
 public:
  /// `i` must have depth at `level`; `j` needs images only (a one-way frame may be j). Both must
  /// have `level`, and the same code size is read from `i`.
  PhotometricFactor(Key pose_i, Key code_i, Key pose_j, std::shared_ptr<const Keyframe> i,
                    std::shared_ptr<const Keyframe> j, int level, const PhotometricOptions& options = {});

  LinearFactor linearize(const Values& values) const override;
  double error(const Values& values) const override;

  /// The whitened residuals √wₓ·r(x)/σ of every pixel of i's level (row-major, 0 where skipped or
  /// not among the used pixels), in
  /// double precision; without the robust kernel (for derivative tests: H = JᵀJ of these where
  /// every residual is inside the Huber threshold).
  Eigen::VectorXd whitened_residuals(const Values& values) const;
  /// Pixels that contribute at `values`.
  int valid_pixels(const Values& values) const;

  /// The same factor without the pixels of i that are occluded in j at `values` (the poses) and
  /// `code_j` (j's code): those whose point q = T_ji·P lies deeper than (1 + occlusion_tolerance)
  /// times j's depth where it lands, j's depth taken as the smallest decoded depth of the 2×2
  /// stencil (conservative at depth edges, where residuals are unreliable anyway). Pixels where j's
  /// depth is invalid stay. The mask is fixed, so error() and linearize() stay smooth functions of
  /// the variables. It applies to the pixels this factor uses, so the owner refreshes a mask by
  /// masking a newly built factor (as the slam graph builder does at each level). Without depth in
  /// j: a copy.
  std::shared_ptr<PhotometricFactor> without_occluded(const Values& values, const Eigen::VectorXd& code_j) const;
  /// Pixels left out by without_occluded() (0 for a factor built by the constructor).
  int occluded_pixels() const { return occluded_; }

  int level() const { return level_; }
  int code_size() const { return i_->code_size(); }
  const PhotometricOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Keyframe> i_, j_;
  int level_;
  PhotometricOptions options_;
  std::vector<float> weights_;  ///< per-pixel uncertainty weight; empty: all 1
  bool every_pixel_ = true;     ///< false: only pixels_ are used
  /// The pixels used (pixel_share < 1: i's selection, shared; occlusions masked: this factor's own).
  std::shared_ptr<const std::vector<int>> pixels_;
  int occluded_ = 0;

  /// A copy of `base` that uses `pixels` (its pixel selection and weights are not computed again).
  PhotometricFactor(const PhotometricFactor& base, std::vector<int> pixels, int occluded);

  int used_pixels() const { return every_pixel_ ? i_->level(level_).width() * i_->level(level_).height() : int(pixels_->size()); }
  int pixel(int k) const { return every_pixel_ ? k : (*pixels_)[std::size_t(k)]; }
};

}  // namespace df
