#include "slam/run_evaluation.h"

#include <algorithm>
#include <spdlog/spdlog.h>

#include "core/error.h"
#include "eval/ate.h"
#include "eval/depth_metrics.h"
#include "eval/rpe.h"

namespace df {

RunEvaluation evaluate_run(const Sequence& seq, const FramePipeline& pipeline, System& system,
                           const EvalOptions& options) {
  if (!seq.is_indexed()) throw InputError(seq.source(), "--eval needs a dataset with ground truth, not a stream");
  Trajectory gt;
  for (std::size_t i = 0; i < seq.size(); ++i)
    if (seq.info(i).T_wc) gt.push_back({seq.info(i).timestamp, *seq.info(i).T_wc});
  if (gt.size() < 3) throw InputError(seq.source(), "--eval: the sequence has no ground-truth trajectory");
  const Trajectory est = system.trajectory();

  RunEvaluation r;
  EvalOptions ate_options = options;
  ate_options.alignment = "sim3";
  const AteResult ate = evaluate_ate(gt, est, ate_options);
  r.ate_sim3_rmse_m = ate.error.rmse;
  r.ate_scale = ate.scale;
  r.ate_pairs = int(ate.error.count);
  for (int k = 1; k < ate.gt_positions.cols(); ++k)
    r.path_length_m += (ate.gt_positions.col(k) - ate.gt_positions.col(k - 1)).norm();

  EvalOptions rpe_options = options;
  rpe_options.estimate_scale = ate.scale;
  try {
    const RpeResult rpe = evaluate_rpe(gt, est, rpe_options);
    r.rpe_trans_rmse_m = rpe.translational.rmse;
    r.rpe_rot_rmse_deg = rpe.rotational.rmse;
    r.rpe_pairs = int(rpe.translational.count);
  } catch (const InputError& e) {
    spdlog::warn("RPE not evaluated: {}", e.what());
  }

  // Keyframe depth, scaled by the trajectory's scale.
  EvalOptions depth_options = options;
  depth_options.depth_scale = ate.scale;
  depth_options.depth_scale_alignment = "none";
  const MapEstimate e = system.estimate();
  EvalOptions median_options = options;
  median_options.depth_scale = 1;
  median_options.depth_scale_alignment = "median";
  std::vector<DepthMetrics> per_keyframe;
  std::vector<double> own_scales;
  for (const auto& kf : system.keyframes()) {
    const int index = kf->frame().id;
    if (index < 0 || std::size_t(index) >= seq.size() || !seq.info(std::size_t(index)).has_depth()) continue;
    if (kf->id() >= int(e.codes.size())) continue;
    const Frame f = seq.load(std::size_t(index));
    if (!f.depth) continue;
    const ImageF truth = pipeline.depth(*f.depth, seq.calibration().depth_camera());
    const ImageF depth = kf->network()->depth_image(0, e.codes[kf->id()]);
    per_keyframe.push_back(compute_depth_metrics(truth, depth, depth_options));
    const DepthMetrics own = compute_depth_metrics(truth, depth, median_options);
    if (own.pixels > 0) own_scales.push_back(own.scale);
  }
  if (!own_scales.empty()) {
    std::nth_element(own_scales.begin(), own_scales.begin() + own_scales.size() / 2, own_scales.end());
    r.depth_scale = own_scales[own_scales.size() / 2];
  }
  const DepthMetricsSummary s = summarize(per_keyframe);
  if (s.images > 0) {
    r.depth_absrel = s.mean.absrel;
    r.depth_pc110 = s.mean.pc110;
    r.depth_keyframes = int(s.images);
  }
  return r;
}

}  // namespace df
