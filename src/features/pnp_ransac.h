#pragma once
// Absolute pose of a camera from 3D points and their pixels (perspective-n-point) inside RANSAC:
// the coarse start of a far loop closure or a relocalisation, whose poses are beyond the basin of
// direct alignment. Points are in some reference frame m (e.g. a keyframe's camera [m]); the result
// maps them into the query camera q. OpenCV's USAC framework (fixed seed: deterministic) with the
// P3P minimal solver, refined on the inliers. OpenCV stays in the .cpp file.
#include <Eigen/Core>
#include <vector>

#include "core/pinhole_camera.h"
#include "core/se3.h"

namespace df {

struct PnpOptions {
  double threshold = 3.0;      ///< [pixels] reprojection error of an inlier
  double confidence = 0.999;   ///< RANSAC confidence that the model is outlier-free
  int max_iterations = 500;    ///< RANSAC iteration cap
  int min_inliers = 20;        ///< fewer inliers: no pose
};

struct PnpResult {
  bool valid = false;        ///< enough inliers (PnpOptions::min_inliers)
  SE3d T_qm;                 ///< maps points of frame m into the query camera q
  std::vector<int> inliers;  ///< indices into the inputs, increasing
};

/// `points_m[k]` [m] is seen at `pixels_q[k]` [pixels] by `camera` (undistorted). Sizes must agree
/// (std::invalid_argument otherwise); fewer points than min_inliers: invalid.
PnpResult solve_pnp_ransac(const std::vector<Eigen::Vector3d>& points_m, const std::vector<Eigen::Vector2d>& pixels_q,
                           const PinholeCamera& camera, const PnpOptions& options = {});

}  // namespace df
