#include "slam/loop_closer.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "slam/pose_distance.h"
#include "slam/stopwatch.h"

namespace df {

LoopCloser::LoopCloser(const LoopClosureOptions& options, int active_window, const FeatureOptions& features,
                       const TrackerOptions& tracker, std::shared_ptr<KeyframePlaces> places)
    : options_(options),
      active_window_(active_window),
      places_(std::move(places)),
      verifier_(options, features.matching, tracker) {
  if (!places_) throw std::invalid_argument("LoopCloser: no place index");
}

double loop_sigma_scale(const LoopClosureOptions& options, double distance_m, double median_depth_m) {
  return 1 + options.sigma_per_baseline * distance_m / std::max(1e-3, median_depth_m);
}

std::vector<LoopRecord> LoopCloser::add_keyframe(const std::shared_ptr<MapKeyframe>& kf, const SE3d& T_wk,
                                                 const std::vector<std::shared_ptr<MapKeyframe>>& keyframes,
                                                 const std::function<SE3d(int)>& pose, GraphBuilder& builder,
                                                 GraphBuilder::Change& change, LoopStats& stats) {
  std::vector<LoopRecord> closed;
  const auto t0 = StageClock::now();
  if (options_.enabled && kf->features().size() > 0) {
    const int id = kf->id();
    const KeyframeDatabase::Exclude near = KeyframeDatabase::exclude_near(id, active_window_, true);
    const auto exclude = [&](int c) { return near(c) || c >= int(keyframes.size()) || builder.connected(c, id); };
    for (const PlaceCandidate& pc : places_->query(kf->features(), options_.candidates, exclude)) {
      if (pc.score < options_.min_score) break;  // best first
      ++stats.candidates;
      const MapKeyframe& cand = *keyframes[std::size_t(pc.keyframe_id)];
      PlaceRejection why = PlaceRejection::kNone;
      const std::optional<PlaceMatch> m = verifier_.verify(kf->features(), kf->frame().pyramid, cand, &why);
      if (!m) {
        ++stats.rejected;
        ++stats.rejections[to_string(why)];
        spdlog::debug("loop candidate keyframe {} for keyframe {} (score {:.3f}) rejected: {}", pc.keyframe_id, id,
                      pc.score, to_string(why));
        continue;
      }
      // m->T_kf: the new keyframe's pose in the candidate's camera, as measured.
      const SE3d map_rel = pose(pc.keyframe_id).inverse() * T_wk;
      const SE3d correction = map_rel.inverse() * m->T_kf;
      std::vector<PixelPair> pairs;  // x_i in the candidate, x_j in the new keyframe
      if (options_.reprojection)
        for (const PixelPair& p : m->inliers) {
          PixelPair s = p;
          std::swap(s.x_i, s.x_j);
          std::swap(s.keypoint_i, s.keypoint_j);
          pairs.push_back(s);
        }
      const double widen = loop_sigma_scale(options_, m->T_kf.translation().norm(), cand.snapshot()->median_depth);
      builder.connect_loop(keyframes[std::size_t(pc.keyframe_id)], kf, m->T_kf, widen * options_.sigma_translation,
                           widen * options_.sigma_rotation_deg * M_PI / 180.0, pairs, change);
      LoopRecord r;
      r.frame = kf->frame().id;
      r.keyframe = id;
      r.candidate = pc.keyframe_id;
      r.score = pc.score;
      r.matches = m->matches;
      r.pnp_inliers = int(m->inliers.size());
      r.inlier_ratio = m->track.inlier_ratio;
      r.correction_m = correction.translation().norm();
      r.correction_deg = rotation_deg(correction);
      spdlog::info("global loop closed: frame {}, keyframe {} -> keyframe {} (score {:.3f}, {} matches, {} PnP inliers, "
                   "tracking inliers {:.2f}): correction {:.1f} cm, {:.2f} deg",
                   r.frame, r.keyframe, r.candidate, r.score, r.matches, r.pnp_inliers, r.inlier_ratio,
                   100 * r.correction_m, r.correction_deg);
      closed.push_back(r);
      ++stats.closed;
      stats.loops.push_back(r);
    }
  }
  places_->add(kf->id(), kf->features());
  stats.ms += ms_since(t0);
  return closed;
}

}  // namespace df
