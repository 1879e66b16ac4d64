#pragma once
// `dfslam bench compare OLD NEW`: which numbers got better or worse beyond noise. The noise band
// of a metric is the larger of the two results' repeat spreads (max − min over `--repeat N`) and a
// relative floor (CompareOptions::relative_floor × |old|), so that a suite run once (spread 0)
// still tolerates rounding-level changes; docs/bench.md explains the choice.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace df::bench {

struct CompareOptions {
  double relative_floor = 0.02;  ///< smallest noise band, as a share of |old value|
  /// The metrics compared (timings are compared only when asked: they follow the machine's load).
  std::vector<std::string> metrics = {"ate_rmse_m", "rpe_trans_rmse_m", "depth_absrel", "depth_pc110", "lost"};
};

enum class Verdict { kBetter, kWorse, kSame };

struct MetricChange {
  std::string sequence, configuration, metric;
  double old_value = 0, new_value = 0, noise = 0;
  Verdict verdict = Verdict::kSame;
};

struct Comparison {
  std::vector<MetricChange> changes;  ///< every metric found in both, in NEW's run order
  std::vector<std::string> notes;     ///< runs only in one of them, or ok in one and not the other
  int better() const;
  int worse() const;
};

Comparison compare_results(const nlohmann::json& old_results, const nlohmann::json& new_results,
                           const CompareOptions& options = {});
/// The report: worse first, then better, then a count of unchanged.
std::string format_comparison(const Comparison& c);

}  // namespace df::bench
