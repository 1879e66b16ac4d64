#pragma once
// `dfslam run --view`: the live viewer of a running system. It owns the viewer's store, its HTTP
// server (src/viz/viewer_server.h) and the publisher (src/viz/live_publisher.h), and reads the
// System only where that is safe:
//   - inside the run's progress callback, on the caller's thread between frames (records(),
//     trajectory(), keyframes() and their snapshots, estimate() with the graph's edges and loop
//     count as of the last mapping step; and, offline only, where the caller's thread also runs
//     the mapping: the mapping stage time and the mapper's solver for the depth σ);
//   - after System::finish(): everything.
// So the edges and loops are live in both modes, and the mapping time and the newest keyframe's
// depth σ (the marginal covariance of its code) are live offline and shown at the end in realtime
// mode. A covariance query factorises the information matrix but moves no estimate and no
// linearisation point, so an offline run gives the same results with or without a viewer. The
// HTTP threads only read the store: a slow or vanished browser never makes the system wait.
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "core/trajectory.h"
#include "slam/sequence_runner.h"
#include "slam/system.h"
#include "viz/live_options.h"

namespace df {
class ResourceStore;
class ViewerServer;
class LivePublisher;
}  // namespace df

namespace df::app {

struct LiveViewSettings {
  std::string bind = "127.0.0.1";  ///< address to listen on (anything else is announced loudly)
  int port = 8080;                 ///< 0: any free port (printed)
  LiveViewOptions viz;
};

class LiveView {
 public:
  /// Binds and starts serving the (still empty) page at once: InputError when the port is in use.
  LiveView(const LiveViewSettings& settings, const std::string& title);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  int port() const;
  std::string url() const;

  /// The ground truth for "ATE so far" and the aligned ground-truth line (--eval); without it
  /// neither is shown.
  void set_groundtruth(Trajectory groundtruth);
  /// From the progress callback (caller's thread). `mapping_on_this_thread`: offline mode.
  void on_progress(System& system, const RunProgress& progress, const ImageRgb8& current_frame,
                   bool mapping_on_this_thread);
  /// After run_sequence() (System::finish() has run): the converged map, σ and edges.
  void on_finished(System& system, const RunReport& report, const ImageRgb8& current_frame);
  /// Blocks until a page has asked the server for changes (a browser has the viewer open), or
  /// `stop` is set. Returns false when stopped.
  bool wait_for_client(const std::atomic<bool>& stop);
  /// After the run: keeps serving until `stop` is set (SIGINT / SIGTERM: RunResult::stop_serving),
  /// or for `max_s` seconds when >= 0.
  void serve_until_interrupted(double max_s, const std::atomic<bool>& stop);
  /// "N updates, … bytes per update" for the end of the run.
  std::string traffic_summary() const;

 private:
  void publish(System& system, const RunProgress& progress, const ImageRgb8& current_frame, bool mapping_safe,
               bool finished);

  LiveViewSettings settings_;
  std::unique_ptr<ResourceStore> store_;
  std::unique_ptr<LivePublisher> publisher_;
  std::unique_ptr<ViewerServer> server_;
  std::optional<Trajectory> groundtruth_;
  std::size_t frames_sent_ = 0;               ///< records already sent
  std::vector<Eigen::VectorXd> sent_codes_;   ///< per keyframe: the code its cloud was sent at
  std::size_t bytes_max_ = 0;
  std::vector<double> publish_ms_;            ///< [ms] per running update, on the run's thread
};

}  // namespace df::app
