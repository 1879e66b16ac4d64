#pragma once
// Frame-to-keyframe visual odometry with sensor (or ground-truth) depth: every frame is tracked
// against the current keyframe from the previous pose; a frame with depth becomes the new keyframe
// when the inlier ratio drops or the pose moves too far from the keyframe; a lost frame is
// relocalised against every keyframe. The first end-to-end odometry (`dfslam track`).
#include <memory>
#include <vector>

#include "core/image.h"
#include "core/options.h"
#include "core/pinhole_camera.h"
#include "track/frame_usability.h"
#include "track/tracker.h"

namespace df {

struct OdometryOptions {
  TrackerOptions tracker;
  double keyframe_min_inlier_ratio = 0.75;  ///< below: the frame becomes a keyframe
  double keyframe_max_translation = 0.10;   ///< [m] beyond this from the keyframe: new keyframe
  double keyframe_max_rotation = 8;         ///< [deg] beyond this from the keyframe: new keyframe
  int pyramid_levels = 4;                   ///< levels built per frame (≥ tracker.levels)
  /// A frame needs this fraction of its pixels with gradient ≥ min_gradient to be tracked: a black
  /// or blank frame fits every pose with zero error (track/frame_usability.h). Textured real and
  /// synthetic frames have tens of percent; a black one has none.
  double min_gradient = 0.01;               ///< [intensity per pixel] (2.5 gray levels)
  double min_textured_fraction = 0.01;

  void visit(OptionsVisitor& v) {
    v.section("tracker", tracker, "dense SE3 frame-to-keyframe alignment");
    v.field("keyframe_min_inlier_ratio", keyframe_min_inlier_ratio, "below this inlier ratio a new keyframe is made", Range::probability());
    v.field("keyframe_max_translation", keyframe_max_translation, "[m] distance from the keyframe that makes a new one", Range::above(0));
    v.field("keyframe_max_rotation", keyframe_max_rotation, "[deg] rotation from the keyframe that makes a new one", Range::above(0));
    v.field("pyramid_levels", pyramid_levels, "pyramid levels built per frame, >= tracker.levels", Range::between(1, 16));
    v.field("min_gradient", min_gradient, "[intensity/pixel] gradient that makes a pixel textured", Range::above(0));
    v.field("min_textured_fraction", min_textured_fraction,
            "frames with fewer textured pixels than this fraction are lost (no image gradient)", Range::probability());
  }
};

class Odometry {
 public:
  Odometry(const OdometryOptions& options, const PinholeCamera& camera);

  struct Step {
    TrackResult track;          ///< T_wc of this frame (the previous pose when lost)
    LostReason lost_reason = LostReason::kNone;  ///< why track.lost is set
    bool new_keyframe = false;  ///< this frame became a keyframe
    bool relocalised = false;   ///< tracking was lost and relocalisation recovered it
  };

  /// `gray` on the network camera [0,1]; `depth` [m] on the same camera or null. The first frame
  /// needs depth: it is the first keyframe, at the identity. A frame without image gradient is
  /// lost (kNoGradient); so is a would-be first keyframe with too little valid depth (kNoDepth),
  /// and the next frame is tried as the first keyframe instead.
  Step add_frame(const ImageF& gray, const ImageF* depth);

  /// Whether the first keyframe exists (poses are relative to it).
  bool started() const { return !keyframes_.empty(); }
  int num_keyframes() const { return static_cast<int>(keyframes_.size()); }

 private:
  void add_keyframe(const ImageF& gray, const ImageF& depth, const SE3d& T_wk);

  OdometryOptions options_;
  PinholeCamera camera_;
  Tracker tracker_;
  std::vector<std::unique_ptr<TrackingProblem>> keyframes_;
  int current_ = -1;
  SE3d T_wc_;
};

}  // namespace df
