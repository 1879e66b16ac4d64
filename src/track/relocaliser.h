#pragma once
// Relocalisation (paper V-A): a lost frame is aligned at low resolution
// (options.relocalisation_level and coarser) against every keyframe, each from that keyframe's
// pose; the best by error among those not lost wins.
#include <vector>

#include "core/image.h"
#include "track/track_result.h"
#include "track/tracker.h"

namespace df {

struct RelocalisationResult {
  int keyframe = -1;  ///< index into the keyframes given; −1 when every alignment was lost
  TrackResult track;  ///< the winning alignment (the best by error when all were lost)
};

RelocalisationResult relocalise(Tracker& tracker, const std::vector<const TrackingProblem*>& keyframes,
                                const std::vector<ImageF>& frame);

/// The low-resolution alignment against every keyframe, ordered as relocalise() ranks them: those
/// not lost first, then by error (ties keep the keyframes' order). relocalise() is the first one;
/// callers that refine several candidates at full resolution take the first few.
std::vector<RelocalisationResult> relocalisation_candidates(Tracker& tracker,
                                                            const std::vector<const TrackingProblem*>& keyframes,
                                                            const std::vector<ImageF>& frame);

}  // namespace df
