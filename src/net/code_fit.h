#pragma once
// How well the code manifold represents a depth map: the code minimising
//   Σ_valid (P0(x) + J(x)·c − p*(x))² + λ‖c‖²
// (regularised linear least squares, exact because the decoder is affine in c).
#include <Eigen/Core>

#include "core/image.h"
#include "net/depth_net.h"

namespace df::net {

/// `target` is proximity at level `level` (0 or outside (0, 1) = no ground truth).
Eigen::VectorXf fit_code(const Prediction& prediction, const ImageF& target, int level, double lambda);

/// Depth [m] → proximity with the network's `a` (0 where the depth is missing).
ImageF depth_to_proximity(const NetConfig& config, const ImageF& depth);

}  // namespace df::net
