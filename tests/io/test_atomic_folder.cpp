// AtomicFolder: all-or-nothing output folders.
#include "io/atomic_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "io_test_util.h"

namespace df {
namespace {
namespace fs = std::filesystem;
using test::TempDir;
using test::write_text;

int partials(const fs::path& target) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(target.parent_path()))
    n += e.path().filename().string().rfind(partial_folder_prefix(target), 0) == 0;
  return n;
}

TEST(AtomicFolder, CommitPutsTheFolderInPlace) {
  TempDir t;
  const fs::path target = t.path() / "a/b/out";  // parents are created
  {
    AtomicFolder f(target, Overwrite::kNo);
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(f.path().parent_path(), target.parent_path());
    write_text((f.path() / "x.txt").string(), "x");
    f.commit();
  }
  EXPECT_TRUE(fs::exists(target / "x.txt"));
  EXPECT_EQ(partials(target), 0);
}

TEST(AtomicFolder, WithoutCommitNothingIsLeft) {
  TempDir t;
  const fs::path target = t.path() / "out";
  {
    AtomicFolder f(target, Overwrite::kNo);
    write_text((f.path() / "sub/x.txt").string(), "x");
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(partials(target), 0);
}

TEST(AtomicFolder, ExistingOutputIsKeptWithoutOverwrite) {
  TempDir t;
  write_text(t / "out/mine.txt", "keep");
  EXPECT_INPUT_ERROR(AtomicFolder(t.path() / "out", Overwrite::kNo), "--force");
  write_text(t / "file", "f");
  EXPECT_INPUT_ERROR(AtomicFolder(t.path() / "file", Overwrite::kYes), "not a folder");
  EXPECT_INPUT_ERROR(AtomicFolder("", Overwrite::kNo), "empty");
  EXPECT_TRUE(fs::exists(t.path() / "out/mine.txt"));
}

TEST(AtomicFolder, OverwriteReplacesOnlyAtCommitAndOnlyWhatMayBeReplaced) {
  TempDir t;
  const fs::path target = t.path() / "out";
  write_text((target / "old.txt").string(), "old");
  {
    AtomicFolder f(target, Overwrite::kYes);
    write_text((f.path() / "new.txt").string(), "new");
    EXPECT_TRUE(fs::exists(target / "old.txt"));  // a failure before commit keeps the old output
    f.commit();
  }
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_EQ(partials(target), 0);
  const auto ours = [](const fs::path& p) { return fs::exists(p / "marker"); };
  EXPECT_INPUT_ERROR(AtomicFolder(target, Overwrite::kYes, ours), "refusing to replace");
  EXPECT_TRUE(fs::exists(target / "new.txt"));
}

TEST(AtomicFolder, EmptyExistingFolderIsFine) {
  TempDir t;
  fs::create_directories(t.path() / "out");
  AtomicFolder f(t.path() / "out/", Overwrite::kNo);  // a trailing slash names the same folder
  write_text((f.path() / "x").string(), "x");
  f.commit();
  EXPECT_TRUE(fs::exists(t.path() / "out/x"));
}

TEST(AtomicFolder, StalePartialsOfDeadProcessesAreRemoved) {
  TempDir t;
  const fs::path target = t.path() / "out";
  // A pid far above pid_max cannot be running.
  fs::create_directories(t.path() / (partial_folder_prefix(target) + "999999999-abcdef"));
  const fs::path own = t.path() / (partial_folder_prefix(target) + std::to_string(::getpid()) + "-keepme");
  fs::create_directories(own);
  AtomicFolder f(target, Overwrite::kNo);
  EXPECT_FALSE(fs::exists(t.path() / (partial_folder_prefix(target) + "999999999-abcdef")));
  EXPECT_TRUE(fs::exists(own));  // a live process's (ours) is left alone
}

}  // namespace
}  // namespace df
