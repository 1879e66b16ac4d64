// Configuration files with values outside their documented ranges, and `dfslam config`.
#include "cli/cli_test_util.h"

namespace df::test {
namespace {

RunResult with_config(const TempDir& t, const std::string& yaml, const std::vector<std::string>& command) {
  write_text(t / "bad.yaml", yaml);
  std::vector<std::string> args = {"--config", t / "bad.yaml"};
  args.insert(args.end(), command.begin(), command.end());
  return run_dfslam(args, t);
}

TEST(ConfigFaults, TrackerLevelsZeroNamesFileLineAndKey) {
  TempDir t;
  const RunResult r = with_config(t, "track:\n  tracker:\n    levels: 0\n", {"track", small_sequence(), "--out", t / "x.txt"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "bad.yaml" + ":3");
  EXPECT_CONTAINS(r.err, "track.tracker.levels");
  EXPECT_CONTAINS(r.err, "[1, 16]");
  EXPECT_FALSE(std::filesystem::exists(t / "x.txt"));
}

TEST(ConfigFaults, HugeThreadCountIsRefusedBeforeTheNetworkRuns) {
  TempDir t;
  const RunResult r = with_config(t, "net:\n  threads: 100000\n", {"net", "predict", "x.png", "--out", t / "o"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "bad.yaml:2");
  EXPECT_CONTAINS(r.err, "net.threads");
}

TEST(ConfigFaults, ProbabilityAboveOne) {
  TempDir t;
  const RunResult r = with_config(t, "train:\n  augment:\n    flip_probability: 1.5\n", {"config"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "train.augment.flip_probability");
  EXPECT_CONTAINS(r.err, "[0, 1]");
}

TEST(ConfigFaults, IntegerTooLargeSaysOutOfRange) {
  TempDir t;
  const RunResult r = with_config(t, "pyramid:\n  levels: 99999999999\n", {"config"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "pyramid.levels");
  EXPECT_CONTAINS(r.err, "out of range");
}

TEST(ConfigFaults, FractionForAnIntegerSaysSo) {
  TempDir t;
  const RunResult r = with_config(t, "pyramid:\n  levels: 2.5\n", {"config"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "expected an integer, got '2.5'");
}

TEST(ConfigFaults, CameraWidthZeroNamesFileAndKey) {
  TempDir t;
  const RunResult r = with_config(t, "camera:\n  width: 0\n", {"track", small_sequence(), "--out", t / "x.txt"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "bad.yaml:2");
  EXPECT_CONTAINS(r.err, "camera.width");
}

TEST(ConfigFaults, ConfigAlonePrintsTheConfigurationWithRanges) {
  TempDir t;
  const RunResult r = run_dfslam({"config"}, t);
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_CONTAINS(r.out, "levels: 3");
  EXPECT_CONTAINS(r.out, "# accepted: [1, 16]");
  const RunResult d = run_dfslam({"config", "--dump"}, t);
  EXPECT_EQ(d.out, r.out);
}

TEST(ConfigFaults, DumpedDefaultsLoadBack) {
  TempDir t;
  const RunResult d = run_dfslam({"config"}, t);
  write_text(t / "all.yaml", d.out);
  const RunResult r = run_dfslam({"--config", t / "all.yaml", "config"}, t);
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(r.out, d.out);
}

}  // namespace
}  // namespace df::test
