#pragma once
// The DeepFactors system (paper section V, DESIGN.md section 6). Frames are tracked on the
// caller's thread against the closest keyframe's current tracking snapshot; keyframes (network
// prediction + BRISK features) and one-way frames are made there too and handed to the Mapper
// through a bounded queue. In offline mode the caller's thread then runs the mapping itself, to
// convergence and deterministically; in realtime mode a mapping thread owns the Mapper, and
// tracking never waits for it (it tracks against whatever snapshot was last published).
//
// Poses: T_wc, camera to world [m]. Each frame's pose is kept relative to the keyframe it was
// tracked against (T_kc), so the trajectory follows every later correction of the map.
#include <Eigen/Core>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/pinhole_camera.h"
#include "core/se3.h"
#include "core/trajectory.h"
#include "factors/factor_options.h"
#include "features/feature_options.h"
#include "graph/graph_options.h"
#include "place/place_options.h"
#include "slam/frame.h"
#include "slam/map_keyframe.h"
#include "slam/mapper.h"
#include "slam/slam_options.h"
#include "slam/tracking_worker.h"
#include "track/tracker.h"
#include "track/tracker_options.h"

namespace df {
namespace net {
class DepthNet;
}
struct MapState;
class KeyframePlaces;
class AppearanceRelocaliser;

enum class RunMode {
  kOffline,   ///< every frame processed, mapping on the caller's thread to convergence, deterministic
  kRealtime,  ///< a mapping thread; the caller's thread only tracks (frames may be dropped by the runner)
};

/// Everything the system is configured with.
struct SystemConfig {
  SlamOptions slam;
  TrackerOptions tracker;
  FactorOptions factors;
  FeatureOptions features;
  GraphOptions graph;
  PlaceOptions place;  ///< the vocabulary and database of global loops and relocalisation (slam.loops)
};

/// How a lost frame found the map again.
enum class Relocalisation { kNone, kAppearance, kAlignment };
const char* to_string(Relocalisation r);  ///< "none", "appearance", "alignment"

/// What happened to one frame.
struct FrameRecord {
  int id = 0;
  double timestamp = 0;
  int keyframe = -1;      ///< the keyframe it was tracked against (−1: lost before any tracking)
  SE3d T_kc;              ///< its pose relative to that keyframe
  bool lost = false;      ///< not tracked: it has no pose in the trajectory
  bool relocalised = false;
  /// Which relocalisation found it (kNone unless relocalised; not kept in saved maps): the place
  /// database's candidates (BRISK, PnP, tracking) or the all-keyframe low-resolution alignment.
  Relocalisation relocalised_by = Relocalisation::kNone;
  bool new_keyframe = false;  ///< this frame became keyframe `keyframe`
  bool one_way = false;       ///< handed to the mapper as a one-way frame
  bool textureless = false;   ///< too little image gradient to track (black, saturated, blank)
  bool initial = false;       ///< one of the keyframes of a multi-frame initialisation
  bool retracked = false;     ///< T_kc is from the second tracking (slam.front_end.retrack)
  double inlier_ratio = 0;
  double error = 0;
};

/// Wall-clock time per stage [ms], one entry per occurrence.
struct StageTimings {
  std::vector<double> track, network, features, mapping, snapshot;
  std::vector<double> retrack;  ///< one entry per re-tracked frame (slam.front_end.retrack)
};

class System {
 public:
  /// `net` must outlive the system; its camera (NetConfig::camera) is the system's camera.
  System(const SystemConfig& config, const net::DepthNet& net, RunMode mode);
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const PinholeCamera& camera() const { return camera_; }
  /// Pyramid levels a frame must have (FramePipeline's `levels`).
  int frame_levels() const { return frame_levels_; }

  /// Tracks `frame` and, as needed, makes it a keyframe or a one-way frame; offline, then maps.
  const FrameRecord& add_frame(const std::shared_ptr<const SlamFrame>& frame);
  /// Ends the run: the mapping thread drains its queue and stops; the map is optimised to
  /// convergence (offline and realtime alike, so the outputs are the converged map).
  void finish();

