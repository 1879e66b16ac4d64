#pragma once
// Wall-clock stage timing of the system (summary.json's timing_ms).
#include <chrono>

namespace df {

using StageClock = std::chrono::steady_clock;

/// Milliseconds since `t0`.
inline double ms_since(StageClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(StageClock::now() - t0).count();
}

}  // namespace df
