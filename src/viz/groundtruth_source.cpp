#include "viz/groundtruth_source.h"

#include "core/error.h"

namespace df {

std::optional<std::filesystem::path> find_groundtruth(const RunFolder& run, const std::filesystem::path& explicit_path) {
  namespace fs = std::filesystem;
  if (!explicit_path.empty()) {
    if (!fs::is_regular_file(explicit_path)) throw InputError(explicit_path.string(), "ground truth file not found");
    return explicit_path;
  }
  auto source = run.summary.find("source");
  if (source == run.summary.end() || !source->is_string()) return std::nullopt;
  const fs::path folder = source->get<std::string>();
  std::vector<fs::path> candidates{folder / "groundtruth.txt"};
  if (folder.is_relative()) candidates.push_back(run.dir.parent_path() / folder / "groundtruth.txt");
  for (const fs::path& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
  }
  return std::nullopt;
}

}  // namespace df
