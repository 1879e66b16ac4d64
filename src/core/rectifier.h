#pragma once
// Maps frames of an input camera (any distortion, any size) onto the network camera: undistort,
// scale and crop, e.g. 640×480 TUM fr1 → 256×192 pinhole. The remap tables are computed once per
// sequence; each frame is then one cv::remap.
#include <memory>

#include "core/camera_model.h"
#include "core/image.h"
#include "core/options.h"

namespace df {

struct RectifierOptions {
  int width = 256;   ///< network image width [pixels]
  int height = 192;  ///< network image height [pixels]
  void visit(OptionsVisitor& v) {
    v.field("width", width, "network image width [pixels]", Range::between(8, 8192));
    v.field("height", height, "network image height [pixels]", Range::between(8, 8192));
  }
};

/// The default target for an input camera: same focal lengths scaled so that the target image is
/// covered by the input (scale s = max(W/w, H/h)), centred crop, no distortion.
PinholeCamera fit_target_camera(const CameraModel& input, int width, int height);

class Rectifier {
 public:
  Rectifier(const CameraModel& input, const PinholeCamera& target);
  ~Rectifier();
  Rectifier(Rectifier&&) noexcept;
  Rectifier& operator=(Rectifier&&) noexcept;

  const CameraModel& input() const;
  const PinholeCamera& target() const;

  /// Bilinear resampling; pixels whose source falls outside the input are 0.
  ImageF rectify(const ImageF& img) const;
  ImageRgb8 rectify(const ImageRgb8& img) const;
  /// Depth [metres] resampled by nearest neighbour (interpolation across edges would invent depth).
  /// `depth_camera` is the depth sensor's camera when it differs from the colour one (ScanNet).
  ImageF rectify_depth(const ImageF& depth) const;
  ImageF rectify_depth(const ImageF& depth, const CameraModel& depth_camera) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace df
