#pragma once
// Tracks a batch of frames against tracking snapshots on a thread of its own, while the caller
// goes on (the offline system re-tracks kept frames while the mapping step runs: re-tracking was
// 6 % of a run's wall time with the second core idle). The batch holds everything it needs
// (frames and snapshots are shared read-only), so the results depend on the batch alone, not on
// what the caller does meanwhile. One batch at a time: start(), then wait() for its results.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/se3.h"
#include "slam/frame.h"
#include "slam/map_keyframe.h"
#include "track/tracker.h"

namespace df {

struct TrackingJob {
  std::shared_ptr<const SlamFrame> frame;
  std::shared_ptr<const TrackingSnapshot> snapshot;  ///< the keyframe to track against
  SE3d T_wc_init;                                    ///< start [m], camera to world
};

struct TrackingOutcome {
  TrackResult result;
  double ms = 0;  ///< time the tracking took
};

class TrackingWorker {
 public:
  explicit TrackingWorker(const TrackerOptions& options);
  ~TrackingWorker();
  TrackingWorker(const TrackingWorker&) = delete;
  TrackingWorker& operator=(const TrackingWorker&) = delete;

  /// Starts tracking `jobs` (std::logic_error while a batch is running).
  void start(std::vector<TrackingJob> jobs);
  /// True between start() and wait().
  bool busy() const;
  /// The outcomes of the running batch, in job order, once done; rethrows what a tracking threw.
  /// Empty when no batch was started.
  std::vector<TrackingOutcome> wait();

 private:
  void loop();

  Tracker tracker_;  ///< the worker thread's own (a Tracker reuses scratch buffers)
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::vector<TrackingJob>> jobs_;      ///< the batch waiting for the thread
  std::optional<std::vector<TrackingOutcome>> done_;  ///< its outcomes
  std::exception_ptr failure_;
  bool running_ = false;  ///< a batch was started and not yet waited for
  bool stop_ = false;
  std::thread thread_;  ///< last: starts once the members above exist
};

}  // namespace df
