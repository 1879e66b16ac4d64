#pragma once
// The whole sparse two-view front end for one pair of frames i and j (the reprojection factor's
// input, DESIGN.md section 5): detect and describe both (or take precomputed features), match,
// verify by essential-matrix RANSAC, and return the surviving pixel pairs with per-stage counts.
#include <Eigen/Core>
#include <vector>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "features/feature_options.h"
#include "features/geometric_verification.h"
#include "features/keypoints.h"
#include "features/matcher.h"

namespace df {

struct PixelPair {
  Eigen::Vector2f x_i = Eigen::Vector2f::Zero();  ///< [pixels] keypoint in frame i
  Eigen::Vector2f x_j = Eigen::Vector2f::Zero();  ///< [pixels] its match in frame j
  int keypoint_i = 0;                             ///< index into frame i's keypoints
  int keypoint_j = 0;                             ///< index into frame j's keypoints
  int distance = 0;                               ///< [bits] descriptor Hamming distance
};

/// How many survived each stage.
struct PairStats {
  int keypoints_i = 0, keypoints_j = 0;
  int matches = 0;             ///< after cross-check / ratio / distance tests
  int inliers = 0;             ///< after RANSAC (0 when the pair was rejected)
  int cheirality_inliers = 0;  ///< inliers in front of both cameras under the recovered pose
};

struct PairMatches {
  std::vector<PixelPair> pairs;  ///< verified correspondences (empty when !geometry.valid)
  PairStats stats;
  TwoViewGeometry geometry;  ///< relative pose T_ji (unit translation), inlier matches
};

/// Matches and verifies precomputed features of frames i and j, both seen by `camera`.
PairMatches match_pair(const FrameFeatures& features_i, const FrameFeatures& features_j, const PinholeCamera& camera,
                       const FeatureOptions& options);

/// Detects and describes both images with `detector` first (grayscale [0, 1], `camera`'s size); the
/// detector's own options apply, options.keypoints is not read.
PairMatches match_pair(const ImageF& image_i, const ImageF& image_j, const PinholeCamera& camera,
                       BriskDetector& detector, const FeatureOptions& options);

}  // namespace df
