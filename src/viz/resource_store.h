#pragma once
// What the viewer serves: a fixed set of resources by URL path (the page, its data, its plots),
// never files looked up from a request. Thread-safe: the HTTP threads read while an owner may
// replace resources, so a later live viewer (`dfslam run --view`) can put what changed (e.g. a new
// /data.json or keyframe image) and clients can ask for the version to fetch only what is newer.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace df {

struct Resource {
  std::string content_type;
  std::string body;
  std::uint64_t version = 0;  ///< the store's version when this resource was last put
};

class ResourceStore {
 public:
  /// Adds or replaces the resource at `path` (starting with '/') and bumps the store's version.
  void put(const std::string& path, std::string content_type, std::string body);
  std::optional<Resource> get(const std::string& path) const;
  /// Paths of resources put after `version` (all for 0), sorted.
  std::vector<std::string> changed_since(std::uint64_t version) const;
  std::uint64_t version() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Resource> resources_;
  std::uint64_t version_ = 0;
};

}  // namespace df
