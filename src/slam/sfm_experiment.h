#pragma once
// The CodeSLAM-style multi-view experiment of the DeepFactors paper (section VI-A, Table I): a few
// keyframes of a sequence with known poses and depth; codes initialised from the network's
// prediction (or from the best code for the true depth, an upper bound); every pose but the first
// perturbed; poses and codes optimised jointly with a chosen set of factors (photometric,
// reprojection, sparse geometric, always with the code priors and the first pose's prior); depth
// and pose errors before and after.
//
// Poses are T_wc [m]; depth in metres along the optical axis, at the keyframes' level 0.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/options.h"
#include "core/se3.h"
#include "factors/factor_options.h"
#include "factors/keyframe.h"
#include "features/feature_options.h"
#include "graph/graph_options.h"

namespace df {

/// Which factors connect the keyframes (a bit set).
enum SfmFactor : unsigned { kSfmPhotometric = 1u, kSfmReprojection = 2u, kSfmGeometric = 4u };
/// "pho", "pho+rep", "pho+geo", "pho+rep+geo", ...
std::string sfm_factor_set_name(unsigned set);
/// Parses such a name (or "all"); UsageError naming `text` when a part is unknown.
unsigned parse_sfm_factor_set(const std::string& text);

struct SfmOptions {
  /// [m] σ of the Gaussian translation noise added to every pose but the first.
  double perturb_translation = 0.03;
  /// [rad] σ of the rotation noise (per axis, about 1.1°).
  double perturb_rotation = 0.02;
  int seed = 0;  ///< seed of the perturbation: every factor set starts from the same poses
  /// The photometric factors run coarse to fine, from this pyramid level down to 0.
  int coarsest_level = 2;
  /// Levenberg–Marquardt iterations per photometric level (without photometric factors the other
  /// factors get the same total).
  int iterations_per_level = 15;
  /// Pairs: every ordered pair of keyframes (i, j), i ≠ j, within this many keyframes of each
  /// other; 0: all pairs.
  int max_pair_distance = 0;
  /// Centre each code prior on the network's predicted code (the conditional prior p(c | image)
  /// of the CVAE, SfmKeyframe::prior_mean) instead of on zero. The zero code's depth P0 is only a
  /// meaningful mean when the KL term has shaped the latent to N(0, I); with the shipped weights'
  /// small β it is not, and a zero-mean prior then pulls every depth to P0, the scale following
  /// (docs/sfm.md).
  bool prior_on_prediction = true;

  void visit(OptionsVisitor& v) {
    v.field("perturb_translation", perturb_translation, "sigma of the translation noise on all poses but the first [m]", Range::at_least(0));
    v.field("perturb_rotation", perturb_rotation, "sigma of the rotation noise per axis [rad]", Range::at_least(0));
    v.field("seed", seed, "seed of the pose perturbation", Range::at_least(0));
    v.field("coarsest_level", coarsest_level, "photometric factors run coarse to fine from this pyramid level", Range::between(0, 15));
    v.field("iterations_per_level", iterations_per_level, "Levenberg-Marquardt iterations per pyramid level", Range::between(1, 10000));
    v.field("max_pair_distance", max_pair_distance, "connect keyframes at most this many apart (0: all pairs)", Range::at_least(0));
    v.field("prior_on_prediction", prior_on_prediction, "centre the code priors on the predicted codes (else on zero)");
  }
};

/// One keyframe of the experiment: what the network gives (inside `keyframe`), the initial code
/// and the ground truth.
struct SfmKeyframe {
  std::shared_ptr<const Keyframe> keyframe;
  Eigen::VectorXd initial_code;
  Eigen::VectorXd prior_mean;  ///< the predicted code (used with prior_on_prediction); empty: zero
  SE3d T_wc_true;
  ImageF depth_true;  ///< [m] at level 0, 0 = missing
};

struct SfmMetrics {
  double absrel = 0;             ///< mean over keyframes of the decoded depth's absrel (no scale alignment)
  double pc110 = 0;              ///< mean share of pixels within 10 % of the true depth
  double translation_error = 0;  ///< [m] RMS over keyframes 1.. of the error of T_0k's translation
  double rotation_error = 0;     ///< [deg] RMS of the rotation angle of T_0k's error
  /// The scale s that brings the estimated translations of T_0k closest to the true ones
  /// (least squares; 1 without motion): monocular scale is free, and only the code prior holds it.
  double scale = 1;
  double translation_error_scaled = 0;  ///< [m] the translation error after scaling them by s
  double absrel_scaled = 0;             ///< the depth's absrel after scaling it by s
};

struct SfmRun {
  unsigned factors = 0;
  SfmMetrics before, after;
  int iterations = 0;     ///< solver iterations in all
  int matches = 0;        ///< verified keypoint matches over all pairs (reprojection factors)
  long occluded_pixels = 0;  ///< photometric pixels left out as occluded (factors.photometric.mask_occlusions), all levels and pairs
  double seconds = 0;     ///< wall time of the optimisation (factors built and solved)
};

/// Metrics of keyframes at poses `T_wc` with codes `codes`.
SfmMetrics sfm_metrics(const std::vector<SfmKeyframe>& keyframes, const std::vector<SE3d>& T_wc,
                       const std::vector<Eigen::VectorXd>& codes);

/// Runs the experiment for one factor set. `graph` is used as given except that relinearisation
/// thresholds are set to 0 (the experiment optimises in batch). Needs at least two keyframes.
SfmRun run_sfm(const std::vector<SfmKeyframe>& keyframes, unsigned factors, const SfmOptions& options,
               const FactorOptions& factor_options, const FeatureOptions& feature_options, GraphOptions graph);

}  // namespace df
