#include "apps/bench/metrics.h"

#include <algorithm>
#include <iterator>

namespace df::bench {

namespace {
constexpr const char* kRunKeys[] = {"fps", "wall_s", "frames", "keyframes", "lost", "dropped"};
constexpr const char* kEvalKeys[] = {"ate_scale", "rpe_trans_rmse_m", "rpe_rot_rmse_deg", "depth_absrel",
                                     "depth_pc110"};
constexpr const char* kStages[] = {"rectify", "track", "network", "mapping", "features"};
}  // namespace

Metrics metrics_from_summary(const nlohmann::json& s) {
  Metrics m;
  auto take = [&](const nlohmann::json& j, const char* key, const std::string& name) {
    if (j.contains(key) && j[key].is_number()) m[name] = j[key].get<double>();
  };
  for (const char* k : kRunKeys) take(s, k, k);
  if (s.contains("eval")) {
    const auto& e = s["eval"];
    take(e, "ate_sim3_rmse_m", "ate_rmse_m");
    for (const char* k : kEvalKeys) take(e, k, k);
  }
  if (s.contains("timing_ms"))
    for (const char* stage : kStages)
      if (s["timing_ms"].contains(stage)) {
        take(s["timing_ms"][stage], "median", std::string(stage) + "_ms_median");
        take(s["timing_ms"][stage], "p95", std::string(stage) + "_ms_p95");
      }
  return m;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n(std::begin(kRunKeys), std::end(kRunKeys));
    n.push_back("ate_rmse_m");
    n.insert(n.end(), std::begin(kEvalKeys), std::end(kEvalKeys));
    for (const char* stage : kStages)
      for (const char* what : {"_ms_median", "_ms_p95"}) n.push_back(std::string(stage) + what);
    return n;
  }();
  return names;
}

namespace {
std::vector<double> values_of(const std::vector<Metrics>& repeats, const std::string& key) {
  std::vector<double> v;
  for (const Metrics& r : repeats) {
    auto it = r.find(key);
    if (it == r.end()) return {};
    v.push_back(it->second);
  }
  return v;
}
}  // namespace

Metrics median_over_repeats(const std::vector<Metrics>& repeats) {
  Metrics out;
  if (repeats.empty()) return out;
  for (const auto& [key, unused] : repeats.front()) {
    std::vector<double> v = values_of(repeats, key);
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    out[key] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  return out;
}

Metrics spread_over_repeats(const std::vector<Metrics>& repeats) {
  Metrics out;
  if (repeats.empty()) return out;
  for (const auto& [key, unused] : repeats.front()) {
    const std::vector<double> v = values_of(repeats, key);
    if (v.empty()) continue;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    out[key] = *hi - *lo;
  }
  return out;
}

bool lower_is_better(const std::string& metric) { return metric != "depth_pc110" && metric != "fps"; }

}  // namespace df::bench
