// `bench compare`: a change counts only beyond the noise band (the repeats' spread, or the
// relative floor), in the metric's own direction.
#include <gtest/gtest.h>

#include <algorithm>

#include "apps/bench/compare.h"
#include "apps/bench/metrics.h"

namespace df::bench {
namespace {
using nlohmann::json;

json results(double ate, double ate_spread, double pc110, const std::string& status = "ok") {
  return {{"runs",
           {{{"sequence", "s"},
             {"configuration", "c"},
             {"status", status},
             {"value", {{"ate_rmse_m", ate}, {"depth_pc110", pc110}}},
             {"spread", {{"ate_rmse_m", ate_spread}}}}}}};
}

const MetricChange& find(const Comparison& c, const std::string& metric) {
  for (const auto& m : c.changes)
    if (m.metric == metric) return m;
  throw std::runtime_error("no " + metric);
}

TEST(Compare, ChangeWithinTheRepeatsSpreadIsNoise) {
  const Comparison c = compare_results(results(0.10, 0.03, 0.5), results(0.12, 0.0, 0.5));
  EXPECT_EQ(find(c, "ate_rmse_m").verdict, Verdict::kSame);
  EXPECT_DOUBLE_EQ(find(c, "ate_rmse_m").noise, 0.03);
}

TEST(Compare, DirectionFollowsTheMetric) {
  const Comparison c = compare_results(results(0.10, 0.01, 0.50), results(0.15, 0.01, 0.60));
  EXPECT_EQ(find(c, "ate_rmse_m").verdict, Verdict::kWorse);   // a larger error
  EXPECT_EQ(find(c, "depth_pc110").verdict, Verdict::kBetter);  // more correct depth
  EXPECT_EQ(c.worse(), 1);
  EXPECT_EQ(c.better(), 1);
  const std::string text = format_comparison(c);
  EXPECT_LT(text.find("worse beyond noise: 1"), text.find("better beyond noise: 1")) << text;
}

TEST(Compare, RelativeFloorWithoutRepeats) {
  CompareOptions o;
  o.relative_floor = 0.05;
  EXPECT_EQ(find(compare_results(results(0.100, 0, 0.5), results(0.104, 0, 0.5), o), "ate_rmse_m").verdict, Verdict::kSame);
  EXPECT_EQ(find(compare_results(results(0.100, 0, 0.5), results(0.094, 0, 0.5), o), "ate_rmse_m").verdict,
            Verdict::kBetter);
}

TEST(Compare, StatusChangesAndMissingRunsAreNotes) {
  const Comparison c = compare_results(results(0.1, 0, 0.5), results(0.1, 0, 0.5, "failed"));
  EXPECT_TRUE(c.changes.empty());
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("ok -> failed"), std::string::npos);
  const Comparison d = compare_results(results(0.1, 0, 0.5), json{{"runs", json::array()}});
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("only in OLD"), std::string::npos);
}

TEST(Metrics, MedianAndSpreadOverRepeats) {
  const std::vector<Metrics> r = {{{"a", 1}, {"b", 5}}, {{"a", 3}}, {{"a", 2}, {"b", 7}}};
  EXPECT_DOUBLE_EQ(median_over_repeats(r).at("a"), 2);
  EXPECT_DOUBLE_EQ(spread_over_repeats(r).at("a"), 2);
  EXPECT_EQ(median_over_repeats(r).count("b"), 0u) << "a metric missing from one repeat has no median";
}

TEST(Metrics, FromSummary) {
  const json s = {{"fps", 25.0},
                  {"frames", 30},
                  {"eval", {{"ate_sim3_rmse_m", 0.02}, {"depth_pc110", 0.4}}},
                  {"timing_ms", {{"track", {{"median", 3.0}, {"p95", 5.0}, {"count", 30}}}}}};
  const Metrics m = metrics_from_summary(s);
  EXPECT_DOUBLE_EQ(m.at("ate_rmse_m"), 0.02);
  EXPECT_DOUBLE_EQ(m.at("track_ms_p95"), 5.0);
  EXPECT_DOUBLE_EQ(m.at("fps"), 25.0);
  EXPECT_EQ(m.count("depth_absrel"), 0u);
}

// metric_names() is what a suite's bounds may name: it must be exactly what a full summary gives.
TEST(Metrics, NamesAreWhatAFullSummaryGives) {
  json s = {{"fps", 1}, {"wall_s", 1}, {"frames", 1}, {"keyframes", 1}, {"lost", 1}, {"dropped", 1}};
  s["eval"] = {{"ate_sim3_rmse_m", 1}, {"ate_scale", 1}, {"rpe_trans_rmse_m", 1}, {"rpe_rot_rmse_deg", 1},
               {"depth_absrel", 1}, {"depth_pc110", 1}};
  for (const char* stage : {"rectify", "track", "network", "mapping", "features"})
    s["timing_ms"][stage] = {{"median", 1}, {"p95", 1}};
  const Metrics m = metrics_from_summary(s);
  std::vector<std::string> got;
  for (const auto& [k, v] : m) got.push_back(k);
  std::vector<std::string> names = metric_names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(got, names);
}

}  // namespace
}  // namespace df::bench
