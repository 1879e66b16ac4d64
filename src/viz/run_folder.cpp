#include "viz/run_folder.h"

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "io/ply_file.h"
#include "io/trajectory_file.h"

namespace df {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path required_file(const fs::path& dir, const std::string& name) {
  fs::path path = dir / name;
  if (!fs::is_regular_file(path))
    throw InputError(path.string(), "missing: not a run folder written by `dfslam run` (no " + name + ")");
  return path;
}

int count_entry_lines(const std::string& text) {
  int count = 0;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') ++count;
  }
  return count;
}

std::vector<KeyframeImageFiles> list_keyframe_images(const fs::path& folder) {
  std::map<int, KeyframeImageFiles> by_index;
  if (!fs::is_directory(folder)) return {};
  const std::regex name(R"((\d{6})_(rgb|depth|sigma)\.png)");
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (!entry.is_regular_file() || !std::regex_match(file, match, name)) continue;
    const int index = std::stoi(match[1].str());
    KeyframeImageFiles& files = by_index[index];
    files.index = index;
    const std::string kind = match[2].str();
    (kind == "rgb" ? files.rgb : kind == "depth" ? files.depth : files.sigma) = entry.path();
  }
  std::vector<KeyframeImageFiles> result;
  for (auto& [index, files] : by_index) result.push_back(files);
  return result;
}

}  // namespace

RunFolder read_run_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "not a folder (expected a `dfslam run --out` folder)");
  RunFolder run;
  run.dir = dir;

  const fs::path summary_path = required_file(dir, "summary.json");
  try {
    run.summary = nlohmann::json::parse(read_text(summary_path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(summary_path.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!run.summary.is_object()) throw InputError(summary_path.string(), "not a JSON object");

  std::vector<std::string> warnings;  // skipped lines are the TUM readers' business, not ours
  run.trajectory = read_tum_trajectory(required_file(dir, "trajectory.txt"), &warnings);
  run.keyframes = read_tum_trajectory(required_file(dir, "keyframes.txt"), &warnings);
  if (fs::is_regular_file(dir / "lost_frames.txt")) run.lost_frame_lines = count_entry_lines(read_text(dir / "lost_frames.txt"));
  if (fs::is_regular_file(dir / "map.ply")) run.map = read_ply((dir / "map.ply").string());
  run.keyframe_images = list_keyframe_images(dir / "keyframes");
  return run;
}

long summary_count(const RunFolder& run, const std::string& key) {
  auto it = run.summary.find(key);
  if (it == run.summary.end() || it->is_null()) return 0;
  if (!it->is_number()) throw InputError((run.dir / "summary.json").string(), 0, key, "not a number");
  return it->get<long>();
}

}  // namespace df
