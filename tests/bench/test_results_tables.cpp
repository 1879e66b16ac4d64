// The table writers against a golden results.md made from a fixed results.json. Set
// DFSLAM_UPDATE_GOLDEN=1 to rewrite the golden file after an intended change (then read the diff).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "apps/bench/results_tables.h"
#include "bench_test_util.h"

namespace df::bench {
namespace {

using test::slurp;

nlohmann::json fixture() { return nlohmann::json::parse(slurp(std::string(BENCH_GOLDEN_DIR) + "/results.json")); }

TEST(ResultsTables, MatchesGoldenFile) {
  const std::string md = results_markdown(fixture());
  const std::string golden_path = std::string(BENCH_GOLDEN_DIR) + "/results.md";
  if (std::getenv("DFSLAM_UPDATE_GOLDEN")) std::ofstream(golden_path) << md;
  const std::string golden = slurp(golden_path);
  ASSERT_FALSE(golden.empty()) << "missing " << golden_path;
  EXPECT_EQ(md, golden);
}

TEST(ResultsTables, PublishedNumbersStandBesideOurs) {
  const nlohmann::json r = fixture();
  // Table III, fr1/xyz: ours 0.060 ± half of the 0.02 spread, then DeepFactors, CNN-SLAM, DeepTAM, CodeSLAM.
  EXPECT_NE(trajectory_table(r).find("| fr1_xyz (tum/fr1_xyz) | 0.060 ±0.010 | 0.064 | 0.206 | 0.054 | 0.170 |"),
            std::string::npos)
      << trajectory_table(r);
  // Table II, ICL office0 is absent: ours "not present", the published columns still shown.
  EXPECT_NE(depth_table(r).find("| office0 (icl/office0) | not present | 30.17 | 19.41 |"), std::string::npos)
      << depth_table(r);
  // Table I, ScanNet scene0084 with all factors ("combined" in the paper).
  EXPECT_NE(ablation_table(r).find("| 0.080 | 0.080 | 70.00 | 0.061 | 0.077 | 73.66 |"), std::string::npos)
      << ablation_table(r);
  EXPECT_NE(ablation_table(r).find("| fr1_xyz (tum/fr1_xyz) | all | all | failed |"), std::string::npos);
}

TEST(ResultsTables, TimingShowsRealTimeFactorAndMachine) {
  const std::string t = timing_table(fixture());
  EXPECT_NE(t.find("CPU: Test CPU, 2 hardware threads"), std::string::npos) << t;
  EXPECT_NE(t.find("| fr1_xyz | pho | offline | 21.0 ±1.0 | 0.70 | — | 4.0 / 6.5 |"), std::string::npos) << t;
  EXPECT_EQ(t.find("| fr1_xyz | all |"), std::string::npos) << "a failed run has no timing row";
}

TEST(ResultsTables, ListsWhatIsNotPresentWithThePath) {
  const std::string md = results_markdown(fixture());
  EXPECT_NE(md.find("- office0: not present (looked for `/data/icl/office0`)"), std::string::npos);
  EXPECT_NE(md.find("- fr1_xyz × all: no frame could be tracked"), std::string::npos);
}

TEST(ResultsTables, BoundsSectionListsEveryCheck) {
  const std::string t = bounds_table(fixture());
  EXPECT_NE(t.find("5 pass, 3 violated, 2 not checked (data not present)"), std::string::npos) << t;
  EXPECT_NE(t.find("| scene0084 | pho | ate_rmse_m | ≤ 0.09 | 0.1 | **violated** |"), std::string::npos) << t;
  EXPECT_NE(t.find("| fr1_xyz | all | ate_rmse_m | ≤ 0.09 | — | **violated** (run failed) |"), std::string::npos) << t;
  EXPECT_NE(t.find("| office0 | pho | ate_rmse_m | ≤ 0.09 | — | not present |"), std::string::npos) << t;
  EXPECT_NE(t.find("| scene0084 | all | depth_pc110 | ≥ 0.5 | 0.7 | pass |"), std::string::npos) << t;
  nlohmann::json none = fixture();
  none.erase("bounds");
  EXPECT_EQ(bounds_table(none), "") << "a suite without bounds has no section";
  EXPECT_EQ(results_markdown(none).find("Regression bounds"), std::string::npos);
}

}  // namespace
}  // namespace df::bench
