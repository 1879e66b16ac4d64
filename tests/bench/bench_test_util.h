#pragma once
// Helpers of the bench tests: a file's whole text, and the built program run as a user runs it
// (DFSLAM_EXE, defined by tests/bench/CMakeLists.txt for the programs that run it).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace df::bench::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

#ifdef DFSLAM_EXE
/// Runs dfslam with `args`, stdout and stderr into `log`; returns the exit code (−1: killed).
inline int dfslam(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd =
      "OMP_WAIT_POLICY=passive " + std::string(DFSLAM_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
#endif

}  // namespace df::bench::test
