#pragma once
// Global loop closure (paper section V, "Loop Closure"; DESIGN.md section 6), on the mapping side:
// every new keyframe joins the place-recognition index and, outside the active window (the last
// mapping.active_window keyframes, where local loops are closed by pose), queries it for earlier
// keyframes that look the same. Each candidate is verified (place_verifier.h: BRISK matches, PnP
// with the candidate's depth, dense tracking, inliers and pose distance); a verified loop adds a
// loop edge to the graph (GraphBuilder::connect_loop: the tracked relative pose as a between
// factor and reprojection factors on the PnP inliers in both directions), and the caller's solver
// update re-optimises the map, so every keyframe (and every frame, stored relative to its
// keyframe) follows.
//
// Owned by the Mapper and used on its thread only; the index it fills is shared with the tracking
// side (KeyframePlaces is thread-safe).
#include <functional>
#include <map>
#include <string>
#include <memory>
#include <vector>

#include "core/se3.h"
#include "features/feature_options.h"
#include "slam/graph_builder.h"
#include "slam/keyframe_places.h"
#include "slam/loop_closure_options.h"
#include "slam/map_keyframe.h"
#include "slam/place_verifier.h"
#include "track/tracker_options.h"

namespace df {

/// One closed global loop.
struct LoopRecord {
  int frame = 0;       ///< the new keyframe's frame id (input stream index)
  int keyframe = 0;    ///< the new keyframe
  int candidate = 0;   ///< the earlier keyframe it was closed to
  double score = 0;    ///< its place-recognition score
  int matches = 0;     ///< BRISK matches
  int pnp_inliers = 0; ///< matches consistent with the candidate's depth (the reprojection factors')
  double inlier_ratio = 0;  ///< of the verifying tracking
  /// How far the map's relative pose of the two keyframes was from the measured one when the loop
  /// was found: the correction it asks for [m], [deg].
  double correction_m = 0, correction_deg = 0;
};

struct LoopStats {
  int candidates = 0;  ///< place candidates verified
  int closed = 0;      ///< verified and added to the graph
  int rejected = 0;    ///< candidates that failed verification
  double ms = 0;       ///< [ms] querying and verifying, in all
  std::vector<LoopRecord> loops;
  std::map<std::string, int> rejections;  ///< why candidates failed (to_string(PlaceRejection)) → count
};

/// The factor on a loop edge's standard deviations (LoopClosureOptions::sigma_per_baseline): 1 +
/// sigma_per_baseline × distance / median depth, the views' distance [m] against the candidate's
/// median depth [m] (floored at 1 mm). The farther apart the views, the less exact the pose
/// tracked between them on predicted depth.
double loop_sigma_scale(const LoopClosureOptions& options, double distance_m, double median_depth_m);

class LoopCloser {
 public:
  /// `active_window`: keyframes this close to the new one (by id) are never candidates.
  LoopCloser(const LoopClosureOptions& options, int active_window, const FeatureOptions& features,
             const TrackerOptions& tracker, std::shared_ptr<KeyframePlaces> places);

  /// A new keyframe at T_wk (its tracked pose; not yet in the graph): adds it to the index, and,
  /// when loop closure is enabled, verifies its candidates among `keyframes` (the map so far, by
  /// id; `pose(id)` gives the map's current pose of one) and adds the verified loops to `change`
  /// through `builder`. Returns the loops closed (also appended to `stats`).
  std::vector<LoopRecord> add_keyframe(const std::shared_ptr<MapKeyframe>& kf, const SE3d& T_wk,
                                       const std::vector<std::shared_ptr<MapKeyframe>>& keyframes,
                                       const std::function<SE3d(int)>& pose, GraphBuilder& builder,
                                       GraphBuilder::Change& change, LoopStats& stats);

  const LoopClosureOptions& options() const { return options_; }

 private:
  LoopClosureOptions options_;
  int active_window_;
  std::shared_ptr<KeyframePlaces> places_;
  PlaceVerifier verifier_;
};

}  // namespace df
