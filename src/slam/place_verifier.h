#pragma once
// Verification of a place-recognition candidate (paper section V, "Loop Closure": "attempting to
// track the current frame against each of them and checking the resulting number of inliers and
// the estimated pose distance"). A far loop or a kidnapped camera is beyond the basin of direct
// alignment, so the tracking starts from a coarse pose: the frame's BRISK features matched to the
// candidate keyframe's, lifted to 3D with the candidate's decoded depth (its current snapshot's
// code) and solved by PnP RANSAC. The candidate passes when the dense tracking from there keeps
// enough inliers, agrees with the PnP pose, and the two views are close enough to overlap.
//
// Poses: T_wc camera to world [m], in the candidate snapshot's world. One verifier per thread (it
// owns a Tracker's scratch buffers).
#include <memory>
#include <optional>
#include <vector>

#include "core/se3.h"
#include "features/feature_options.h"
#include "features/keypoints.h"
#include "features/pair_matching.h"
#include "slam/loop_closure_options.h"
#include "slam/map_keyframe.h"
#include "track/tracker.h"

namespace df {

/// Why a candidate was not verified (for counters and logs).
enum class PlaceRejection { kNone, kFewMatches, kPnp, kTracking, kPnpDisagreement, kPoseDistance };
const char* to_string(PlaceRejection r);

/// A verified candidate.
struct PlaceMatch {
  int keyframe = -1;                                  ///< the candidate's id
  std::shared_ptr<const TrackingSnapshot> snapshot;   ///< the candidate snapshot it was verified against
  TrackResult track;    ///< the frame tracked against it (track.T_wc in the snapshot's world)
  SE3d T_kf;            ///< the frame's pose in the candidate keyframe's camera: T_wk⁻¹ · T_wc
  int matches = 0;      ///< BRISK matches before PnP
  /// PnP inliers: x_i [pixels] in the frame, x_j [pixels] in the candidate (keypoint_i / _j: rows).
  std::vector<PixelPair> inliers;
};

class PlaceVerifier {
 public:
  PlaceVerifier(const LoopClosureOptions& loops, const MatcherOptions& matching, const TrackerOptions& tracker);

  /// Verifies a frame (its BRISK features and grayscale pyramid) against keyframe `candidate`;
  /// nullopt when it fails, with the reason in `why` when given.
  std::optional<PlaceMatch> verify(const FrameFeatures& features, const std::vector<ImageF>& pyramid,
                                   const MapKeyframe& candidate, PlaceRejection* why = nullptr);

 private:
  LoopClosureOptions options_;
  MatcherOptions matching_;
  Tracker tracker_;
};

}  // namespace df
