// One tiny suite through the program, as a user runs it: one generated sequence of 30 frames at
// 320x240 and one configuration (well under a minute), then the rules of the output folder and
// `bench compare` on the results, and a violated regression bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bench_test_util.h"

namespace {
namespace fs = std::filesystem;

using df::bench::test::dfslam;
using df::bench::test::slurp;

class BenchEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dfslam_bench_e2e_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "tiny.yaml") << "name: tiny\n"
                                         "sequences:\n"
                                         "  - name: wall\n"
                                         "    synth: {scene: textured_wall, motion: xyz, frames: 30, seed: 3, size: 320x240}\n"
                                         "  - name: absent\n"
                                         "    dataset: " << (dir_ / "no_such_dataset").string() << "\n"
                                         "    paper: tum/fr1_desk\n"
                                         "configurations:\n"
                                         "  - {name: fast, factors: pho+rep, connections: 2}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BenchEndToEnd, TinySuiteWritesResultsTablesAndPlots) {
  const fs::path out = dir_ / "out", log = dir_ / "log.txt";
  ASSERT_EQ(dfslam("bench " + (dir_ / "tiny.yaml").string() + " --out " + out.string(), log), 0) << slurp(log);
  const nlohmann::json r = nlohmann::json::parse(slurp(out / "results.json"));
  ASSERT_EQ(r["runs"].size(), 2u);
  const auto& run = r["runs"][0];
  EXPECT_EQ(run["sequence"], "wall");
  ASSERT_EQ(run["status"], "ok") << run.dump();
  const double ate = run["value"]["ate_rmse_m"].get<double>();
  EXPECT_TRUE(std::isfinite(ate) && ate >= 0) << ate;
  // A 30-frame textured wall seen by a 320x240 camera: the trajectory is recovered to well
  // under the path's scale (tens of centimetres), or something is broken.
  EXPECT_LT(ate, 0.05);
  EXPECT_GT(run["value"]["frames"].get<double>(), 0);
  EXPECT_EQ(r["runs"][1]["status"], "not present");
  EXPECT_TRUE(fs::exists(out / "sequences" / "wall" / "groundtruth.txt"));
  EXPECT_TRUE(fs::exists(out / "runs" / "wall" / "fast" / "r1" / "summary.json"));
  EXPECT_GT(fs::file_size(out / "plots" / "ate.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "plots" / "trajectory_wall.png"), 1000u);
  const std::string md = slurp(out / "results.md");
  EXPECT_NE(md.find("absent: not present (looked for"), std::string::npos) << md;
  EXPECT_NE(md.find("| absent (tum/fr1_desk) | not present | 0.119 |"), std::string::npos) << md;

  // An existing output is kept without --force.
  EXPECT_EQ(dfslam("bench " + (dir_ / "tiny.yaml").string() + " --out " + out.string(), log), 2);
  EXPECT_NE(slurp(log).find("--force"), std::string::npos) << slurp(log);
  // With --force the generated sequence, unchanged, is reused rather than rendered again.
  const auto stamp = fs::last_write_time(out / "sequences" / "wall" / "groundtruth.txt");
  // This time with two repeats: both are kept, with their median and spread.
  ASSERT_EQ(dfslam("bench " + (dir_ / "tiny.yaml").string() + " --out " + out.string() + " --force --repeat 2", log), 0)
      << slurp(log);
  EXPECT_NE(slurp(log).find("reusing"), std::string::npos) << slurp(log);
  EXPECT_EQ(fs::last_write_time(out / "sequences" / "wall" / "groundtruth.txt"), stamp);
  const nlohmann::json r2 = nlohmann::json::parse(slurp(out / "results.json"));
  ASSERT_EQ(r2["runs"][0]["repeats"].size(), 2u) << r2["runs"][0].dump();
  EXPECT_TRUE(fs::exists(out / "runs" / "wall" / "fast" / "r2" / "summary.json"));
  EXPECT_GE(r2["runs"][0]["spread"]["ate_rmse_m"].get<double>(), 0.0);

  // Comparing the results with themselves: nothing better or worse.
  ASSERT_EQ(dfslam("bench compare " + (out / "results.json").string() + " " + (out / "results.json").string(), log), 0)
      << slurp(log);
  EXPECT_NE(slurp(log).find("worse beyond noise: 0"), std::string::npos) << slurp(log);
}

// A bound no system can meet: the results are written, the console names the bound and the
// command exits with status 1 (as for a failed run), so CI fails.
TEST_F(BenchEndToEnd, ViolatedBoundFailsTheCommand) {
  std::ofstream(dir_ / "bounded.yaml") << "name: bounded\n"
                                          "sequences:\n"
                                          "  - name: wall\n"
                                          "    synth: {scene: textured_wall, motion: xyz, frames: 20, seed: 3, size: 320x240}\n"
                                          "configurations:\n"
                                          "  - {name: fast, factors: pho+rep, connections: 2}\n"
                                          "bounds:\n"
                                          "  - {metric: ate_rmse_m, max: 1.0e-9}\n"
                                          "  - {metric: frames, min: 20}\n";
  const fs::path out = dir_ / "out", log = dir_ / "log.txt";
  EXPECT_EQ(dfslam("bench " + (dir_ / "bounded.yaml").string() + " --out " + out.string(), log), 1) << slurp(log);
  EXPECT_NE(slurp(log).find("bounded.yaml:8): wall × fast: ate_rmse_m = "), std::string::npos) << slurp(log);
  EXPECT_NE(slurp(log).find("1 regression bound(s) violated"), std::string::npos) << slurp(log);
  const nlohmann::json r = nlohmann::json::parse(slurp(out / "results.json"));
  ASSERT_EQ(r["runs"][0]["status"], "ok") << "the run itself is fine";
  ASSERT_EQ(r["bounds"].size(), 2u);
  EXPECT_EQ(r["bounds"][0]["pass"], false);
  EXPECT_EQ(r["bounds"][1]["pass"], true) << r["bounds"][1].dump();
  EXPECT_NE(slurp(out / "results.md").find("| wall | fast | ate_rmse_m | ≤ 1e-09 |"), std::string::npos)
      << slurp(out / "results.md");
}

TEST_F(BenchEndToEnd, RefusesAFolderItDidNotMake) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "thesis.tex") << "precious";
  const fs::path log = dir_ / "log.txt";
  EXPECT_EQ(dfslam("bench " + (dir_ / "tiny.yaml").string() + " --out " + (dir_ / "mine").string() + " --force", log), 2);
  EXPECT_NE(slurp(log).find("not a dfslam bench output"), std::string::npos) << slurp(log);
  EXPECT_TRUE(fs::exists(dir_ / "mine" / "thesis.tex"));
}

TEST_F(BenchEndToEnd, BadSuiteNamesFileAndLine) {
  std::ofstream(dir_ / "bad.yaml") << "name: bad\nsequences:\n  - name: a\n    synth: {scene: castle}\nconfigurations: [{name: x}]\n";
  const fs::path log = dir_ / "log.txt";
  EXPECT_EQ(dfslam("bench " + (dir_ / "bad.yaml").string() + " --out " + (dir_ / "o").string(), log), 1);
  EXPECT_NE(slurp(log).find("bad.yaml:4"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(dir_ / "o")) << "nothing is written for a suite that does not parse";
  // An unknown option among a configuration's overrides: refused before the first run.
  std::ofstream(dir_ / "badopt.yaml") << "name: b\nsequences:\n  - {name: w, synth: {scene: office, motion: xyz, frames: 10}}\n"
                                         "configurations:\n  - name: x\n    options:\n      slam: {mapping: {bogus: 1}}\n";
  EXPECT_EQ(dfslam("bench " + (dir_ / "badopt.yaml").string() + " --out " + (dir_ / "o").string(), log), 1);
  EXPECT_NE(slurp(log).find("badopt.yaml:7: configuration 'x' options: slam.mapping.bogus"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
