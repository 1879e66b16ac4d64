#pragma once
// The pixels a photometric factor from a keyframe uses when it uses a share of them
// (PhotometricOptions::pixel_share): those of largest image gradient magnitude. The choice depends
// on the keyframe's level and the share only, so every factor from one keyframe (its pairs, their
// levels as the schedule moves on, its one-way frames) shares one selection instead of sorting the
// level's pixels again (2 % of a run's time before, docs/slam.md).
#include <memory>
#include <mutex>
#include <vector>

namespace df {

struct KeyframeLevel;

/// The ceil(share · width · height) pixel indices (row-major) of `level` with the largest
/// |∇I|², ties broken by the smaller index (deterministic), in increasing order (memory order).
std::vector<int> strongest_gradient_pixels(const KeyframeLevel& level, double share);

/// strongest_gradient_pixels per (level, share), computed once. Thread-safe.
class PixelSelectionCache {
 public:
  PixelSelectionCache() = default;
  // A copied keyframe starts with an empty cache: its levels may be changed before use.
  PixelSelectionCache(const PixelSelectionCache&) {}
  PixelSelectionCache& operator=(const PixelSelectionCache&);

  std::shared_ptr<const std::vector<int>> strongest(int level_index, const KeyframeLevel& level, double share) const;

 private:
  struct Entry {
    int level;
    double share;
    std::shared_ptr<const std::vector<int>> pixels;
  };
  mutable std::mutex mutex_;
  mutable std::vector<Entry> entries_;
};

}  // namespace df
