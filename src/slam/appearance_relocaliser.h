#pragma once
// Relocalisation by appearance (issue 12): a lost frame's BRISK features query the place index;
// each candidate keyframe is verified (place_verifier.h: BRISK matches, PnP with its decoded depth,
// dense tracking from the PnP pose, inliers, pose distance) and the verified one with the lowest
// tracking error wins. The System tries this first and the all-keyframe low-resolution alignment
// (track/relocaliser.h) only when it finds nothing, so a kidnapped camera returns to the map even
// where the keyframe poses are beyond the coarse alignment's basin.
//
// Used on the tracking thread (one instance per thread: it owns a detector and a tracker); reads
// the keyframes' snapshots and the thread-safe KeyframePlaces.
#include <memory>
#include <optional>
#include <vector>

#include "features/feature_options.h"
#include "features/keypoints.h"
#include "slam/frame.h"
#include "slam/keyframe_places.h"
#include "slam/loop_closure_options.h"
#include "slam/map_keyframe.h"
#include "slam/place_verifier.h"
#include "track/tracker_options.h"

namespace df {

class AppearanceRelocaliser {
 public:
  AppearanceRelocaliser(const LoopClosureOptions& options, const FeatureOptions& features,
                        const TrackerOptions& tracker, std::shared_ptr<const KeyframePlaces> places);

  /// The best verified candidate among `keyframes` (the map's keyframes by id) for `frame`, or
  /// nullopt. PlaceMatch::track.T_wc is the frame's pose (camera to world [m]) in the returned
  /// snapshot's world.
  std::optional<PlaceMatch> relocalise(const SlamFrame& frame, const std::vector<std::shared_ptr<MapKeyframe>>& keyframes);

  int attempts() const { return attempts_; }  ///< frames it was asked to relocalise
  int found() const { return found_; }        ///< … and relocalised

 private:
  LoopClosureOptions options_;
  KeypointOptions keypoints_;
  // Built on the first lost frame: cv::BRISK's sampling pattern takes 47 MB and ~0.1 s to build,
  // which most runs, never lost, need not pay.
  std::optional<BriskDetector> detector_;
  PlaceVerifier verifier_;
  std::shared_ptr<const KeyframePlaces> places_;
  int attempts_ = 0, found_ = 0;
};

}  // namespace df
