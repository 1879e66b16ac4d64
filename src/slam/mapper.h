#pragma once
// The mapping back end of the system (paper section V-B): owns the incremental solver and the
// graph builder, takes new keyframes and one-way frames, runs mapping steps (the coarse-to-fine
// schedule, a few solver iterations, marginalisation of old one-way frames, local loop closure) and
// publishes the keyframes' new tracking snapshots when their pose or code moved.
//
// Not thread-safe: one thread owns a Mapper (the System's mapping thread, or the caller in offline
// mode). What other threads may read (keyframe poses and codes) is copied into a MapEstimate under
// a lock after every step.
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <vector>

#include "core/se3.h"
#include "factors/factor_options.h"
#include "features/feature_options.h"
#include "graph/graph_options.h"
#include "graph/incremental_solver.h"
#include "slam/graph_builder.h"
#include "slam/keyframe_places.h"
#include "slam/loop_closer.h"
#include "slam/map_keyframe.h"
#include "slam/slam_options.h"
#include "track/tracker.h"

namespace df {

struct MapState;

/// Keyframe poses and codes as of the last mapping step, by keyframe id, and the graph's edges
/// then: a copy other threads may read while the mapping thread goes on (the live viewer).
struct MapEstimate {
  std::vector<SE3d> T_wk;
  std::vector<Eigen::VectorXd> codes;
  std::vector<GraphEdge> edges;  ///< keyframe pairs and one-way frames, as GraphBuilder::edges()
  int loops_local = 0;           ///< local loops closed so far
  int steps = 0;                 ///< mapping steps so far
};

struct MapperStats {
  int steps = 0;
  int iterations = 0;
  int rejected_steps = 0;          ///< solver steps that raised the error (and were taken back)
  long factors_relinearized = 0;   ///< factor linearisations by the solver, new factors included
  int one_way_frames = 0;     ///< added in all
  int marginalised = 0;       ///< one-way frames marginalised
  int loops_local = 0;        ///< local loops closed
  int loop_attempts = 0;      ///< local loop candidates verified by tracking
  int matches = 0;            ///< BRISK matches in reprojection factors
  int snapshots = 0;          ///< tracking problems rebuilt by the mapper (deferred ones not counted)
  bool failed = false;        ///< a solver update failed (system not positive definite) at least once
  // Where the mapping time went [ms, totals over the run].
  UpdateTiming solver;        ///< the solver's own breakdown (linearisation, factorisation, ...)
  double publish_ms = 0;      ///< rebuilding tracking snapshots of moved keyframes
  double marginalise_ms = 0;  ///< marginalising one-way frames
  double loops_ms = 0;        ///< verifying local loop candidates by tracking
  double matching_ms = 0;     ///< BRISK matching and verification for reprojection factors
  LoopStats global_loops;     ///< global loop closure (loop_closer.h)
};

class Mapper {
 public:
  /// `places`: the place-recognition index new keyframes join and global loops are found in
  /// (null: no global loop closure).
  Mapper(const SlamOptions& slam, const FactorOptions& factors, const FeatureOptions& features,
         const GraphOptions& graph, const TrackerOptions& tracker, int network_levels,
         std::shared_ptr<KeyframePlaces> places = nullptr);

  /// Adds a keyframe at T_wk (its tracked pose), connects it to the last `connections` keyframes
  /// and to verified local loop candidates, and runs `iterations` solver iterations.
  void add_keyframe(std::shared_ptr<MapKeyframe> kf, const SE3d& T_wk, int iterations);
  /// Adds a one-way frame at T_wc, photometrically constrained by keyframe `keyframe_id`.
  void add_one_way_frame(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc, int keyframe_id);
  /// One mapping step: the schedule, marginalisation of one-way frames past their lifetime,
  /// `iterations` solver iterations, snapshots.
  void step(int iterations);
  /// Offline end: every pair at level 0, every one-way frame marginalised, iterations to convergence.
  void finish(int iterations);

  /// On: a keyframe whose code moved gets its tracking problem rebuilt when tracking next asks for
  /// it (MapKeyframe::current_snapshot) rather than after every step. For offline mode, where
  /// tracking and mapping share a thread: of the active window's ten keyframes tracking uses one or
  /// two, and the rebuilds of the others were a tenth of the run (docs/slam.md). finish() still
  /// rebuilds every keyframe.
  void defer_depth_rebuilds(bool on) { defer_rebuilds_ = on; }
  /// True while pairs are not yet at level 0 or the last step did not converge.
  bool busy() const { return builder_.pairs_in_schedule() > 0 || !converged_; }
  MapEstimate estimate() const;  ///< thread-safe copy
  const std::vector<std::shared_ptr<MapKeyframe>>& keyframes() const { return keyframes_; }
  /// Marginal covariance of a keyframe's code (code units²), at the current linearisation point.
  Eigen::MatrixXd code_covariance(int keyframe_id);
  const MapperStats& stats() const { return stats_; }
  std::vector<GraphEdge> edges() const { return builder_.edges(); }

  /// Saved maps (slam/map_state.h). export_graph fills the map's pairs, linear priors and gauge
  /// pose (after finish(): no one-way frame is left). restore rebuilds a saved map's graph before
  /// any other call: `keyframes` are the map's keyframes (ids 0, 1, …, snapshots published), their
  /// variables take the saved estimate exactly (no solver iteration runs), the pairs' factors are
  /// rebuilt at the finest level (slam.mapping.finest_level) and the linear priors re-added as
  /// they were.
  void export_graph(MapState& map) const;
  void restore(const std::vector<std::shared_ptr<MapKeyframe>>& keyframes, const MapState& map);

 private:
  void apply(GraphBuilder::Change& change, int iterations);
  void publish_moved(bool all = false);
  /// Folds a one-way frame into a linear prior on its keyframe and forgets it.
  void marginalise_one_way_frame(int frame_id);
  void local_loops(const std::shared_ptr<MapKeyframe>& kf, const SE3d& T_wk, GraphBuilder::Change& change);

  SlamOptions options_;
  TrackerOptions tracker_options_;
  Tracker loop_tracker_;
  std::unique_ptr<IncrementalSolver> solver_;
  GraphBuilder builder_;
  std::unique_ptr<LoopCloser> global_loops_;  ///< null without a place index
  std::vector<std::shared_ptr<MapKeyframe>> keyframes_;
  struct OneWay {
    int frame_id;
    int steps;
  };
  std::vector<OneWay> one_way_;
  bool converged_ = true;
  bool defer_rebuilds_ = false;
  MapperStats stats_;
  mutable std::mutex estimate_mutex_;
  MapEstimate estimate_;
};

}  // namespace df
