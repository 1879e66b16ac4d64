// dfslam track on sequences it cannot track: lost frames never look tracked, a run that tracked
// nothing fails, and output names are checked before the work.
#include <filesystem>

#include "cli/cli_test_util.h"
#include "core/image.h"
#include "io/depth_png.h"
#include "io/image_file.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;

int lines_of(const std::string& text, bool skip_comments = true) {
  int n = 0;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) n += !l.empty() && !(skip_comments && l[0] == '#');
  return n;
}

/// Replaces the images in `seq`/`sub` (rgb or depth) for frames with index >= `from`.
void blank_frames(const std::string& seq, const std::string& sub, std::size_t from) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(seq) / sub)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (std::size_t i = from; i < files.size(); ++i) {
    if (sub == "depth")
      write_depth_png(files[i].string(), ImageF(128, 96, 0.f), kTumDepthUnitsPerMetre, Overwrite::kYes);
    else
      write_png(files[i].string(), ImageRgb8(128, 96, {0, 0, 0}), Overwrite::kYes);
  }
}

TEST(TrackFaults, AllZeroDepthTracksNothingAndFails) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  blank_frames(seq, "depth", 0);
  const RunResult r = run_dfslam({"track", seq, "--out", t / "traj.txt", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, seq);
  EXPECT_CONTAINS(r.err, "tracked no frame");
  EXPECT_FALSE(fs::exists(t / "traj.txt"));  // no trajectory of identity poses
}

TEST(TrackFaults, BlackFramesAreLostCountedAndLeftOut) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  blank_frames(seq, "rgb", 4);  // frames 4..7 black, depth still valid
  const RunResult r = run_dfslam({"track", seq, "--out", t / "traj.txt", "--quiet"}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_CONTAINS(r.out, "4 lost (4 without image gradient)");
  EXPECT_CONTAINS(r.err, "no usable image gradient");
  EXPECT_EQ(lines_of(slurp(t / "traj.txt")), 4);  // only the tracked frames have poses
  const std::string lost = slurp(t / "traj.txt.lost.txt");
  EXPECT_EQ(lines_of(lost), 4);
  EXPECT_CONTAINS(lost, "no image gradient");
}

TEST(TrackFaults, AllBlackFramesFail) {
  TempDir t;
  const std::string seq = copy_of_small_sequence(t);
  blank_frames(seq, "rgb", 0);
  const RunResult r = run_dfslam({"track", seq, "--out", t / "traj.txt", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "8 without image gradient");
  EXPECT_FALSE(fs::exists(t / "traj.txt"));
}

TEST(TrackFaults, OutputIsAFolderEvenWithForce) {
  TempDir t;
  fs::create_directories(t / "outdir");
  const RunResult r = run_dfslam({"track", small_sequence(), "--out", t / "outdir", "--force", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "outdir");
  EXPECT_CONTAINS(r.err, "is a folder");
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
}

TEST(TrackFaults, EmptyOutputNameIsNamed) {
  TempDir t;
  const RunResult r = run_dfslam({"track", small_sequence(), "--out", "", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "--out");
  EXPECT_CONTAINS(r.err, "empty");
}

TEST(TrackFaults, OutputInMissingFolderFailsBeforeTheWork) {
  TempDir t;
  // A dataset that does not exist: reaching it would be a different error, so the output check came first.
  const RunResult r = run_dfslam({"track", t / "no_such_dataset", "--out", t / "missing/traj.txt"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "missing");
  EXPECT_CONTAINS(r.err, "does not exist");
}

TEST(TrackFaults, ExistingOutputIsNotOverwritten) {
  TempDir t;
  write_text(t / "traj.txt", "mine\n");
  const RunResult r = run_dfslam({"track", small_sequence(), "--out", t / "traj.txt", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "--force");
  EXPECT_EQ(slurp(t / "traj.txt"), "mine\n");
}

}  // namespace
}  // namespace df::test
