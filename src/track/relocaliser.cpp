#include "track/relocaliser.h"

#include <algorithm>

namespace df {

std::vector<RelocalisationResult> relocalisation_candidates(Tracker& tracker,
                                                            const std::vector<const TrackingProblem*>& keyframes,
                                                            const std::vector<ImageF>& frame) {
  std::vector<RelocalisationResult> out;
  for (int i = 0; i < int(keyframes.size()); ++i) {
    const TrackingProblem& kf = *keyframes[i];
    const int level = std::min(tracker.options().relocalisation_level, kf.num_levels() - 1);
    const TrackResult r = tracker.track(kf, frame, kf.T_wk, level);
    out.push_back({r.lost ? -1 : i, r});
  }
  // Not lost beats lost; then the lower error.
  std::stable_sort(out.begin(), out.end(), [](const RelocalisationResult& a, const RelocalisationResult& b) {
    if (a.track.lost != b.track.lost) return !a.track.lost;
    return a.track.error < b.track.error;
  });
  return out;
}

RelocalisationResult relocalise(Tracker& tracker, const std::vector<const TrackingProblem*>& keyframes,
                                const std::vector<ImageF>& frame) {
  const std::vector<RelocalisationResult> c = relocalisation_candidates(tracker, keyframes, frame);
  return c.empty() ? RelocalisationResult{} : c.front();
}

}  // namespace df
