#pragma once
// How long an idle OpenMP thread spins before it sleeps, bounded for the whole process.
//
// libgomp (used by libtorch, oneDNN and the project's parallel loops) spins 300,000 times at every
// barrier by default. When another busy process shares the two cores (a second dfslam, a training
// run, ctest -j2), a spinning thread holds the core its partner needs: the network's forward pass
// went from 50 ms to 1,050 ms (docs/slam.md, "Sharing the cores"). A spin count of 1,000 keeps the
// speed of a run alone and loses the slowdown. libgomp reads its settings once, when it is loaded,
// before main runs; so the only way to set them for the process is the environment of a new image:
// the program re-executes itself once with GOMP_SPINCOUNT set (the count is DFSLAM_GOMP_SPINCOUNT
// of the top CMakeLists.txt, which ctest also gives the test programs).
#include <string>

namespace df::app {

/// When neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is in the environment, sets GOMP_SPINCOUNT and
/// re-executes this program (/proc/self/exe) with the same arguments; returns only when it did not
/// (either is already set — by the user, who keeps the last word, or by the first run — or exec
/// failed: the run goes on with the library defaults). Call first in main, before any thread exists.
void bound_openmp_spinning(char** argv);

/// "GOMP_SPINCOUNT=1000, OMP_WAIT_POLICY unset": the two settings as this process has them.
std::string openmp_waiting_settings();

}  // namespace df::app
