#pragma once
// The keyframe contact sheet (PNG): for each keyframe shown, its colour image, its depth and its
// depth σ in colour maps (turbo for depth, inferno for σ; black = no value), with one scale bar
// per map along the bottom. Presentation only.
#include <string>
#include <vector>

#include "viz/run_folder.h"
#include "viz/viz_options.h"

namespace df {

/// At most options.sheet_max_keyframes keyframes, evenly chosen. InputError naming the image file
/// that cannot be read. Empty string when `keyframes` is empty.
std::string render_keyframe_sheet_png(const std::vector<KeyframeImageFiles>& keyframes, const VizOptions& options);

}  // namespace df