  /// Saved maps (slam/map_state.h, slam/map_file.h). load_map, before the first frame, starts the
  /// system from a saved map: its keyframes (snapshots at the saved estimate), its graph (rebuilt
  /// by the Mapper) and its frame records; the first frame is then relocalised against every
  /// keyframe rather than starting a map. `localize`: the map is only tracked and relocalised in,
  /// never changed (no keyframes, no one-way frames, no mapping). Throws InputError naming what
  /// differs when the map's camera, a, code size or levels are not the network's, or (when
  /// mapping continues) when it was made with another factor set.
  void load_map(const MapState& map, bool localize);
  /// After finish(): the whole map, the loaded map's frame records followed by this run's. Its
  /// model_hash is left 0 for the caller to fill in. Not after load_map(…, localize = true).
  MapState export_map();
  bool localizing() const { return localize_; }

  /// Every tracked frame's pose at the current map, in input order (lost frames left out).
  Trajectory trajectory() const;
  /// Keyframe poses at the current map.
  Trajectory keyframe_trajectory() const;
  const std::vector<FrameRecord>& records() const { return records_; }
  /// The keyframes (after finish(): safe to read from the caller's thread).
  std::vector<std::shared_ptr<MapKeyframe>> keyframes() const;
  MapEstimate estimate() const { return mapper_.estimate(); }
  /// Per-pixel standard deviation of keyframe `id`'s level-0 depth [m] from the marginal
  /// covariance of its code: σ_p² = J Σ_c Jᵀ, σ_d = a/p² · σ_p. After finish() only.
  ImageF depth_sigma(int id);
  /// The mapper's counters and edges: after finish() only (the mapping thread owns them before).
  const MapperStats& mapper_stats() const { return mapper_.stats(); }
  std::vector<GraphEdge> edges() const { return mapper_.edges(); }
  const StageTimings& timings() const { return timings_; }
  int lost() const { return lost_; }
  int relocalised() const { return relocalised_; }
  /// Frames whose pose is from the second tracking against their refined keyframe.
  int retracked() const;
  /// Frames kept for re-tracking now (at most slam.front_end.retrack_max_pending; 0 after finish()).
  int retrack_pending() const { return int(retrack_pending_.size()); }
  /// How the map started: "single" (one frame's prediction), "multi" (slam.init), or "" before
  /// the first keyframe and for a loaded map.
  const std::string& initialisation() const { return initialisation_; }
  /// Keyframes the initialisation made (1 for single-frame, slam.init.frames for multi-frame).
  int initial_keyframes() const { return initial_keyframes_; }

 private:
  struct Job {
    std::shared_ptr<MapKeyframe> keyframe;  ///< a new keyframe, or
    std::shared_ptr<const SlamFrame> frame; ///< a one-way frame
    SE3d T_wc;
    int keyframe_id = -1;  ///< the one-way frame's keyframe
    int converge_steps = 0;  ///< after the keyframe: mapping steps until converged, at most this many
  };
  enum class InitMode { kSingle, kMulti, kAuto };
  static InitMode parse_init_mode(const std::string& mode);  ///< throws UsageError naming the choices
  void start_map(const std::shared_ptr<const SlamFrame>& frame, FrameRecord& r);
  /// The first frame after load_map: relocalised against every keyframe (lost if none fits).
  void relocalise_in_map(const SlamFrame& frame, FrameRecord& r);
  /// Relocalisation by low-resolution alignment against every keyframe: when the best refined
  /// alignment beats `best` (or `best` is lost) it replaces `best` and `snap`; returns its keyframe
  /// or −1.
  int relocalise_by_alignment(const SlamFrame& frame, TrackResult& best, std::shared_ptr<const TrackingSnapshot>& snap);
  /// Makes `frame` a keyframe of the multi-frame initialisation, at `T_wc`; the last one has the
  /// initial graph optimised before tracking goes on.
  void add_initial_keyframe(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc, FrameRecord& r);
  /// Realtime: blocks until the mapping thread has run every queued job (offline: returns at once).
  void wait_for_mapping();
  std::shared_ptr<MapKeyframe> make_keyframe(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc);
  void track(const SlamFrame& frame, FrameRecord& r);
  /// The active window's keyframe closest to T_wc, or keyframe `also` (≥ 0) when that is closer.
  int closest_keyframe(const SE3d& T_wc, int also = -1) const;
  bool textureless(const SlamFrame& frame) const;
  void push(Job job);
  void run_job(Job& job, int keyframe_iterations);
  void offline_mapping();
  void mapping_loop();
  SE3d world_pose(const FrameRecord& r) const;  ///< at the current snapshots
  /// Re-tracks kept frames (slam.front_end.retrack) whose keyframe left the active window, or past
  /// retrack_max_pending, at most `budget` of them (all pending ones with `all`; else not the last
  /// tracked frame): starts them on the tracking worker at the current snapshots, once
  /// finish_retracks() has taken the batch before. They run while this thread maps and tracks the
  /// next frame: only the records' output poses depend on them, applied at the next call or finish().
  void retrack_due(int budget, bool all = false);
  /// Waits for the re-trackings retrack_due() started and applies them to the records; one whose
  /// later keyframe fitted worse is tracked against its own keyframe instead, on this thread.
  void finish_retracks();
  /// The keyframe made first after r's frame when r was tracked against the one made last before
  /// it and the later one is nearer in time (slam.front_end.retrack_nearest_in_time); else −1.
  int later_keyframe_nearer_in_time(const FrameRecord& r) const;
  /// A keyframe asked of the network thread (slam.mapping.network_thread) whose mapping job is
  /// queued becomes its frame's keyframe in the records.
  void adopt_pending_keyframe();
  void network_loop();
  void stop_network_thread();

