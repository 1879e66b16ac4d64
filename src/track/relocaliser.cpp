#include "track/relocaliser.h"

#include <algorithm>

namespace df {

std::vector<RelocalisationResult> relocalisation_candidates(Tracker& tracker,
                                                            const std::vector<const TrackingProblem*>& keyframes,
                                                            const std::vector<ImageF>& frame) {
  std::vector<RelocalisationResult> all;
  for (int i = 0; i < int(keyframes.size()); ++i) {
    const TrackingProblem& kf = *keyframes[i];
    const int level = std::min(tracker.options().relocalisation_level, kf.num_levels() - 1);
    const TrackResult r = tracker.track(kf, frame, kf.T_wk, level);
    all.push_back({r.lost ? -1 : i, r});
  }
  // Not lost beats lost; then the lower error. The ranking sorts indices: std::stable_sort's
  // temporary buffer (libstdc++ 12's get_temporary_buffer) ignores the 32-byte alignment of a
  // TrackResult (Eigen with AVX), and its aligned moves then fault when malloc gives 16 bytes.
  std::vector<int> order(all.size());
  for (int i = 0; i < int(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (all[a].track.lost != all[b].track.lost) return !all[a].track.lost;
    return all[a].track.error < all[b].track.error;
  });
  std::vector<RelocalisationResult> out;
  out.reserve(all.size());
  for (int i : order) out.push_back(all[i]);
  return out;
}

RelocalisationResult relocalise(Tracker& tracker, const std::vector<const TrackingProblem*>& keyframes,
                                const std::vector<ImageF>& frame) {
  const std::vector<RelocalisationResult> c = relocalisation_candidates(tracker, keyframes, frame);
  return c.empty() ? RelocalisationResult{} : c.front();
}

}  // namespace df
