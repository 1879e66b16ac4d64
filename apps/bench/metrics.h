#pragma once
// One run's numbers as a flat map (metric name → value), taken from `dfslam run`'s summary.json,
// and their aggregation over repeats: the median is the value, max − min the spread (the noise
// band `dfslam bench compare` uses, docs/bench.md).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace df::bench {

using Metrics = std::map<std::string, double>;

/// ate_rmse_m, ate_scale, rpe_trans_rmse_m, rpe_rot_rmse_deg, depth_absrel, depth_pc110 (as a
/// fraction), fps, wall_s, frames, keyframes, lost, dropped, and <stage>_ms_median / _p95 for
/// rectify, track, network, mapping, features. Metrics absent from the summary are left out.
Metrics metrics_from_summary(const nlohmann::json& summary);
/// Every name metrics_from_summary can give (what a suite's `bounds:` may name), in that order.
const std::vector<std::string>& metric_names();

/// Per metric present in every repeat: the median over repeats.
Metrics median_over_repeats(const std::vector<Metrics>& repeats);
/// Per metric present in every repeat: max − min over repeats (0 for one repeat).
Metrics spread_over_repeats(const std::vector<Metrics>& repeats);

/// Whether a smaller value of `metric` is better (ATE, errors, times, lost); false for pc110, fps.
bool lower_is_better(const std::string& metric);

}  // namespace df::bench