  SystemConfig config_;
  const net::DepthNet& net_;
  RunMode mode_;
  PinholeCamera camera_;
  int frame_levels_;
  unsigned factor_set_;  ///< parsed slam.mapping.factors
  InitMode init_mode_;   ///< parsed slam.init.mode
  Tracker tracker_;
  TrackingWorker retracker_;  ///< re-tracks kept frames beside this thread's mapping and tracking
  struct Detector;
  std::unique_ptr<Detector> detector_;
  std::shared_ptr<KeyframePlaces> places_;  ///< null when neither global loops nor appearance relocalisation
  std::unique_ptr<AppearanceRelocaliser> appearance_;  ///< tracking thread's; null when off
  Mapper mapper_;

  mutable std::mutex keyframes_mutex_;
  std::vector<std::shared_ptr<MapKeyframe>> keyframes_;

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<Job> queue_;
  bool stop_ = false;
  bool job_running_ = false;  ///< the mapping thread runs a job it took from the queue
  std::thread mapping_thread_;
  // The network thread (realtime, slam.mapping.network_thread): one keyframe request at a time.
  std::mutex network_mutex_;
  std::condition_variable network_cv_;
  struct KeyframeRequest {
    std::shared_ptr<const SlamFrame> frame;
    SE3d T_wc;
  };
  std::optional<KeyframeRequest> network_request_;
  bool network_stop_ = false;
  int network_done_id_ = -1;  ///< the last keyframe it made and queued for mapping (network_mutex_)
  std::thread network_thread_;
  std::mutex timing_mutex_;

  std::vector<FrameRecord> records_;
  struct PendingRetrack {
    int record;  ///< index into records_
    std::shared_ptr<const SlamFrame> frame;
  };
  std::deque<PendingRetrack> retrack_pending_;  ///< tracking thread's, in record order
  /// The re-trackings running on retracker_, in its job order.
  struct RunningRetrack {
    int record;
    int keyframe;     ///< the keyframe tracked against
    TrackingJob job;  ///< what the worker was given
  };
  std::vector<RunningRetrack> retracks_running_;
  std::optional<int> last_tracked_;     ///< index into records_ of the last tracked frame
  std::optional<SE3d> velocity_;        ///< T_{prev-1}⁻¹ · T_prev
  int frames_since_keyframe_ = 0;
  /// A keyframe the network thread is making: the id it gets and the record of its frame, which
  /// until then stays tracked against its old keyframe. Tracking thread's; -1: none.
  int pending_keyframe_id_ = -1, pending_keyframe_record_ = -1;
  int tracked_since_one_way_ = 0;
  int lost_ = 0, relocalised_ = 0;
  std::string initialisation_;
  int initial_keyframes_ = 0;
  int initial_keyframes_left_ = 0;  ///< frames still to become keyframes of a multi-frame initialisation
  int lost_with_one_keyframe_ = 0;  ///< auto: frames lost in a row while the map holds one keyframe
  StageTimings timings_;
  // From load_map.
  bool localize_ = false;
  std::vector<FrameRecord> loaded_records_;
  std::vector<Eigen::MatrixXd> loaded_covariances_;  ///< the saved code covariances (an unchanged map's)
};

}  // namespace df
