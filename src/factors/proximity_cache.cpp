#include "factors/proximity_cache.h"

#include "factors/depth_warp.h"
#include "factors/keyframe.h"

#include <limits>

namespace df {

ProximityCache& ProximityCache::operator=(const ProximityCache&) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  return *this;
}

std::shared_ptr<const std::vector<double>> ProximityCache::proximity(
    int level, const KeyframeLevel& l, const Eigen::VectorXd& code, int code_size,
    const std::shared_ptr<const std::vector<int>>& pixels) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const Entry& e = entries_[k];
    if (e.level != level || e.pixels != pixels || e.code.size() != code.size() || e.code != code) continue;
    Entry hit = std::move(entries_[k]);
    entries_.erase(entries_.begin() + long(k));
    entries_.push_back(std::move(hit));
    return entries_.back().proximity;
  }
  // One pass over J in memory order (the selected rows of it), in double as the factors' own decode.
  const int n = l.width() * l.height();
  const auto decode = [&](int idx) {
    return decode_proximity<double>(l.p0.data()[idx], l.jacobian(idx, code_size), code, code_size);
  };
  std::shared_ptr<std::vector<double>> p;
  if (pixels) {
    p = std::make_shared<std::vector<double>>(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
    for (int idx : *pixels) (*p)[std::size_t(idx)] = decode(idx);
  } else {
    p = std::make_shared<std::vector<double>>(static_cast<std::size_t>(n));
    for (int idx = 0; idx < n; ++idx) (*p)[std::size_t(idx)] = decode(idx);
  }
  if (int(entries_.size()) >= kEntries) entries_.erase(entries_.begin());
  entries_.push_back({level, code, pixels, p});
  return p;
}

}  // namespace df
