#pragma once
// Options of the report and the viewer (src/viz).
#include "core/options.h"

namespace df {

struct VizOptions {
  int max_points = 40000;          ///< points of map.ply embedded in the page (evenly subsampled)
  int position_decimals = 3;       ///< decimals of embedded positions [m] (3: millimetres)
  double frustum_size = 0.05;      ///< keyframe frustum depth, as a share of the trajectory's extent
  double frustum_fov_deg = 60;     ///< horizontal field of view drawn when summary.json has no "camera" (older runs)
  int plot_width = 900;            ///< [px] trajectory, ATE and timing plots
  int plot_height = 560;           ///< [px] each of them
  int sheet_columns = 3;           ///< keyframes per contact sheet row (each: rgb, depth, σ)
  int sheet_max_keyframes = 24;    ///< keyframes on the contact sheet (evenly chosen)

  void visit(OptionsVisitor& v) {
    v.field("max_points", max_points, "points of the map embedded in the report page, evenly subsampled");
    v.field("position_decimals", position_decimals, "decimals of embedded positions in metres");
    v.field("frustum_size", frustum_size, "keyframe frustum depth as a share of the trajectory's extent");
    v.field("frustum_fov_deg", frustum_fov_deg, "[deg] horizontal field of view of the drawn frustums");
    v.field("plot_width", plot_width, "[px] width of the report's plots");
    v.field("plot_height", plot_height, "[px] height of each report plot");
    v.field("sheet_columns", sheet_columns, "keyframes per row of the depth/sigma contact sheet");
    v.field("sheet_max_keyframes", sheet_max_keyframes, "keyframes shown on the contact sheet");
  }
};

}  // namespace df
