#include "track/odometry.h"

#include <algorithm>
#include <stdexcept>

#include "core/pyramid.h"
#include "track/keyframe_pyramid.h"
#include "track/relocaliser.h"

namespace df {

Odometry::Odometry(const OdometryOptions& options, const PinholeCamera& camera)
    : options_(options), camera_(camera), tracker_(options.tracker) {
  options_.pyramid_levels = std::max(options_.pyramid_levels, options_.tracker.levels);
}

void Odometry::add_keyframe(const ImageF& gray, const ImageF& depth, const SE3d& T_wk) {
  keyframes_.push_back(std::make_unique<TrackingProblem>(
      make_tracking_problem(make_keyframe_pyramid(gray, depth, camera_, options_.pyramid_levels, T_wk))));
  current_ = int(keyframes_.size()) - 1;
}

Odometry::Step Odometry::add_frame(const ImageF& gray, const ImageF* depth) {
  Step step;
  if (textured_fraction(gray, options_.min_gradient) < options_.min_textured_fraction) {
    step.track.lost = true;
    step.track.T_wc = T_wc_;
    step.lost_reason = LostReason::kNoGradient;
    return step;
  }
  if (keyframes_.empty()) {
    if (!depth) throw std::invalid_argument("Odometry: the first frame needs depth");
    if (valid_depth_pixels(*depth) < options_.tracker.min_pixels) {
      step.track.lost = true;
      step.lost_reason = LostReason::kNoDepth;
      return step;
    }
    add_keyframe(gray, *depth, SE3d());
    step.new_keyframe = true;
    step.track.lost = false;
    step.track.inlier_ratio = 1;
    return step;
  }
  const std::vector<ImageF> pyramid = build_pyramid(gray, options_.pyramid_levels);
  step.track = tracker_.track(*keyframes_[current_], pyramid, T_wc_);
  if (step.track.lost) {
    std::vector<const TrackingProblem*> all;
    for (const auto& k : keyframes_) all.push_back(k.get());
    const RelocalisationResult reloc = relocalise(tracker_, all, pyramid);
    if (reloc.keyframe >= 0) {
      // Refine at full resolution from the relocalised pose.
      const TrackResult refined = tracker_.track(*keyframes_[reloc.keyframe], pyramid, reloc.track.T_wc);
      if (!refined.lost) {
        current_ = reloc.keyframe;
        step.track = refined;
        step.relocalised = true;
      }
    }
  }
  if (step.track.lost) {
    step.track.T_wc = T_wc_;  // keep the last good pose
    step.lost_reason = LostReason::kTracking;
    return step;
  }
  T_wc_ = step.track.T_wc;
  const SE3d T_kf = keyframes_[current_]->T_wk.inverse() * T_wc_;
  const double rotation_deg = T_kf.log().tail<3>().norm() * 180 / 3.14159265358979323846;
  const bool far = T_kf.translation().norm() > options_.keyframe_max_translation ||
                   rotation_deg > options_.keyframe_max_rotation;
  if (depth && (far || step.track.inlier_ratio < options_.keyframe_min_inlier_ratio)) {
    add_keyframe(gray, *depth, T_wc_);
    step.new_keyframe = true;
  }
  return step;
}

}  // namespace df
