#pragma once
// A keyframe's contribution to the fused point cloud (map.ply of `dfslam run`, `dfslam map
// export`): its decoded depth, the depth's standard deviation from the code's marginal covariance,
// and its points in the world frame. One implementation for the live system and for a saved map,
// so that both give the same cloud to the last bit.
#include <Eigen/Core>

#include "core/image.h"
#include "core/se3.h"
#include "factors/keyframe.h"
#include "io/point_cloud.h"
#include "slam/slam_options.h"

namespace df {

/// Per-pixel standard deviation of the level-0 depth [m] at `code` with code covariance `cov`
/// (code units²): σ_p² = J Σ_c Jᵀ, σ_d = a/p² · σ_p; 0 where the proximity is invalid.
ImageF depth_sigma_image(const Keyframe& keyframe, const Eigen::VectorXd& code, const Eigen::MatrixXd& cov);

/// Appends the points of one keyframe to `cloud`: every `cloud_stride`-th pixel of `depth` [m]
/// (level 0, camera `camera`) with σ_d / d at most `max_relative_sigma`, moved to the world by
/// T_wk, coloured from `colour`, with confidence exp(−(σ_d / d) / confidence_scale).
void add_keyframe_points(PointCloud& cloud, const PinholeCamera& camera, const ImageF& depth, const ImageF& sigma,
                         const ImageRgb8& colour, const SE3d& T_wk, const OutputOptions& options);

}  // namespace df
