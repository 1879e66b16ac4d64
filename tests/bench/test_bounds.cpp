// Regression bounds checked against hand-made results (tests/bench/golden/results.json): a value
// within the bound passes, one beyond it fails, a run whose data is not present is skipped, and a
// failed run or a missing metric fails (a broken system must not pass by producing no numbers).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "apps/bench/bounds.h"

namespace df::bench {
namespace {
using nlohmann::json;

json fixture() {
  std::ifstream in(std::string(BENCH_GOLDEN_DIR) + "/results.json");
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

SuiteBound bound(const std::string& metric, bool is_max, double limit, const std::string& seq = "",
                 const std::string& cfg = "", int line = 1) {
  SuiteBound b;
  b.metric = metric, b.is_max = is_max, b.limit = limit, b.sequence = seq, b.configuration = cfg, b.line = line;
  return b;
}

/// The bounds whose checks the fixture's "bounds" array holds.
std::vector<SuiteBound> fixture_bounds() {
  return {bound("ate_rmse_m", true, 0.09, "", "", 1), bound("depth_pc110", false, 0.5, "scene0084", "", 3),
          bound("depth_absrel", true, 0.3, "fr1_xyz", "pho", 5),
          bound("rpe_trans_rmse_m", true, 0.1, "scene0084", "pho", 7)};
}

TEST(Bounds, FixtureHoldsWhatCheckingGives) {
  json r = fixture();
  const json expected = r["bounds"];
  r.erase("bounds");
  EXPECT_EQ(check_bounds(fixture_bounds(), r), expected) << check_bounds(fixture_bounds(), r).dump(1);
  EXPECT_EQ(violated_bounds(expected), 3);
}

TEST(Bounds, PassAndFailAgainstTheMedian) {
  const json r = fixture();
  // fr1_xyz × pho has median ATE 0.06 (repeats 0.05 and 0.07): the bound is on the median.
  json c = check_bounds({bound("ate_rmse_m", true, 0.06, "fr1_xyz", "pho")}, r);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0]["status"], "checked");
  EXPECT_EQ(c[0]["value"], 0.06);
  EXPECT_EQ(c[0]["pass"], true) << "the limit itself is within the bound";
  EXPECT_EQ(check_bounds({bound("ate_rmse_m", true, 0.059, "fr1_xyz", "pho")}, r)[0]["pass"], false);
  // min: pc110 0.32
  EXPECT_EQ(check_bounds({bound("depth_pc110", false, 0.3, "fr1_xyz", "pho")}, r)[0]["pass"], true);
  EXPECT_EQ(check_bounds({bound("depth_pc110", false, 0.33, "fr1_xyz", "pho")}, r)[0]["pass"], false);
}

TEST(Bounds, NotPresentIsSkippedFailedRunAndMissingMetricFail) {
  const json r = fixture();
  const json absent = check_bounds({bound("ate_rmse_m", true, 1.0, "office0")}, r);
  ASSERT_EQ(absent.size(), 2u) << "one check per configuration";
  for (const json& c : absent) {
    EXPECT_EQ(c["status"], "not present");
    EXPECT_TRUE(c["pass"].is_null());
    EXPECT_TRUE(c["value"].is_null());
  }
  EXPECT_EQ(violated_bounds(absent), 0);
  // fr1_xyz × all failed: however loose the bound, it is violated.
  const json failed = check_bounds({bound("ate_rmse_m", true, 1e9, "fr1_xyz", "all")}, r);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0]["status"], "failed run");
  EXPECT_EQ(failed[0]["pass"], false);
  // An ok run without the metric (no depth evaluated, say) cannot pass a bound on it.
  const json none = check_bounds({bound("lost", true, 1e9, "scene0084", "all")}, r);
  EXPECT_EQ(none[0]["status"], "no value");
  EXPECT_EQ(none[0]["pass"], false);
}

TEST(Bounds, SequenceAndConfigurationSelectRuns) {
  const json r = fixture();
  EXPECT_EQ(check_bounds({bound("fps", false, 1)}, r).size(), 6u) << "no selection: every run";
  EXPECT_EQ(check_bounds({bound("fps", false, 1, "", "all")}, r).size(), 3u);
  EXPECT_EQ(check_bounds({bound("fps", false, 1, "scene0084")}, r).size(), 2u);
  const json one = check_bounds({bound("fps", false, 25, "scene0084", "pho")}, r);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0]["pass"], true);
  EXPECT_TRUE(check_bounds({}, r).empty());
}

TEST(Bounds, ConsoleLineNamesFileLineRunAndLimit) {
  const json c = fixture()["bounds"];
  EXPECT_EQ(violation_line(c[4], "s.yaml"), "bound violated (s.yaml:1): scene0084 × pho: ate_rmse_m = 0.1, max 0.09");
  EXPECT_EQ(violation_line(c[1], "s.yaml"),
            "bound violated (s.yaml:1): fr1_xyz × all: ate_rmse_m: the run failed, max 0.09");
  EXPECT_EQ(violation_line(c[9], "s.yaml"),
            "bound violated (s.yaml:7): scene0084 × pho: rpe_trans_rmse_m: the run has no value, max 0.1");
}

}  // namespace
}  // namespace df::bench
