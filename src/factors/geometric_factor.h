#pragma once
// The sparse geometric factor (paper section III-C, DESIGN.md section 5) on keys (T_i, c_i, T_j,
// c_j): on a uniform random sample of pixels x of keyframe i at one level,
//   r(x) = [T_ji · π_i⁻¹(x, d_i(x))]_z − d_j(x̂),   x̂ = ω_ji(x)   [m],
// where d_j(x̂) converts the bilinearly interpolated proximity of j (p̄ = Σ w_k p_j(x_k, c_j) over
// the 2×2 stencil, all four valid) to depth: d_j = a(1 − p̄)/p̄. Interpolating proximity keeps
// d_j(c_j) a smooth function of the code and never blends a valid depth with an invalid one.
// Error Σ ρ_Huber(r)/σ² (GeometricOptions). Samples whose proximity is invalid in i, whose point is
// behind j, or whose warp leaves j's interpolation domain are skipped.
//
// The sample: sample k of epoch e is pixel hash(seed, e, k) mod (w·h) (with replacement). A factor
// is immutable (the solver may linearise factors in parallel): its epoch is fixed at construction.
// Resampling is an explicit step of the factor's owner, who replaces the factor by resampled() (the
// slam graph builder does so every mapping step when GeometricOptions::resample is on), so the
// solver's linear model and its exact evaluations of candidate steps always see the same sample.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "factors/factor_options.h"
#include "factors/keyframe.h"
#include "graph/factor.h"

namespace df {

class GeometricFactor : public Factor {
 public:
  /// Both keyframes need depth at `level` and the same code size.
  GeometricFactor(Key pose_i, Key code_i, Key pose_j, Key code_j, std::shared_ptr<const Keyframe> i,
                  std::shared_ptr<const Keyframe> j, int level, const GeometricOptions& options = {},
                  std::uint64_t epoch = 0);

  LinearFactor linearize(const Values& values) const override;
  double error(const Values& values) const override;

  /// r(x)/σ of every sample, 0 where skipped (no robust kernel; for tests).
  Eigen::VectorXd whitened_residuals(const Values& values) const;
  /// The pixel indices (y·w + x at the level) of this factor's sample.
  std::vector<int> sample() const { return sample_of(epoch_); }
  std::uint64_t epoch() const { return epoch_; }
  /// The same factor on the next epoch's sample.
  std::shared_ptr<GeometricFactor> resampled() const;

  int level() const { return level_; }
  const GeometricOptions& options() const { return options_; }

 private:
  std::vector<int> sample_of(std::uint64_t epoch) const;

  std::shared_ptr<const Keyframe> i_, j_;
  int level_;
  GeometricOptions options_;
  std::uint64_t epoch_;
};

}  // namespace df
