// CI's check that the system is not broken: the shipped quick suite (bench/suites/quick.yaml)
// through the program exactly as a user runs it, with its loose regression bounds. Every run must
// be ok (the shared TUM clip may be "not present" only where ../shared/data lacks it) and every
// bound must pass. A few minutes on 2 cores, so it is its own ctest (bench_quick_suite) with its
// own timeout; the outputs are kept in the temporary folder when it fails.
#include <gtest/gtest.h>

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

TEST(BenchQuickSuite, ShippedSuitePassesItsBounds) {
  const fs::path dir = fs::temp_directory_path() / ("dfslam_bench_quick_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out", log = dir / "log.txt";
  const int rc = dfslam(std::string("bench ") + DFSLAM_SOURCE_DIR + "/bench/suites/quick.yaml --out " + out.string(), log);
  EXPECT_EQ(rc, 0) << slurp(log);

  ASSERT_TRUE(fs::exists(out / "results.json")) << slurp(log);
  const nlohmann::json r = nlohmann::json::parse(slurp(out / "results.json"));
  const bool tum_present = fs::exists(fs::path(DFSLAM_SHARED_DATA) / "tum_fr1_xyz_head");
  ASSERT_FALSE(r["runs"].empty());
  for (const auto& run : r["runs"]) {
    const std::string name = run["sequence"].get<std::string>() + " × " + run["configuration"].get<std::string>();
    if (run["sequence"] == "tum_fr1_xyz_head" && !tum_present)
      EXPECT_EQ(run["status"], "not present") << name;
    else
      EXPECT_EQ(run["status"], "ok") << name << ": " << run["detail"];
  }
  ASSERT_TRUE(r.contains("bounds"));
  ASSERT_FALSE(r["bounds"].empty()) << "quick.yaml has bounds";
  for (const auto& b : r["bounds"]) {
    if (b["status"] == "not present" && b["sequence"] == "tum_fr1_xyz_head" && !tum_present) continue;
    EXPECT_EQ(b["pass"], true) << b.dump();
  }
  if (HasFailure())
    std::fprintf(stderr, "outputs kept in %s\n%s\n", dir.c_str(), slurp(out / "results.md").c_str());
  else
    fs::remove_all(dir);
}

}  // namespace
