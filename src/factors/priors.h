#pragma once
// The priors of the keyframe map (DESIGN.md section 5), as thin factories over the back end's
// factors: a zero-mean code prior r = c / σ on every keyframe code (the latent space is trained
// towards N(0, I)), a tight pose prior on the first keyframe that fixes the gauge, and a prior on
// the first keyframe's mean proximity that fixes the seventh, monocular freedom: the scale.
#include <memory>

#include "core/se3.h"
#include "factors/factor_options.h"
#include "graph/key.h"
#include "graph/linear_form_prior_factor.h"
#include "graph/pose_prior_factor.h"
#include "graph/vector_prior_factor.h"

namespace df {

class Keyframe;

/// c ~ N(0, σ² I) on `code` of `code_size` entries.
std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, int code_size, const CodePriorOptions& options = {});
/// c ~ N(mean, σ² I): the network's conditional prior p(c | image), centred on its predicted code.
std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, const Eigen::VectorXd& mean,
                                                   const CodePriorOptions& options = {});

/// The mean proximity of `keyframe`'s level 0 (over the pixels valid at `code`) held at its value
/// at `code`, with σ = relative_sigma × that mean: proximity is linear in the code (factors/keyframe.h),
/// so this is one linear form of the code, and it leaves the depth's shape free. Throws
/// std::invalid_argument when the keyframe has no depth, no pixel is valid, or relative_sigma ≤ 0.
std::shared_ptr<LinearFormPriorFactor> make_scale_prior(Key code, const Keyframe& keyframe, const Eigen::VectorXd& code_value,
                                                        double relative_sigma);

/// T ≈ T_wc with σ = (sigma_translation [m] ×3, sigma_rotation [rad] ×3), ordered (υ, ω).
std::shared_ptr<PosePriorFactor> make_pose_prior(Key pose, const SE3d& T_wc, const PosePriorOptions& options = {});

}  // namespace df
