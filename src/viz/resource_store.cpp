#include "viz/resource_store.h"

#include <stdexcept>

namespace df {

void ResourceStore::put(const std::string& path, std::string content_type, std::string body) {
  if (path.empty() || path[0] != '/') throw std::invalid_argument("resource path must start with '/': " + path);
  std::lock_guard<std::mutex> lock(mutex_);
  ++version_;
  resources_[path] = Resource{std::move(content_type), std::move(body), version_};
}

std::optional<Resource> ResourceStore::get(const std::string& path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = resources_.find(path);
  if (it == resources_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> ResourceStore::changed_since(std::uint64_t version) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> paths;
  for (const auto& [path, resource] : resources_)
    if (resource.version > version) paths.push_back(path);
  return paths;
}

std::uint64_t ResourceStore::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

}  // namespace df
