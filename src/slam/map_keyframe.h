#pragma once
// A keyframe of the map (DESIGN.md section 6): its frame, its graph keys, what the network
// predicted for it (P0, J, log b per level inside a factors Keyframe, and the predicted code), its
// BRISK features, and the tracking problem built from its *current* depth.
//
// The network outputs and features never change after construction. The pose and code do: the
// mapper owns them (they live in its solver) and, when they move, publishes a new TrackingSnapshot
// with a higher version. The tracker takes the snapshot (a shared_ptr copy) and so always tracks
// against one consistent pose + depth, however the mapper moves on meanwhile.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "core/se3.h"
#include "factors/keyframe.h"
#include "features/keypoints.h"
#include "graph/key.h"
#include "slam/frame.h"
#include "track/tracking_problem.h"

namespace df {

/// What tracking against a keyframe needs, consistent in itself.
struct TrackingSnapshot {
  std::uint64_t version = 0;  ///< 1 for the first snapshot, +1 for each published one
  SE3d T_wk;                  ///< keyframe camera to world [m]
  Eigen::VectorXd code;       ///< the code the depth was decoded at
  double median_depth = 0;    ///< [m] of the decoded level-0 depth (0 when none is valid)
  std::shared_ptr<const TrackingProblem> problem;
};

class MapKeyframe {
 public:
  /// `id`: the keyframe's index in the map (0, 1, 2, …); `network`: the factors' view of the frame
  /// with the network's outputs; `predicted_code`: c0 of the network.
  MapKeyframe(int id, std::shared_ptr<const SlamFrame> frame, std::shared_ptr<const Keyframe> network,
              Eigen::VectorXd predicted_code, FrameFeatures features);

  int id() const { return id_; }
  Key pose_key() const { return Key::keyframe_pose(std::uint32_t(id_)); }
  Key code_key() const { return Key::keyframe_code(std::uint32_t(id_)); }
  const SlamFrame& frame() const { return *frame_; }
  const std::shared_ptr<const SlamFrame>& frame_ptr() const { return frame_; }
  const std::shared_ptr<const Keyframe>& network() const { return network_; }
  const Eigen::VectorXd& predicted_code() const { return predicted_code_; }
  const FrameFeatures& features() const { return features_; }

  /// The current snapshot (never null after construction's first publish). Thread-safe.
  std::shared_ptr<const TrackingSnapshot> snapshot() const;
  /// Decodes the depth at `code`, builds the tracking problem over `levels` levels at T_wk and
  /// makes it the current snapshot. Thread-safe; the caller (the mapper, or the tracker for a new
  /// keyframe) does the work outside the lock.
  void publish(const SE3d& T_wk, const Eigen::VectorXd& code, int levels);
  /// Publishes the current snapshot's depth at a new pose: the tracking problem's arrays are in the
  /// keyframe's own camera frame, so a pose that moved while the code did not needs a copy with
  /// the new T_wk, not a rebuild (a tenth of the time). Thread-safe.
  void publish_pose(const SE3d& T_wk);
  /// Defers a rebuild: remembers `code` (and the level count) for the next current_snapshot(),
  /// leaving the current snapshot as it is. For a keyframe whose code moved but that tracking may
  /// not use before it moves again (offline mode: Mapper::defer_depth_rebuilds). Thread-safe.
  void defer_rebuild(const Eigen::VectorXd& code, int levels);
  /// True while a deferred rebuild waits. Thread-safe.
  bool rebuild_deferred() const;
  /// The snapshot tracking should use now: a deferred rebuild is done first, on the calling
  /// thread, at the current snapshot's pose. Thread-safe.
  std::shared_ptr<const TrackingSnapshot> current_snapshot();

 private:
  int id_;
  std::shared_ptr<const SlamFrame> frame_;
  std::shared_ptr<const Keyframe> network_;
  Eigen::VectorXd predicted_code_;
  FrameFeatures features_;
  mutable std::mutex mutex_;
  std::shared_ptr<const TrackingSnapshot> snapshot_;
  std::uint64_t version_ = 0;
  struct Deferred {
    Eigen::VectorXd code;
    int levels = 0;
    std::uint64_t serial = 0;
  };
  std::optional<Deferred> deferred_;  ///< cleared by publish() and by the rebuild that takes it
  std::uint64_t deferred_serial_ = 0;
  /// The snapshot at (T_wk, code), not yet published (the work publish() does outside its lock).
  std::shared_ptr<TrackingSnapshot> build(const SE3d& T_wk, const Eigen::VectorXd& code, int levels) const;
};

/// Median of the positive entries of a depth map [m]; 0 when there are none.
double median_depth(const ImageF& depth);

}  // namespace df
