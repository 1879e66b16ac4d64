#pragma once
// A saved map (`dfslam run --save-map`, slam/map_file.h) seen as a finished run folder, so that
// `dfslam view` and `dfslam report` show a map file as they show a run: its frames' trajectory
// (T_wk of the keyframe · T_kc), the keyframes, the fused cloud (as map export writes it) and the
// camera. A map has no timings, no keyframe images and no ATE of its own; the report leaves those
// out (ground truth only with --groundtruth).
#include <filesystem>

#include "slam/slam_options.h"
#include "viz/run_folder.h"
#include "viz/run_report.h"

namespace df::app {

/// True when `path` is a regular file (a map) rather than a run folder.
bool is_map_file(const std::filesystem::path& path);

/// Loads the map file (InputError naming it when it is not a valid map) and builds its run view.
RunFolder run_folder_of_map(const std::filesystem::path& file, const OutputOptions& output);

/// The report of a run folder, or of a map file (titled "dfslam map NAME").
BuiltReport build_report_of_run_or_map(const std::filesystem::path& path, const OutputOptions& output,
                                       const ReportOptions& options);

}  // namespace df::app
