#include "viz/run_folder.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "run_fixture.h"

namespace df {
namespace {

std::string error_of(const std::filesystem::path& dir) {
  try {
    read_run_folder(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, ReadsEveryFile) {
  test::RunFixture fixture;
  const RunFolder run = read_run_folder(fixture.run_dir);
  EXPECT_EQ(run.trajectory.size(), 40u);
  EXPECT_EQ(run.keyframes.size(), 4u);
  EXPECT_EQ(run.map.size(), 500u);
  ASSERT_EQ(run.keyframe_images.size(), 4u);
  EXPECT_EQ(run.keyframe_images[3].index, 3);
  EXPECT_FALSE(run.keyframe_images[3].sigma.empty());
  EXPECT_EQ(summary_count(run, "loops_local"), 2);
  EXPECT_EQ(summary_count(run, "absent_key"), 0);
}

TEST(RunFolder, MissingFolderIsNamed) {
  const std::string message = error_of("/nonexistent/dfslam_run");
  EXPECT_NE(message.find("/nonexistent/dfslam_run"), std::string::npos) << message;
}

TEST(RunFolder, EachRequiredFileIsNamedWhenMissing) {
  for (const char* name : {"summary.json", "trajectory.txt", "keyframes.txt"}) {
    test::RunFixture fixture;
    std::filesystem::remove(fixture.run_dir / name);
    const std::string message = error_of(fixture.run_dir);
    EXPECT_NE(message.find(name), std::string::npos) << name << ": " << message;
  }
}

TEST(RunFolder, MalformedFilesAreNamed) {
  {
    test::RunFixture fixture;
    test::write_text(fixture.run_dir / "summary.json", "{ \"frames\": ");
    const std::string message = error_of(fixture.run_dir);
    EXPECT_NE(message.find("summary.json"), std::string::npos) << message;
  }
  {
    test::RunFixture fixture;
    test::write_text(fixture.run_dir / "trajectory.txt", "0 1 2 3 oops 0 0 1\n");
    const std::string message = error_of(fixture.run_dir);
    EXPECT_NE(message.find("trajectory.txt"), std::string::npos) << message;
  }
  {
    test::RunFixture fixture;
    test::write_text(fixture.run_dir / "map.ply", "ply\nformat nonsense\n");
    const std::string message = error_of(fixture.run_dir);
    EXPECT_NE(message.find("map.ply"), std::string::npos) << message;
  }
  {
    test::RunFixture fixture;
    test::write_text(fixture.run_dir / "summary.json", "{\"frames\": \"many\"}");
    const RunFolder run = read_run_folder(fixture.run_dir);
    try {
      summary_count(run, "frames");
      FAIL() << "a count that is not a number was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("frames"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace df
