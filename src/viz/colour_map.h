#pragma once
// A value image (depth or σ in metres, 0 = no value) as a colour-mapped PNG with a scale bar
// under it: the live viewer's depth and σ panels. Presentation only.
#include <string>

#include "core/image.h"

namespace df {

enum class ColourMap { kTurbo, kInferno };

struct ColourMapRange {
  double low = 0, high = 1;  ///< [m] the ends of the colour scale
};

/// The colour scale runs from the 1st to the 99th percentile of the positive values (from 0 with
/// `from_zero`, for σ); pixels without a value are black. `name` labels the bar ("depth [m]").
/// Empty string for an empty image.
std::string colour_map_png(const ImageF& values, ColourMap map, bool from_zero, const std::string& name,
                           int png_compression, ColourMapRange* range = nullptr);

}  // namespace df
