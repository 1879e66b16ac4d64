#pragma once
// `dfslam net eval`: how good the network's depth is on frames with ground truth, as absrel and
// pc110 of (a) the single-image prediction and (b) the best code for the true depth
// (code_fit.h), each both metric (the estimate as it is, or scaled as EvalOptions asks) and
// median-scaled per image (s = median(d*) / median(d), as monocular depth work reports: it shows
// the shape of the prediction whatever its scale). The mean median scale factor says how far off
// the metric scale is (< 1: the estimate is too far).
#include <vector>

#include "core/image.h"
#include "eval/eval_options.h"
#include "net/depth_net.h"
#include "net/training_data.h"

namespace df::net {

struct NetEvalOptions {
  double lambda = 1e-2;  ///< code regulariser of the best-code fit (code_fit.h); level 0 is evaluated
};

/// Means over the images with evaluated pixels.
struct DepthScore {
  double absrel = 0, pc110 = 0;
  double scale = 1;  ///< mean factor applied to the estimate (the median scale for median scores)
};

struct NetEvalResult {
  int frames = 0;              ///< frames in the means (those with evaluated pixels)
  DepthScore prediction;       ///< (a) metric (EvalOptions' depth_scale and alignment)
  DepthScore prediction_median;///< (a) median-scaled per image
  DepthScore code;             ///< (b) metric
  DepthScore code_median;      ///< (b) median-scaled per image
  /// A constant depth map, median-scaled: what knowing only each image's median depth scores (the
  /// floor a prediction's median-scaled score has to beat to show any shape at all).
  DepthScore constant_median;
};

/// Accumulates per-image scores; finish() turns the sums into means.
class NetEvalAccumulator {
 public:
  explicit NetEvalAccumulator(const EvalOptions& eval);
  /// Depths [m] (0: none) of the ground truth, the prediction and the best code's depth. Returns
  /// false (nothing added) when either estimate has no pixel to evaluate.
  bool add(const ImageF& truth, const ImageF& prediction, const ImageF& best_code);
  NetEvalResult finish() const;

 private:
  EvalOptions eval_;
  NetEvalResult sum_;
};

/// Scores `net` on `frames` (rectified onto its camera, see load_training_frames).
NetEvalResult evaluate_net(const DepthNet& net, const std::vector<TrainingFrame>& frames, const EvalOptions& eval,
                           const NetEvalOptions& options = {});

}  // namespace df::net
