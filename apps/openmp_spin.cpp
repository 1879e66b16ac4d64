#include "apps/openmp_spin.h"

#include <unistd.h>

#include <cstdlib>

namespace df::app {

void bound_openmp_spinning(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", DFSLAM_GOMP_SPINCOUNT, 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed (no /proc). Run on with the defaults; the variable set above only
  // reaches child processes, which is harmless.
}

std::string openmp_waiting_settings() {
  std::string s;
  for (const char* name : {"GOMP_SPINCOUNT", "OMP_WAIT_POLICY"}) {
    const char* value = std::getenv(name);
    if (!s.empty()) s += ", ";
    s += std::string(name) + (value != nullptr ? std::string("=") + value : std::string(" unset"));
  }
  return s;
}

}  // namespace df::app
