#pragma once
// The run's data as the page's JSON (embedded in report.html, served as /data.json by the
// viewer): the summary, the estimated trajectory, keyframe poses (for the frustums), the ground
// truth mapped into the estimate's frame by the inverse of ATE's Sim3 alignment, and the map
// points, evenly subsampled to VizOptions::max_points.
#include <nlohmann/json.hpp>
#include <optional>

#include "eval/ate.h"
#include "viz/run_folder.h"
#include "viz/viz_options.h"

namespace df {

/// Keys: summary, counts {frames, keyframes, one_way_frames, lost, relocalised, loops_local},
/// trajectory [x,y,z,…], keyframes [{index, t, p:[x,y,z], q:[x,y,z,w]}], groundtruth [x,y,z,…]
/// (empty without ground truth), ate {rmse_m, scale, pairs} or null, points {count_total,
/// positions [x,y,z,…], colours [r,g,b,…]}, frustum {size_m, fov_deg, camera: {fx, fy, cx, cy,
/// width, height} from summary.json's "camera", or null (then fov_deg and a 4:3 image are drawn)}.
nlohmann::json report_data(const RunFolder& run, const std::optional<AteResult>& ate, const VizOptions& options);

}  // namespace df
