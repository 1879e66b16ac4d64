// The dfslam program bounds OpenMP's idle spinning for itself (apps/openmp_spin.h), and leaves a
// user's own OpenMP wait settings alone.
#include <cstdlib>

#include "cli/cli_test_util.h"

namespace df::test {
namespace {

/// stderr of `dfslam --log-level debug config` run under `env ENV_ARGS`.
std::string debug_log_with_environment(const std::string& env_args, const TempDir& t) {
  const std::string cmd = "env " + env_args + " " + DFSLAM_PROGRAM + " --log-level debug config >" + (t / "out") +
                          " 2>" + (t / "err");
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return slurp(t / "err");
}

TEST(OpenMpSpin, AProgramStartedWithoutSettingsBoundsItsSpinning) {
  TempDir t;
  const std::string log = debug_log_with_environment("-u GOMP_SPINCOUNT -u OMP_WAIT_POLICY", t);
  EXPECT_CONTAINS(log, std::string("OpenMP waiting: GOMP_SPINCOUNT=") + DFSLAM_GOMP_SPINCOUNT + ", OMP_WAIT_POLICY unset");
}

TEST(OpenMpSpin, TheUsersOwnSettingsAreKept) {
  TempDir t;
  EXPECT_CONTAINS(debug_log_with_environment("-u GOMP_SPINCOUNT OMP_WAIT_POLICY=active", t),
                  "OpenMP waiting: GOMP_SPINCOUNT unset, OMP_WAIT_POLICY=active");
  EXPECT_CONTAINS(debug_log_with_environment("-u OMP_WAIT_POLICY GOMP_SPINCOUNT=77", t),
                  "OpenMP waiting: GOMP_SPINCOUNT=77, OMP_WAIT_POLICY unset");
}

}  // namespace
}  // namespace df::test
