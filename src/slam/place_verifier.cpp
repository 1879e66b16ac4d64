#include "slam/place_verifier.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "features/matcher.h"
#include "features/pnp_ransac.h"
#include "slam/pose_distance.h"

namespace df {

const char* to_string(PlaceRejection r) {
  switch (r) {
    case PlaceRejection::kNone: return "verified";
    case PlaceRejection::kFewMatches: return "too few BRISK matches";
    case PlaceRejection::kPnp: return "no PnP pose";
    case PlaceRejection::kTracking: return "tracking lost or too few inliers";
    case PlaceRejection::kPnpDisagreement: return "tracking disagrees with PnP";
    case PlaceRejection::kPoseDistance: return "views too far apart";
  }
  return "?";
}

PlaceVerifier::PlaceVerifier(const LoopClosureOptions& loops, const MatcherOptions& matching,
                             const TrackerOptions& tracker)
    : options_(loops), matching_(matching), tracker_(tracker) {}

std::optional<PlaceMatch> PlaceVerifier::verify(const FrameFeatures& features, const std::vector<ImageF>& pyramid,
                                                const MapKeyframe& candidate, PlaceRejection* why) {
  auto fail = [&](PlaceRejection r) -> std::optional<PlaceMatch> {
    if (why) *why = r;
    return std::nullopt;
  };
  const FrameFeatures& cf = candidate.features();
  if (features.size() < options_.min_pnp_inliers || cf.size() < options_.min_pnp_inliers) {
    spdlog::debug("place verification against keyframe {}: {} and {} features, too few to match", candidate.id(),
                  features.size(), cf.size());
    return fail(PlaceRejection::kFewMatches);
  }
  const std::vector<Match> matches = match_descriptors(features.descriptors, cf.descriptors, matching_);
  spdlog::debug("place verification against keyframe {}: {} and {} features, {} matches", candidate.id(),
                features.size(), cf.size(), matches.size());
  if (int(matches.size()) < options_.min_pnp_inliers) return fail(PlaceRejection::kFewMatches);

  // The candidate's keypoints in 3D, from the depth of the snapshot tracking will use.
  const auto snap = candidate.snapshot();
  const ImageF depth = candidate.network()->depth_image(0, snap->code);
  const PinholeCamera& camera = candidate.network()->level(0).camera;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<const Match*> used;
  for (const Match& m : matches) {
    const Eigen::Vector2f& xj = cf.keypoints[std::size_t(m.j)].pixel;
    const int u = int(std::lround(xj.x())), v = int(std::lround(xj.y()));
    if (u < 0 || v < 0 || u >= depth.width() || v >= depth.height()) continue;
    const float d = depth(u, v);
    if (!(d > 0) || !std::isfinite(d)) continue;
    points.push_back(camera.unproject(Eigen::Vector2d(xj.cast<double>()), double(d)));
    pixels.push_back(features.keypoints[std::size_t(m.i)].pixel.cast<double>());
    used.push_back(&m);
  }
  PnpOptions po;
  po.threshold = options_.pnp_threshold;
  po.min_inliers = options_.min_pnp_inliers;
  po.max_iterations = options_.pnp_iterations;
  const PnpResult pnp = solve_pnp_ransac(points, pixels, camera, po);
  if (!pnp.valid) return fail(PlaceRejection::kPnp);

  const SE3d T_wf_pnp = snap->T_wk * pnp.T_qm.inverse();
  const TrackResult t = tracker_.track(*snap->problem, pyramid, T_wf_pnp);
  if (t.lost || t.inlier_ratio < options_.min_inlier_ratio) return fail(PlaceRejection::kTracking);
  const double depth_m = std::max(1e-3, snap->median_depth);
  const SE3d disagreement = T_wf_pnp.inverse() * t.T_wc;
  if (disagreement.translation().norm() / depth_m > options_.max_pnp_disagreement_ratio ||
      rotation_deg(disagreement) > options_.max_pnp_disagreement_deg)
    return fail(PlaceRejection::kPnpDisagreement);
  PlaceMatch out;
  out.T_kf = snap->T_wk.inverse() * t.T_wc;
  if (out.T_kf.translation().norm() / depth_m > options_.max_translation_ratio ||
      rotation_deg(out.T_kf) > options_.max_rotation_deg)
    return fail(PlaceRejection::kPoseDistance);
  out.keyframe = candidate.id();
  out.snapshot = snap;
  out.track = t;
  out.matches = int(matches.size());
  for (int k : pnp.inliers) {
    const Match& m = *used[std::size_t(k)];
    PixelPair p;
    p.x_i = features.keypoints[std::size_t(m.i)].pixel;
    p.x_j = cf.keypoints[std::size_t(m.j)].pixel;
    p.keypoint_i = m.i;
    p.keypoint_j = m.j;
    p.distance = m.distance;
    out.inliers.push_back(p);
  }
  if (why) *why = PlaceRejection::kNone;
  return out;
}

}  // namespace df
