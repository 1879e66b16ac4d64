#pragma once
// The report's PNG plots (presentation only; each returns PNG bytes):
//   trajectory views: the estimate and the Sim3-aligned ground truth from above (x–z) and from
//     the side (x–up, up = −y of the first camera), equal scale, in the ground truth's frame;
//   ATE over time: each pair's translational error;
//   stage timings: per-stage median and p95 bars from summary.json's timing_ms.
#include <nlohmann/json.hpp>
#include <string>

#include "core/trajectory.h"
#include "eval/ate.h"
#include "eval/rpe.h"
#include "viz/viz_options.h"

namespace df {

/// Without ground truth (`ate` null) the estimate alone is drawn in its own frame.
std::string render_trajectory_views_png(const Trajectory& estimate, const AteResult* ate, const VizOptions& options);
std::string render_ate_over_time_png(const AteResult& ate, const VizOptions& options);
/// Translational (top) and rotational (bottom) relative pose error over time, at the time of each
/// pair's first pose.
std::string render_rpe_over_time_png(const RpeResult& rpe, const VizOptions& options);
/// `timing_ms`: {stage: {median, p95, count}}; stages without samples are left out.
std::string render_stage_timings_png(const nlohmann::json& timing_ms, const VizOptions& options);

}  // namespace df
