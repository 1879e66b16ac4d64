// `dfslam run` on bad input and interrupted: a corrupt image in the middle of a sequence is
// skipped with a warning and counted; a file missing from the listing, an empty sequence, a
// calibration that does not match the images and a missing or foreign model are clear errors; an
// existing output folder is refused; SIGINT / SIGTERM leave the complete outputs so far, or nothing.
#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>

#include "cli/cli_test_util.h"
#include "io/trajectory_file.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;

/// The n-th image file listed in the sequence's rgb.txt.
std::string nth_image(const std::string& seq, int n) {
  std::ifstream in(seq + "/rgb.txt");
  std::string line;
  int k = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (k++ == n) return seq + "/" + line.substr(line.find(' ') + 1);
  }
  return {};
}

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(slurp(out / "summary.json")); }

TEST(RunFaults, ACorruptFrameIsSkippedAndCounted) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  const std::string corrupt = nth_image(seq, 3);
  write_text(corrupt, "not a png");
  const RunResult r = run_dfslam({"run", seq, "--out", t / "out", "--quiet"}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_CONTAINS(r.err, fs::path(corrupt).filename().string());
  const nlohmann::json s = summary_of(t.path() / "out");
  EXPECT_EQ(s["skipped"], 1);
  EXPECT_EQ(s["frames"], 7);
  EXPECT_EQ(read_tum_trajectory(t / "out/trajectory.txt").size() + s["lost"].get<std::size_t>(), 7u);
}

TEST(RunFaults, AFileMissingFromTheListingIsAnErrorBeforeAnyWork) {
  // The dataset readers check every listed file when the sequence opens.
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  const std::string missing = nth_image(seq, 5);
  fs::remove(missing);
  const RunResult r = run_dfslam({"run", seq, "--out", t / "out", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "rgb.txt");
  EXPECT_CONTAINS(r.err, fs::path(missing).filename().string());
  EXPECT_FALSE(fs::exists(t / "out"));
  EXPECT_TRUE(partial_folders(t.path() / "out").empty());
}

TEST(RunFaults, AnEmptySequenceIsAnError) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  write_text(seq + "/rgb.txt", "# color images\n");
  const RunResult r = run_dfslam({"run", seq, "--out", t / "out", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, seq);
  EXPECT_FALSE(fs::exists(t / "out"));
  EXPECT_TRUE(partial_folders(t.path() / "out").empty());
}

TEST(RunFaults, ACalibrationThatDoesNotMatchTheImagesIsAnError) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  std::string calib = slurp(seq + "/calibration.yaml");
  for (const char* key : {"width: 128", "height: 96"}) ASSERT_NE(calib.find(key), std::string::npos) << calib;
  calib.replace(calib.find("width: 128"), 10, "width: 640");
  calib.replace(calib.find("height: 96"), 10, "height: 480");
  write_text(seq + "/calibration.yaml", calib);
  const RunResult r = run_dfslam({"run", seq, "--out", t / "out", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "128x96");
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(RunFaults, AMissingOrForeignModelIsAnError) {
  TempDir t;
  const std::string seq = small_sequence();
  const RunResult missing = run_dfslam({"run", seq, "--out", t / "out", "--model", t / "nomodel", "--quiet"}, t);
  EXPECT_EQ(missing.exit_code, 1) << missing.all();
  EXPECT_CONTAINS(missing.err, t / "nomodel");
  // The shipped weights under a config of another architecture (code size 16).
  fs::copy(std::string(DFSLAM_MODEL_DIR) + "/default", t / "other", fs::copy_options::recursive);
  std::string config = slurp(t / "other/config.json");
  ASSERT_NE(config.find("\"code_size\": 32"), std::string::npos);
  config.replace(config.find("\"code_size\": 32"), 15, "\"code_size\": 16");
  write_text(t / "other/config.json", config);
  const RunResult foreign = run_dfslam({"run", seq, "--out", t / "out", "--model", t / "other", "--quiet"}, t);
  EXPECT_EQ(foreign.exit_code, 1) << foreign.all();
  EXPECT_CONTAINS(foreign.err, "weights.pt");
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(RunFaults, AnExistingOutputFolderIsRefusedAndForceReplacesOnlyARun) {
  TempDir t;
  const std::string seq = small_sequence();
  write_text(t / "mine/notes.txt", "keep");
  for (bool force : {false, true}) {
    std::vector<std::string> args = {"run", seq, "--out", t / "mine", "--quiet"};
    if (force) args.push_back("--force");
    const RunResult r = run_dfslam(args, t);
    EXPECT_NE(r.exit_code, 0) << r.all();
    EXPECT_CONTAINS(r.err, t / "mine");
    EXPECT_EQ(slurp(t / "mine/notes.txt"), "keep");
  }
  ASSERT_EQ(run_dfslam({"run", seq, "--out", t / "run", "--quiet"}, t).exit_code, 0);
  EXPECT_NE(run_dfslam({"run", seq, "--out", t / "run", "--quiet"}, t).exit_code, 0);
  const RunResult again = run_dfslam({"run", seq, "--out", t / "run", "--quiet", "--force"}, t);
  EXPECT_EQ(again.exit_code, 0) << again.all();
  EXPECT_TRUE(partial_folders(t.path() / "run").empty());
}

void interrupt_run(int sig) {
  TempDir t;
  const fs::path out = t.path() / "out";
  // 300 frames (10 s at 30 Hz) in --realtime mode, so that the signal comes mid-way.
  const std::string seq = t / "long";
  ASSERT_EQ(run_dfslam({"synth", "--scene", "office", "--motion", "xyz", "--frames", "300", "--size", "64x48",
                        "--quiet", "--out", seq},
                       t)
                .exit_code,
            0);
  Process p({"run", seq, "--out", out.string(), "--realtime", "--quiet"}, t.path());
  std::this_thread::sleep_for(std::chrono::milliseconds(4000));
  p.signal(sig);
  const RunResult r = p.wait();
  // Either the outputs of the frames so far, complete and valid, or (signal before the first
  // frame was tracked) nothing.
  if (fs::exists(out)) {
    EXPECT_EQ(r.exit_code, 0) << r.all();
    const nlohmann::json s = summary_of(out);
    EXPECT_TRUE(s["interrupted"].get<bool>()) << s.dump();
    EXPECT_GT(s["frames_read"].get<int>(), 0);
    EXPECT_LT(s["frames_read"].get<int>(), 300);
    EXPECT_EQ(read_tum_trajectory(out / "trajectory.txt").size(), s["tracked"].get<std::size_t>());
  } else {
    EXPECT_NE(r.exit_code, 0) << r.all();
  }
  EXPECT_TRUE(partial_folders(out).empty());
}

TEST(RunFaults, SigintLeavesCompleteOutputsOrNothing) { interrupt_run(SIGINT); }
TEST(RunFaults, SigtermLeavesCompleteOutputsOrNothing) { interrupt_run(SIGTERM); }

}  // namespace
}  // namespace df::test
