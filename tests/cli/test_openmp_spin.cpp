// The dfslam program bounds OpenMP's idle spinning for itself (apps/openmp_spin.h), and leaves a
// user's own OpenMP wait settings alone.
#include "cli/cli_test_util.h"

namespace df::test {
namespace {

/// stderr of `dfslam --log-level debug config` run with these changes to the environment.
std::string debug_log_with_environment(const EnvironmentChanges& env, const TempDir& t) {
  const RunResult r = run_dfslam({"--log-level", "debug", "config"}, t, env);
  EXPECT_EQ(r.exit_code, 0) << r.all();
  return r.err;
}

TEST(OpenMpSpin, AProgramStartedWithoutSettingsBoundsItsSpinning) {
  TempDir t;
  const std::string log = debug_log_with_environment({"GOMP_SPINCOUNT", "OMP_WAIT_POLICY"}, t);
  EXPECT_CONTAINS(log, std::string("OpenMP waiting: GOMP_SPINCOUNT=") + DFSLAM_GOMP_SPINCOUNT + ", OMP_WAIT_POLICY unset");
}

TEST(OpenMpSpin, TheUsersOwnSettingsAreKept) {
  TempDir t;
  EXPECT_CONTAINS(debug_log_with_environment({"GOMP_SPINCOUNT", "OMP_WAIT_POLICY=active"}, t),
                  "OpenMP waiting: GOMP_SPINCOUNT unset, OMP_WAIT_POLICY=active");
  EXPECT_CONTAINS(debug_log_with_environment({"OMP_WAIT_POLICY", "GOMP_SPINCOUNT=77"}, t),
                  "OpenMP waiting: GOMP_SPINCOUNT=77, OMP_WAIT_POLICY unset");
}

}  // namespace
}  // namespace df::test
