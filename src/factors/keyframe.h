#pragma once
// What the factors need of a keyframe, per pyramid level: the grayscale image [0, 1] and its
// gradients [intensity / px], the proximity of the zero code p0, the code Jacobian J = ∂p/∂c, the log
// Laplace scale of the proximity log b, and the level's camera. Depth is decoded on demand:
//   p(x, c) = p0(x) + J(x)·c,   d = a (1 − p) / p [m, along the optical axis],
// invalid where p ∉ (0, 1). The network module fills p0, J and log b (its Prediction has exactly
// these per level); `a` (avg_depth) comes from the network's config.
//
// A one-way frame that only appears as frame j of a photometric factor needs no depth: its levels
// may leave p0, J and log_b empty.
#include <Eigen/Core>
#include <vector>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "factors/pixel_selection.h"
#include "factors/proximity_cache.h"

namespace df {

struct KeyframeLevel {
  PinholeCamera camera;  ///< camera of this level (core's PinholeCamera::at_level)
  ImageF image;          ///< grayscale [0, 1]
  ImageF gx, gy;         ///< ∂I/∂x, ∂I/∂y by central differences (core/pyramid.h compute_gradients)
  ImageF p0;             ///< proximity of the zero code; empty: no depth
  std::vector<float> J;  ///< ∂p/∂c, width·height × code size, row-major per pixel: J[(y·w + x)·C + k]
  ImageF log_b;          ///< log of the Laplace scale of the proximity; empty: none given

  int width() const { return image.width(); }
  int height() const { return image.height(); }
  bool has_depth() const { return !p0.empty(); }
  bool has_uncertainty() const { return !log_b.empty(); }
  /// The code Jacobian row of pixel index y·w + x (code size floats).
  const float* jacobian(int index, int code_size) const {
    return J.data() + static_cast<std::size_t>(index) * code_size;
  }
};

/// The network's output at one level (what src/net's Prediction holds per level).
struct ProximityLevel {
  ImageF p0;
  std::vector<float> J;
  ImageF log_b;
};

class Keyframe {
 public:
  Keyframe() = default;
  /// Takes complete levels; throws std::invalid_argument when sizes disagree (images, gradients,
  /// p0, log_b of one size per level; J of width·height·code_size; avg_depth > 0).
  Keyframe(std::vector<KeyframeLevel> levels, double avg_depth, int code_size);

  int num_levels() const { return static_cast<int>(levels_.size()); }
  const KeyframeLevel& level(int l) const { return levels_[l]; }
  double avg_depth() const { return avg_depth_; }  ///< a [m] of p = a / (a + d)
  int code_size() const { return code_size_; }
  bool has_depth() const { return !levels_.empty() && levels_[0].has_depth(); }

  /// p0 + J·code at integer pixel (x, y) of `level`.
  double proximity(int level, int x, int y, const Eigen::VectorXd& code) const;
  /// Depth [m] at (x, y), or 0 where the proximity is invalid.
  double depth(int level, int x, int y, const Eigen::VectorXd& code) const;
  /// The whole decoded proximity / depth map of a level (depth 0 where invalid).
  ImageF proximity_image(int level, const Eigen::VectorXd& code) const;
  ImageF depth_image(int level, const Eigen::VectorXd& code) const;
  /// The proximity of every pixel of `level` at `code` (row-major, like proximity_image), or of
  /// `pixels` only (NaN elsewhere), shared with the other callers at the same level, code and pixel
  /// set (factors/proximity_cache.h). Thread-safe.
  std::shared_ptr<const std::vector<double>> shared_proximity(
      int level, const Eigen::VectorXd& code, const std::shared_ptr<const std::vector<int>>& pixels = nullptr) const {
    return proximity_cache_.proximity(level, levels_[level], code, code_size_, pixels);
  }
  /// The `share` of `level`'s pixels with the largest image gradient (factors/pixel_selection.h),
  /// chosen once and shared by every factor from this keyframe. Thread-safe.
  std::shared_ptr<const std::vector<int>> strongest_pixels(int level, double share) const {
    return pixel_selection_.strongest(level, levels_[level], share);
  }

 private:
  std::vector<KeyframeLevel> levels_;
  double avg_depth_ = 0;
  int code_size_ = 0;
  ProximityCache proximity_cache_;
  PixelSelectionCache pixel_selection_;
};

/// A keyframe from its level-0 image and camera: the image pyramid (core/pyramid.h, as many levels
/// as `depth` has) and gradients are computed here, p0 / J / log b taken from `depth` (level l of
/// size ceil(w/2^l) × ceil(h/2^l)). With `depth` empty, `levels` gives the number of levels of a
/// frame without depth.
Keyframe make_keyframe(const ImageF& image, const PinholeCamera& camera, std::vector<ProximityLevel> depth,
                       double avg_depth, int code_size, int levels = 0);
/// The same from an image pyramid already built by core's build_pyramid (level 0 at the camera's
/// size, at least as many levels as used), so a frame's pyramid is not built twice.
Keyframe make_keyframe(const std::vector<ImageF>& pyramid, const PinholeCamera& camera,
                       std::vector<ProximityLevel> depth, double avg_depth, int code_size, int levels = 0);

}  // namespace df
