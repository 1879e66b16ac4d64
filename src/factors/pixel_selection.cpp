#include "factors/pixel_selection.h"

#include <algorithm>
#include <cmath>

#include "factors/keyframe.h"

namespace df {

std::vector<int> strongest_gradient_pixels(const KeyframeLevel& level, double share) {
  const int count = level.width() * level.height();
  std::vector<float> g2(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) g2[k] = level.gx.data()[k] * level.gx.data()[k] + level.gy.data()[k] * level.gy.data()[k];
  std::vector<int> pixels(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) pixels[k] = k;
  const int keep = std::min(count, std::max(1, int(std::ceil(share * count))));
  std::nth_element(pixels.begin(), pixels.begin() + (keep - 1), pixels.end(),
                   [&](int a, int b) { return g2[a] > g2[b] || (g2[a] == g2[b] && a < b); });
  pixels.resize(static_cast<std::size_t>(keep));
  std::sort(pixels.begin(), pixels.end());
  return pixels;
}

PixelSelectionCache& PixelSelectionCache::operator=(const PixelSelectionCache&) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  return *this;
}

std::shared_ptr<const std::vector<int>> PixelSelectionCache::strongest(int level_index, const KeyframeLevel& level,
                                                                     double share) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Entry& e : entries_)
    if (e.level == level_index && e.share == share) return e.pixels;
  entries_.push_back({level_index, share, std::make_shared<const std::vector<int>>(strongest_gradient_pixels(level, share))});
  return entries_.back().pixels;
}

}  // namespace df
