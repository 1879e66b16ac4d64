// dfslam net predict / train / sfm on bad arguments and images.
#include "cli/cli_test_util.h"
#include "io/image_file.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;

TEST(NetFaults, PredictRefusesImagesFarFromTheNetworkShape) {
  TempDir t;
  write_png(t / "wide.png", pattern_image(2000, 10));
  write_png(t / "dot.png", pattern_image(1, 1));
  for (const std::string name : {"wide.png", "dot.png"}) {
    const RunResult r = run_dfslam({"net", "predict", t / name, "--out", t / ("out_" + name)}, t);
    EXPECT_EQ(r.exit_code, 1) << r.all();
    EXPECT_CONTAINS(r.err, t / name);
    EXPECT_CONTAINS(r.err, "256x192");
    EXPECT_FALSE(fs::exists(t / ("out_" + name)));
    EXPECT_TRUE(partial_folders(t / ("out_" + name)).empty());
  }
}

TEST(NetFaults, PredictRefusesAnExistingOutputFolder) {
  TempDir t;
  write_png(t / "img.png", pattern_image(256, 192));
  write_text(t / "out/input.png", "mine");
  const RunResult r = run_dfslam({"net", "predict", t / "img.png", "--out", t / "out"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, "--force");
  EXPECT_EQ(slurp(t / "out/input.png"), "mine");
}

TEST(NetFaults, PredictWritesAndReplacesOnlyWithForce) {
  TempDir t;
  write_png(t / "img.png", pattern_image(256, 192));
  write_text(t / "out/stale.txt", "old");
  const RunResult r = run_dfslam({"net", "predict", t / "img.png", "--out", t / "out", "--force"}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_TRUE(fs::exists(t / "out/depth.png"));
  EXPECT_FALSE(fs::exists(t / "out/stale.txt"));  // the folder is the new output, whole
  EXPECT_TRUE(partial_folders(t / "out").empty());
}

TEST(NetFaults, TrainIterationsMustBePositive) {
  TempDir t;
  for (const std::string n : {"0", "-5"}) {
    const RunResult r = run_dfslam({"train", small_sequence(), "--out", t / "model", "--iterations", n}, t);
    EXPECT_EQ(r.exit_code, 2) << r.all();
    EXPECT_CONTAINS(r.err, "--iterations");
    EXPECT_FALSE(fs::exists(t / "model"));
  }
}

TEST(NetFaults, TrainRefusesAFolderItDidNotMake) {
  TempDir t;
  write_text(t / "model/notes.txt", "mine");
  const RunResult r = run_dfslam({"train", small_sequence(), "--out", t / "model", "--iterations", "1"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, t / "model");
  EXPECT_EQ(slurp(t / "model/notes.txt"), "mine");
}

TEST(NetFaults, SfmStrideZeroIsAShortUsageError) {
  TempDir t;
  const RunResult r = run_dfslam({"sfm", small_sequence(), "--stride", "0"}, t);
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "--stride");
  EXPECT_LT(r.err.size(), 400u) << r.err;
}

}  // namespace
}  // namespace df::test

namespace df::test {
namespace {

TEST(NetFaults, TrainingIntoAFinishedModelIsRefused) {
  TempDir t;
  const std::vector<std::string> train = {"train", small_sequence(), "--val", small_sequence(), "--out", t / "model",
                                          "--iterations", "1", "--batch", "1", "--max-frames", "2"};
  const RunResult first = run_dfslam(train, t);
  ASSERT_EQ(first.exit_code, 0) << first.all();
  const std::string weights = slurp(t / "model/weights.pt");
  const RunResult again = run_dfslam(train, t);
  EXPECT_EQ(again.exit_code, 1) << again.all();
  EXPECT_CONTAINS(again.err, "finished model");
  EXPECT_EQ(again.out.find("loss 0.00000"), std::string::npos);
  EXPECT_EQ(slurp(t / "model/weights.pt"), weights);
}

}  // namespace
}  // namespace df::test
