#include "slam/appearance_relocaliser.h"

#include <stdexcept>

namespace df {

AppearanceRelocaliser::AppearanceRelocaliser(const LoopClosureOptions& options, const FeatureOptions& features,
                                             const TrackerOptions& tracker,
                                             std::shared_ptr<const KeyframePlaces> places)
    : options_(options),
      keypoints_(features.keypoints),
      verifier_(options, features.matching, tracker),
      places_(std::move(places)) {
  if (!places_) throw std::invalid_argument("AppearanceRelocaliser: no place index");
}

std::optional<PlaceMatch> AppearanceRelocaliser::relocalise(const SlamFrame& frame,
                                                            const std::vector<std::shared_ptr<MapKeyframe>>& keyframes) {
  ++attempts_;
  if (!detector_) detector_.emplace(keypoints_);
  const FrameFeatures features = detector_->detect(frame.gray());
  if (features.size() == 0) return std::nullopt;
  const auto unknown = [&](int id) { return id < 0 || id >= int(keyframes.size()); };
  std::optional<PlaceMatch> best;
  for (const PlaceCandidate& c : places_->query(features, options_.relocalisation_candidates, unknown)) {
    if (c.score < options_.min_score) break;  // best first
    std::optional<PlaceMatch> m = verifier_.verify(features, frame.pyramid, *keyframes[std::size_t(c.keyframe_id)]);
    if (m && (!best || m->track.error < best->track.error)) best = std::move(m);
  }
  if (best) ++found_;
  return best;
}

}  // namespace df
