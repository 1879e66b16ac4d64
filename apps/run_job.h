#pragma once
// The `dfslam run` job, shared by the run command and the demo: open the source, load the
// network, run the system, evaluate, write the outputs atomically, print the summary.
#include <atomic>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/commands.h"
#include "apps/live_view.h"
#include "io/interrupt_cleanup.h"

namespace df::app {

struct RunArgs {
  std::string source, out, kind, calib, model, factors;
  std::string save_map;  ///< write the map here at the end (slam/map_file.h); empty: none
  std::string load_map;  ///< start from this saved map; empty: a new map
  bool localize = false; ///< with load_map: track and relocalise in the map without changing it
  bool realtime = false, eval = false, force = false, quiet = false;
  int first = 0, max_frames = 0;
  bool view = false;           ///< serve the live viewer while the system runs (apps/live_view.h)
  LiveViewSettings view_settings;
  bool view_wait = false;      ///< process the first frame only once a browser has the viewer open
  double view_linger_s = -1;   ///< after the run, keep serving this long [s] (< 0: until Ctrl-C)
};

struct RunResult {
  std::string out;        ///< the output folder written
  nlohmann::json summary; ///< summary.json
  std::unique_ptr<LiveView> live;  ///< the live viewer, still serving, with --view
  /// With --view: SIGINT / SIGTERM after the run set this flag (the viewer stops serving, exit 0).
  /// Taken over from the run's own handler before the outputs became visible, so no signal falls
  /// between the two into the default cleanup.
  std::shared_ptr<std::atomic<bool>> stop_serving;
  std::shared_ptr<GracefulStop> serving;
};

/// Runs the system; throws UsageError / InputError with a clear message on bad input, before any
/// work where it can be known then (existing output folder, missing parent folder, bad source).
RunResult run_slam(Context& ctx, const RunArgs& args);
/// The end-of-run report (counts, timings, evaluation) as lines of text.
void print_run_result(const RunResult& result, std::FILE* out);

}  // namespace df::app
