#include "factors/keyframe.h"

#include <stdexcept>
#include <string>

#include "core/pyramid.h"
#include "core/proximity.h"
#include "factors/depth_warp.h"

namespace df {
namespace {

void check_size(const ImageF& img, const KeyframeLevel& l, const char* what, int level) {
  if (img.width() != l.width() || img.height() != l.height())
    throw std::invalid_argument("Keyframe level " + std::to_string(level) + ": " + what + " is " +
                                std::to_string(img.width()) + "x" + std::to_string(img.height()) + ", image is " +
                                std::to_string(l.width()) + "x" + std::to_string(l.height()));
}

}  // namespace

Keyframe::Keyframe(std::vector<KeyframeLevel> levels, double avg_depth, int code_size)
    : levels_(std::move(levels)), avg_depth_(avg_depth), code_size_(code_size) {
  if (!(avg_depth > 0)) throw std::invalid_argument("Keyframe: avg_depth must be > 0");
  if (code_size < 0) throw std::invalid_argument("Keyframe: code_size must be >= 0");
  for (int l = 0; l < num_levels(); ++l) {
    const KeyframeLevel& k = levels_[l];
    if (k.image.empty()) throw std::invalid_argument("Keyframe level " + std::to_string(l) + ": no image");
    if (k.camera.width != k.width() || k.camera.height != k.height())
      throw std::invalid_argument("Keyframe level " + std::to_string(l) + ": camera size differs from the image");
    check_size(k.gx, k, "gx", l);
    check_size(k.gy, k, "gy", l);
    if (k.has_depth()) {
      check_size(k.p0, k, "p0", l);
      if (k.J.size() != k.image.size() * static_cast<std::size_t>(code_size))
        throw std::invalid_argument("Keyframe level " + std::to_string(l) + ": J has " + std::to_string(k.J.size()) +
                                    " entries, expected width*height*code_size");
    }
    if (k.has_uncertainty()) check_size(k.log_b, k, "log_b", l);
    if (k.has_depth() != levels_[0].has_depth())
      throw std::invalid_argument("Keyframe: every level or none must have depth");
  }
}

double Keyframe::proximity(int level, int x, int y, const Eigen::VectorXd& code) const {
  const KeyframeLevel& l = levels_[level];
  const int idx = y * l.width() + x;
  return decode_proximity<double>(l.p0.data()[idx], l.jacobian(idx, code_size_), code, code_size_);
}

double Keyframe::depth(int level, int x, int y, const Eigen::VectorXd& code) const {
  const double p = proximity(level, x, y, code);
  return valid_proximity(p) ? proximity_to_depth(p, avg_depth_) : 0.0;
}

ImageF Keyframe::proximity_image(int level, const Eigen::VectorXd& code) const {
  const KeyframeLevel& l = levels_[level];
  ImageF out(l.width(), l.height());
  for (int y = 0; y < l.height(); ++y)
    for (int x = 0; x < l.width(); ++x) out(x, y) = float(proximity(level, x, y, code));
  return out;
}

ImageF Keyframe::depth_image(int level, const Eigen::VectorXd& code) const {
  const KeyframeLevel& l = levels_[level];
  ImageF out(l.width(), l.height());
  for (int y = 0; y < l.height(); ++y)
    for (int x = 0; x < l.width(); ++x) out(x, y) = float(depth(level, x, y, code));
  return out;
}

Keyframe make_keyframe(const ImageF& image, const PinholeCamera& camera, std::vector<ProximityLevel> depth,
                       double avg_depth, int code_size, int levels) {
  const int n = depth.empty() ? levels : static_cast<int>(depth.size());
  if (n < 1) throw std::invalid_argument("make_keyframe: at least one level");
  return make_keyframe(build_pyramid(image, n), camera, std::move(depth), avg_depth, code_size, levels);
}

Keyframe make_keyframe(const std::vector<ImageF>& pyramid, const PinholeCamera& camera,
                       std::vector<ProximityLevel> depth, double avg_depth, int code_size, int levels) {
  const int n = depth.empty() ? levels : static_cast<int>(depth.size());
  if (n < 1) throw std::invalid_argument("make_keyframe: at least one level");
  if (static_cast<int>(pyramid.size()) < n) throw std::invalid_argument("make_keyframe: the pyramid has too few levels");
  std::vector<KeyframeLevel> out(n);
  for (int l = 0; l < n; ++l) {
    KeyframeLevel& k = out[l];
    k.camera = camera.at_level(l);
    k.image = pyramid[l];
    ImageGradients g = compute_gradients(k.image);
    k.gx = std::move(g.dx);
    k.gy = std::move(g.dy);
    if (!depth.empty()) {
      k.p0 = std::move(depth[l].p0);
      k.J = std::move(depth[l].J);
      k.log_b = std::move(depth[l].log_b);
    }
  }
  return Keyframe(std::move(out), avg_depth, code_size);
}

}  // namespace df
