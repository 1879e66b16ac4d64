#pragma once
// The process-wide thread pools of the libraries, set once when the configuration has loaded:
// libtorch's intra-op pool (net.threads) and OpenCV's (features.opencv_threads). The project's own
// parallel loops (OpenMP) name their thread counts in their modules' options, so no library
// default decides how many threads share the two cores.
#include "apps/config.h"

namespace df::app {

void apply_thread_budget(const Config& config);

}  // namespace df::app
