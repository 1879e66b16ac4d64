// Output folders are all-or-nothing: an interrupted synth leaves nothing, a rerun works, --force
// replaces only dfslam's own output.
#include <chrono>
#include <thread>

#include "cli/cli_test_util.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;

/// True once some partial folder of `target` holds a rendered frame (the run is mid-way).
bool writing_frames(const fs::path& target) {
  for (const std::string& p : partial_folders(target)) {
    std::error_code ec;
    if (fs::is_directory(fs::path(p) / "rgb", ec) && !fs::is_empty(fs::path(p) / "rgb", ec)) return true;
  }
  return false;
}

void interrupt_synth_then_rerun(int sig) {
  TempDir t;
  const fs::path out = t.path() / "seq";
  Process p({"synth", "--scene", "office", "--motion", "xyz", "--frames", "2000", "--size", "64x48", "--quiet",
             "--threads", "1", "--out", out.string()},
            t.path());
  // Poll until frames are being written; the bound only keeps a broken build from hanging the test.
  for (int i = 0; i < 3000 && !writing_frames(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(writing_frames(out)) << "synth never started writing frames";
  p.signal(sig);
  const RunResult r = p.wait();
  EXPECT_EQ(r.signal, sig) << r.all();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(partial_folders(out).empty());

  const RunResult again = run_dfslam({"synth", "--scene", "office", "--motion", "xyz", "--frames", "3", "--size", "64x48",
                                      "--quiet", "--out", out.string()},
                                     t);
  EXPECT_EQ(again.exit_code, 0) << again.all();
  EXPECT_TRUE(fs::exists(out / "groundtruth.txt"));
  EXPECT_TRUE(partial_folders(out).empty());
}

TEST(OutputFaults, SigintDuringSynthLeavesNothingAndRerunWorks) { interrupt_synth_then_rerun(SIGINT); }
TEST(OutputFaults, SigtermDuringSynthLeavesNothingAndRerunWorks) { interrupt_synth_then_rerun(SIGTERM); }

TEST(OutputFaults, SynthRefusesExistingOutputAndForceReplacesItsOwn) {
  TempDir t;
  const std::vector<std::string> synth = {"synth", "--frames", "2", "--size", "64x48", "--quiet", "--out", t / "seq"};
  ASSERT_EQ(run_dfslam(synth, t).exit_code, 0);
  const std::string before = listing(t / "seq");
  const RunResult refused = run_dfslam(synth, t);
  EXPECT_EQ(refused.exit_code, 1) << refused.all();
  EXPECT_CONTAINS(refused.err, t / "seq");
  EXPECT_CONTAINS(refused.err, "--force");
  EXPECT_EQ(listing(t / "seq"), before);

  std::vector<std::string> forced = synth;
  forced.push_back("--force");
  forced[2] = "3";  // --frames 3
  const RunResult replaced = run_dfslam(forced, t);
  EXPECT_EQ(replaced.exit_code, 0) << replaced.all();
  EXPECT_CONTAINS(slurp(t / "seq/groundtruth.txt"), "");
  EXPECT_EQ(std::distance(fs::directory_iterator(t / "seq/rgb"), fs::directory_iterator()), 3);
  EXPECT_TRUE(partial_folders(t / "seq").empty());
}

TEST(OutputFaults, ForceNeverReplacesAFolderDfslamDidNotMake) {
  TempDir t;
  write_text(t / "mine/notes.txt", "keep");
  const RunResult r = run_dfslam({"synth", "--frames", "2", "--size", "64x48", "--quiet", "--force", "--out", t / "mine"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "mine");
  EXPECT_EQ(slurp(t / "mine/notes.txt"), "keep");
  EXPECT_TRUE(partial_folders(t / "mine").empty());
}

TEST(OutputFaults, FailedRunLeavesNoPartialFolder) {
  TempDir t;
  // A suite entry that does not exist fails after the arguments are read.
  const RunResult r = run_dfslam({"synth", "suite", "--only", "nonexistent", "--out", t / "suite"}, t);
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_FALSE(fs::exists(t / "suite"));
  EXPECT_TRUE(partial_folders(t / "suite").empty());
}

}  // namespace
}  // namespace df::test
