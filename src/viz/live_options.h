#pragma once
// Options of the live viewer (`dfslam run --view`, src/viz/live_publisher.h).
#include "core/options.h"

namespace df {

struct LiveViewOptions {
  int cloud_stride = 4;            ///< every n-th pixel (both axes) of a keyframe's depth becomes a point
  int frame_width = 320;           ///< [px] the current frame is shown scaled down to this width (never up)
  int png_compression = 1;         ///< zlib level of the live PNGs (1: fast; the publisher runs on the SLAM thread)
  int frame_jpeg_quality = 80;     ///< JPEG quality of the current frame (a photo: JPEG is ~10x smaller than PNG)
  int poll_ms = 300;               ///< [ms] how often the page asks /api/version for what changed
  double frustum_size = 0.05;      ///< keyframe frustum depth, as a share of the keyframes' extent
  int position_decimals = 4;       ///< decimals of positions in the JSON resources [m]
  /// A keyframe's cloud is sent again while running only when a code entry moved by more than this
  /// (code units, ~N(0, 1)) since it was last sent; at the end of the run, on any change.
  double cloud_code_tolerance = 1e-2;

  void visit(OptionsVisitor& v) {
    v.field("cloud_stride", cloud_stride, "every n-th pixel of a keyframe's depth becomes a live point", Range::between(1, 64));
    v.field("frame_width", frame_width, "[px] width the live current frame is scaled down to", Range::between(16, 4096));
    v.field("png_compression", png_compression, "zlib level of the live viewer's PNGs", Range::between(0, 9));
    v.field("frame_jpeg_quality", frame_jpeg_quality, "JPEG quality of the live current frame", Range::between(1, 100));
    v.field("poll_ms", poll_ms, "[ms] how often the live page polls for changes", Range::between(20, 10000));
    v.field("frustum_size", frustum_size, "live keyframe frustum depth as a share of the keyframes' extent");
    v.field("position_decimals", position_decimals, "decimals of positions in metres sent to the live page");
    v.field("cloud_code_tolerance", cloud_code_tolerance,
            "code change (max entry) before a live keyframe cloud is sent again", Range::at_least(0));
  }
};

}  // namespace df
