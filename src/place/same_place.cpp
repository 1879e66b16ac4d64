#include "place/same_place.h"

#include <algorithm>
#include <cmath>

namespace df {

double view_overlap(const PlaceView& a, const PlaceView& b, const SamePlaceOptions& o) {
  const SE3d T_ba = b.T_wc.inverse() * a.T_wc;
  int valid = 0, seen = 0;
  for (int y = o.sample_step / 2; y < a.depth.height(); y += o.sample_step)
    for (int x = o.sample_step / 2; x < a.depth.width(); x += o.sample_step) {
      const double z = a.depth(x, y);
      if (!(z > 0) || !std::isfinite(z)) continue;
      ++valid;
      const Eigen::Vector3d p_b = T_ba * a.camera.unproject(Eigen::Vector2d(x, y), z);
      if (p_b.z() <= 0) continue;
      const Eigen::Vector2d px = b.camera.project(p_b);
      if (!b.camera.in_image(px)) continue;
      const int bx = std::clamp(static_cast<int>(std::lround(px.x())), 0, b.depth.width() - 1);
      const int by = std::clamp(static_cast<int>(std::lround(px.y())), 0, b.depth.height() - 1);
      const double zb = b.depth(bx, by);
      if (zb > 0 && std::abs(zb - p_b.z()) > o.depth_tolerance * p_b.z()) continue;  // occluded (or not seen)
      ++seen;
    }
  return valid == 0 ? 0.0 : static_cast<double>(seen) / valid;
}

bool same_place(const PlaceView& a, const PlaceView& b, const SamePlaceOptions& o) {
  if ((a.T_wc.translation() - b.T_wc.translation()).norm() > o.max_distance) return false;
  return std::min(view_overlap(a, b, o), view_overlap(b, a, o)) >= o.min_overlap;
}

}  // namespace df
