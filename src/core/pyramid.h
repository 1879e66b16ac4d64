#pragma once
// Gaussian image pyramid: level 0 is the input (the network resolution, 256×192 by default), each
// further level is smoothed with the 5×5 Gaussian [1 4 6 4 1]/16 ⊗ [1 4 6 4 1]/16 and decimated by
// 2 (size rounds up), i.e. cv::pyrDown.
#include <vector>

#include "core/image.h"
#include "core/options.h"

namespace df {

struct PyramidOptions {
  int levels = 4;  ///< 256×192, 128×96, 64×48, 32×24
  void visit(OptionsVisitor& v) { v.field("levels", levels, "number of pyramid levels, >= 1", Range::between(1, 16)); }
};

/// Levels [0, n) of an image; level i has size ceil(w / 2^i) × ceil(h / 2^i).
std::vector<ImageF> build_pyramid(const ImageF& level0, int levels);

/// Image gradients by central differences, ∂I/∂x = (I(x+1) − I(x−1)) / 2 (one-sided at the border).
struct ImageGradients {
  ImageF dx, dy;
};
ImageGradients compute_gradients(const ImageF& img);

}  // namespace df
