#pragma once
// The priors of the keyframe map (DESIGN.md section 5), as thin factories over the back end's
// factors: a zero-mean code prior r = c / σ on every keyframe code (the latent space is trained
// towards N(0, I)), and a tight pose prior on the first keyframe that fixes the gauge.
#include <memory>

#include "core/se3.h"
#include "factors/factor_options.h"
#include "graph/key.h"
#include "graph/pose_prior_factor.h"
#include "graph/vector_prior_factor.h"

namespace df {

/// c ~ N(0, σ² I) on `code` of `code_size` entries.
std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, int code_size, const CodePriorOptions& options = {});
/// c ~ N(mean, σ² I): the network's conditional prior p(c | image), centred on its predicted code.
std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, const Eigen::VectorXd& mean,
                                                   const CodePriorOptions& options = {});

/// T ≈ T_wc with σ = (sigma_translation [m] ×3, sigma_rotation [rad] ×3), ordered (υ, ω).
std::shared_ptr<PosePriorFactor> make_pose_prior(Key pose, const SE3d& T_wc, const PosePriorOptions& options = {});

}  // namespace df
