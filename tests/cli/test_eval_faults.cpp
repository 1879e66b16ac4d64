// dfslam eval: no pairs, no evaluated image: an error, never a zero error.
#include "cli/cli_test_util.h"
#include "core/image.h"
#include "io/depth_png.h"

namespace df::test {
namespace {

/// A TUM trajectory of `n` poses, 0.1 s apart from `t0`, moving along x.
std::string trajectory(int n, double t0 = 0) {
  std::string s;
  for (int i = 0; i < n; ++i) s += std::to_string(t0 + 0.1 * i) + " " + std::to_string(0.01 * i) + " 0 0 0 0 0 1\n";
  return s;
}

TEST(EvalFaults, RpeWithNoPairIsAnError) {
  TempDir t;
  write_text(t / "gt.txt", trajectory(20));
  write_text(t / "est.txt", trajectory(20));
  for (const bool json : {false, true}) {
    std::vector<std::string> args = {"eval", "rpe", t / "gt.txt", t / "est.txt", "--delta", "1000"};
    if (json) args.push_back("--json");
    const RunResult r = run_dfslam(args, t);
    EXPECT_EQ(r.exit_code, 1) << r.all();
    EXPECT_CONTAINS(r.err, t / "est.txt");
    EXPECT_CONTAINS(r.err, "no pose pair");
    EXPECT_EQ(r.out.find("0.000000"), std::string::npos) << r.out;
  }
  const RunResult ok = run_dfslam({"eval", "rpe", t / "gt.txt", t / "est.txt"}, t);  // delta 1 s: pairs exist
  EXPECT_EQ(ok.exit_code, 0) << ok.all();
}

TEST(EvalFaults, AteWithNoAssociatedPairIsAnError) {
  TempDir t;
  write_text(t / "gt.txt", trajectory(20));
  write_text(t / "est.txt", trajectory(20, 1000));  // no timestamp overlap
  const RunResult r = run_dfslam({"eval", "ate", t / "gt.txt", t / "est.txt", "--json"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "est.txt");
  EXPECT_CONTAINS(r.err, "only 0 of 20");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EvalFaults, DepthWithNoEvaluableImageIsAnError) {
  TempDir t;
  write_depth_png(t / "gt.png", ImageF(16, 12, 0.f));  // no valid ground truth
  write_depth_png(t / "est.png", ImageF(16, 12, 1.f));
  const RunResult r = run_dfslam({"eval", "depth", t / "gt.png", t / "est.png"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "est.png");
  EXPECT_CONTAINS(r.err, "no image could be evaluated");
}

TEST(EvalFaults, PlotIntoMissingFolderFailsBeforeReading) {
  TempDir t;
  const RunResult r = run_dfslam({"eval", "ate", t / "nogt.txt", t / "noest.txt", "--plot", t / "missing/p.png"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "missing");
  EXPECT_CONTAINS(r.err, "does not exist");
}

}  // namespace
}  // namespace df::test
