#pragma once
// Whether a frame can be tracked at all, decided before the solver runs. Dense alignment needs
// image gradient: on a frame without it (black, saturated, lens cap on) every pose explains the
// image equally well, so the solver returns the starting pose with zero error and the frame would
// look perfectly tracked. A keyframe also needs depth on enough pixels. Either failure is reported
// as a lost frame with its reason, never as a pose.
#include "core/image.h"

namespace df {

enum class LostReason {
  kNone,         ///< not lost
  kNoGradient,   ///< too few pixels with image gradient (e.g. a black frame)
  kNoDepth,      ///< a would-be first keyframe with too few pixels of valid depth
  kTracking,     ///< the alignment failed its inlier or error test and relocalisation did not recover
};

/// "no image gradient", "no valid depth", "tracking failed", or "" for kNone.
const char* to_string(LostReason reason);

/// Fraction of the pixels of `gray` (intensities in [0, 1]) whose central-difference gradient
/// magnitude (|dI/dx| + |dI/dy|) is at least `min_gradient`; 0 for images smaller than 3x3.
double textured_fraction(const ImageF& gray, double min_gradient);

/// Pixels with finite depth > 0.
int valid_depth_pixels(const ImageF& depth);

}  // namespace df
