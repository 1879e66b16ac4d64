#pragma once
// A finished run's output folder (`dfslam run --out DIR`, slam/run_outputs.h), read back for the
// report and the viewer. Reading checks every file it needs and names the one that is missing or
// malformed (InputError), so that a bad folder gives one clear message.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "io/point_cloud.h"

namespace df {

/// The image files of one keyframe (keyframes/NNNNNN_{rgb,depth,sigma}.png).
struct KeyframeImageFiles {
  int index = 0;
  std::filesystem::path rgb, depth, sigma;  ///< each may be empty when the file is absent
};

struct RunFolder {
  std::filesystem::path dir;
  nlohmann::json summary;      ///< summary.json
  Trajectory trajectory;       ///< trajectory.txt
  Trajectory keyframes;        ///< keyframes.txt
  int lost_frame_lines = 0;    ///< entries in lost_frames.txt (0 when the file is absent)
  PointCloud map;              ///< map.ply (empty when the file is absent)
  std::vector<KeyframeImageFiles> keyframe_images;  ///< in index order
};

/// Reads the run folder `dir`. summary.json, trajectory.txt and keyframes.txt are required;
/// map.ply, lost_frames.txt and keyframes/ are optional (a run may have no map yet). Throws
/// InputError naming the folder or the file.
RunFolder read_run_folder(const std::filesystem::path& dir);

/// A count from summary.json (0 when absent; InputError naming summary.json when not a number).
long summary_count(const RunFolder& run, const std::string& key);

}  // namespace df
