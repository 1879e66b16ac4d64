#pragma once
// The reprojection factor (paper section III-B, DESIGN.md section 5) on keys (T_i, c_i, T_j), one
// per keyframe pair, summing its keypoint matches m = (x_i, x_j) (pixels at level 0; detection,
// matching and RANSAC are src/features' job):
//   r_m = π_j(T_ji · π_i⁻¹(x_i, d_i(x_i))) − x_j   [px],
// d_i from the bilinearly interpolated proximity of i at the sub-pixel x_i (an affine function of
// c_i, precomputed per match). Error Σ_m w_m · ρ_Cauchy(‖r_m‖)/σ² with the per-match weight w_m
// (e.g. a matching score) and ReprojectionOptions' scale and σ. Matches whose proximity is
// invalid or whose point falls behind j contribute nothing.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/pinhole_camera.h"
#include "factors/factor_options.h"
#include "factors/keyframe.h"
#include "graph/factor.h"

namespace df {

struct Correspondence {
  Eigen::Vector2d x_i;  ///< [px] keypoint in i, level 0
  Eigen::Vector2d x_j;  ///< [px] matched keypoint in j, level 0 of camera_j
  double weight = 1;    ///< per-match weight ≥ 0
};

class ReprojectionFactor : public Factor {
 public:
  /// `camera_j` is j's level-0 camera. Matches outside i's interpolation domain are dropped.
  ReprojectionFactor(Key pose_i, Key code_i, Key pose_j, std::shared_ptr<const Keyframe> i,
                     const PinholeCamera& camera_j, const std::vector<Correspondence>& matches,
                     const ReprojectionOptions& options = {});

  LinearFactor linearize(const Values& values) const override;
  double error(const Values& values) const override;

  /// √w_m·r_m/σ stacked (2 per kept match, 0 where invalid), without the kernel (for tests).
  Eigen::VectorXd whitened_residuals(const Values& values) const;
  int num_matches() const { return static_cast<int>(matches_.size()); }
  const ReprojectionOptions& options() const { return options_; }

 private:
  struct Match {
    Correspondence c;
    float p0;  ///< bilinear p0 at x_i
    int j0;    ///< offset of its bilinear code Jacobian row in jacobians_
  };
  bool residual(const Values& values, const Match& m, Eigen::Vector2d* r,
                Eigen::Matrix<double, 2, Eigen::Dynamic>* J) const;

  std::shared_ptr<const Keyframe> i_;
  PinholeCamera camera_j_;
  ReprojectionOptions options_;
  std::vector<Match> matches_;
  std::vector<float> jacobians_;  ///< per match, Σ_k w_k J_i(x_k) (code size floats)
};

}  // namespace df
