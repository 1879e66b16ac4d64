#pragma once
// `dfslam run --eval`: the run's trajectory and keyframe depth against the sequence's ground truth
// with the eval module (TUM scripts' numbers): ATE after Sim(3) alignment (a monocular map has no
// metric scale), RPE at the eval options' delta with the estimate scaled by the ATE scale, and the
// keyframes' decoded depth scaled by the same scale against the sensor depth rectified onto the
// network camera (the paper's Table II protocol).
#include <optional>
#include <string>

#include "eval/eval_options.h"
#include "io/sequence.h"
#include "slam/frame.h"
#include "slam/system.h"

namespace df {

struct RunEvaluation {
  double ate_sim3_rmse_m = 0;
  double ate_scale = 1;      ///< Sim(3) scale of the alignment (ground truth = s · estimate)
  int ate_pairs = 0;
  double rpe_trans_rmse_m = 0;
  double rpe_rot_rmse_deg = 0;
  int rpe_pairs = 0;
  std::optional<double> depth_absrel, depth_pc110;  ///< over keyframes with sensor depth
  /// The keyframes' own depth scale: the median over keyframes of median(sensor / decoded depth).
  /// Beside ate_scale it shows whether the map's depth and its trajectory agree in scale (a
  /// consistent monocular map has both equal; depth_absrel is measured at ate_scale).
  std::optional<double> depth_scale;
  int depth_keyframes = 0;
  double path_length_m = 0;  ///< of the ground truth over the evaluated span
};

/// Throws InputError naming the source when it is not indexed or has too few ground-truth poses.
RunEvaluation evaluate_run(const Sequence& sequence, const FramePipeline& pipeline, System& system,
                           const EvalOptions& options);

}  // namespace df
