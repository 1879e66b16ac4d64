#pragma once
// Ground truth of place recognition: whether two frames with known poses and depth see the same
// place. Two frames are the same place when their camera centres are at most
// SamePlaceOptions::max_distance apart and each sees at least min_overlap of what the other sees:
// the overlap of a in b is the fraction of a's pixels with valid depth (sampled every
// sample_step pixels) whose 3D point projects inside b, in front of it, and not occluded there
// (b's depth at that pixel within depth_tolerance, relatively, of the point's depth in b; a pixel
// of b without depth counts as visible).
#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/se3.h"
#include "place/place_options.h"

namespace df {

struct PlaceView {
  PinholeCamera camera;  ///< of the depth image
  SE3d T_wc;             ///< ground truth, camera to world [m]
  ImageF depth;          ///< [m], 0 = no measurement; camera.width × camera.height
};

/// Fraction in [0, 1] of a's depth-valid samples seen by b (0 when a has none).
double view_overlap(const PlaceView& a, const PlaceView& b, const SamePlaceOptions& options);

/// The same-place test above.
bool same_place(const PlaceView& a, const PlaceView& b, const SamePlaceOptions& options);

}  // namespace df
