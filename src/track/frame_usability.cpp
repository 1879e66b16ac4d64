#include "track/frame_usability.h"

#include <cmath>

namespace df {

const char* to_string(LostReason reason) {
  switch (reason) {
    case LostReason::kNone: return "";
    case LostReason::kNoGradient: return "no image gradient";
    case LostReason::kNoDepth: return "no valid depth";
    case LostReason::kTracking: return "tracking failed";
  }
  return "";
}

double textured_fraction(const ImageF& gray, double min_gradient) {
  const int w = gray.width(), h = gray.height();
  if (w < 3 || h < 3) return 0;
  long textured = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const double gx = 0.5 * (gray(x + 1, y) - gray(x - 1, y));
      const double gy = 0.5 * (gray(x, y + 1) - gray(x, y - 1));
      if (std::abs(gx) + std::abs(gy) >= min_gradient) ++textured;
    }
  return static_cast<double>(textured) / (static_cast<double>(w) * h);
}

int valid_depth_pixels(const ImageF& depth) {
  int n = 0;
  for (std::size_t k = 0; k < depth.size(); ++k) n += std::isfinite(depth.data()[k]) && depth.data()[k] > 0;
  return n;
}

}  // namespace df
