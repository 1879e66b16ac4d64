#include "features/pair_matching.h"

namespace df {

PairMatches match_pair(const FrameFeatures& fi, const FrameFeatures& fj, const PinholeCamera& camera,
                       const FeatureOptions& options) {
  PairMatches out;
  out.stats.keypoints_i = fi.size();
  out.stats.keypoints_j = fj.size();
  const std::vector<Match> matches = match_descriptors(fi.descriptors, fj.descriptors, options.matching);
  out.stats.matches = static_cast<int>(matches.size());
  out.geometry = verify_matches(fi.keypoints, fj.keypoints, matches, camera, options.verification);
  out.stats.inliers = static_cast<int>(out.geometry.inliers.size());
  out.stats.cheirality_inliers = out.geometry.cheirality_inliers;
  out.pairs.reserve(out.geometry.inliers.size());
  for (const Match& m : out.geometry.inliers)
    out.pairs.push_back({fi.keypoints[static_cast<std::size_t>(m.i)].pixel,
                         fj.keypoints[static_cast<std::size_t>(m.j)].pixel, m.i, m.j, m.distance});
  return out;
}

PairMatches match_pair(const ImageF& image_i, const ImageF& image_j, const PinholeCamera& camera,
                       BriskDetector& detector, const FeatureOptions& options) {
  const FrameFeatures fi = detector.detect(image_i);
  const FrameFeatures fj = detector.detect(image_j);
  return match_pair(fi, fj, camera, options);
}

}  // namespace df
