#include "factors/proximity_cache.h"

#include "factors/depth_warp.h"
#include "factors/keyframe.h"

namespace df {

ProximityCache& ProximityCache::operator=(const ProximityCache&) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  return *this;
}

std::shared_ptr<const std::vector<double>> ProximityCache::proximity(int level, const KeyframeLevel& l,
                                                                    const Eigen::VectorXd& code, int code_size) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    if (entries_[k].level != level || entries_[k].code.size() != code.size() || entries_[k].code != code) continue;
    Entry hit = std::move(entries_[k]);
    entries_.erase(entries_.begin() + long(k));
    entries_.push_back(std::move(hit));
    return entries_.back().proximity;
  }
  // One pass over J in memory order, in double as the factors' own decode.
  const int n = l.width() * l.height();
  auto p = std::make_shared<std::vector<double>>(static_cast<std::size_t>(n));
  for (int idx = 0; idx < n; ++idx)
    (*p)[std::size_t(idx)] = decode_proximity<double>(l.p0.data()[idx], l.jacobian(idx, code_size), code, code_size);
  if (int(entries_.size()) >= kEntries) entries_.erase(entries_.begin());
  entries_.push_back({level, code, p});
  return p;
}

}  // namespace df
