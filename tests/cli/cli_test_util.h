#pragma once
// Helpers of the fault matrix: run the built dfslam program (DFSLAM_PROGRAM) with arguments,
// capture its exit status and output, and small fixtures made with the program itself.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/io_test_util.h"

namespace df::test {

struct RunResult {
  int exit_code = -1;  ///< the exit status, or -1 when killed by a signal
  int signal = 0;      ///< the signal that ended it, or 0
  std::string out, err;
  std::string all() const { return out + err; }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Changes to the test's environment for a started program: "NAME=VALUE" sets NAME, "NAME" removes it.
using EnvironmentChanges = std::vector<std::string>;

/// A started dfslam process; its output goes to files in `scratch`.
class Process {
 public:
  Process(const std::vector<std::string>& args, const std::filesystem::path& scratch,
          const EnvironmentChanges& env_changes = {})
      : out_(scratch / ("stdout." + std::to_string(counter()))), err_(scratch / ("stderr." + std::to_string(counter()++))) {
    std::vector<std::string> argv_s = {DFSLAM_PROGRAM};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_s;
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry = *e, name = entry.substr(0, entry.find('='));
      const bool changed = std::any_of(env_changes.begin(), env_changes.end(),
                                       [&](const std::string& c) { return c.substr(0, c.find('=')) == name; });
      if (!changed) env_s.push_back(entry);
    }
    for (const std::string& c : env_changes)
      if (c.find('=') != std::string::npos) env_s.push_back(c);
    std::vector<char*> envp;
    for (std::string& e : env_s) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) ADD_FAILURE() << "cannot start " << DFSLAM_PROGRAM;
  }
  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }
  RunResult wait() {
    RunResult r;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.out = slurp(out_);
    r.err = slurp(err_);
    return r;
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
};

inline RunResult run_dfslam(const std::vector<std::string>& args, const TempDir& scratch,
                            const EnvironmentChanges& env_changes = {}) {
  return Process(args, scratch.path(), env_changes).wait();
}

/// Folders beside `target` whose names start with "NAME.partial-": unfinished outputs.
inline std::vector<std::string> partial_folders(const std::filesystem::path& target) {
  std::vector<std::string> found;
  const std::string prefix = target.filename().string() + ".partial-";
  for (const auto& e : std::filesystem::directory_iterator(target.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path().string());
  return found;
}

/// A small synthetic sequence (8 frames, 128x96, with depth and ground truth) made once per build
/// of the program and shared by the tests (read-only: copy it before changing it). Made in a
/// temporary folder and renamed, so tests running at once never see half of it.
inline std::string small_sequence() {
  namespace fs = std::filesystem;
  const auto stamp = fs::last_write_time(DFSLAM_PROGRAM).time_since_epoch().count();
  const fs::path dir = fs::path(DFSLAM_CLI_FIXTURES) / ("office_xyz_8_" + std::to_string(stamp));
  if (fs::exists(dir / "groundtruth.txt")) return dir.string();
  fs::create_directories(dir.parent_path());
  TempDir scratch;
  const std::string tmp = scratch / "seq";
  const RunResult r = run_dfslam({"synth", "--scene", "office", "--motion", "xyz", "--frames", "8", "--size", "128x96",
                                  "--quiet", "--out", tmp},
                                 scratch);
  EXPECT_EQ(r.exit_code, 0) << r.all();
  std::error_code ec;
  fs::rename(tmp, dir, ec);  // loses harmlessly to a test that made it first
  if (ec) fs::copy(tmp, dir, fs::copy_options::recursive | fs::copy_options::skip_existing, ec);
  return dir.string();
}

/// A private copy of the small sequence in `into`/name.
inline std::string copy_of_small_sequence(const TempDir& into, const std::string& name = "seq") {
  const std::string dst = into / name;
  std::filesystem::copy(small_sequence(), dst, std::filesystem::copy_options::recursive);
  return dst;
}

/// Sorted files of a folder, with their sizes: a fingerprint to show it was left untouched.
inline std::string listing(const std::filesystem::path& dir) {
  std::vector<std::string> rows;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    rows.push_back(e.path().string() + (e.is_regular_file() ? " " + std::to_string(e.file_size()) : ""));
  std::sort(rows.begin(), rows.end());
  std::string s;
  for (const auto& r : rows) s += r + "\n";
  return s;
}

}  // namespace df::test

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "'" << (needle) << "' not in: " << (haystack)
