#pragma once
// Removes mismatches by RANSAC on the essential matrix (Nistér's five-point solver inside
// cv::findEssentialMat, OpenCV's USAC framework by default), keeps the matches within the Sampson
// distance threshold of the model, and recovers the relative pose: of the four decompositions of E,
// the one that puts most triangulated inliers in front of both cameras (as cv::recoverPose).
#include <Eigen/Core>
#include <vector>

#include "core/pinhole_camera.h"
#include "features/feature_options.h"
#include "features/keypoints.h"
#include "features/matcher.h"

namespace df {

struct TwoViewGeometry {
  /// False when there were too few matches or inliers (VerificationOptions::min_inliers): then
  /// `inliers` is empty and the pose is the identity.
  bool valid = false;
  std::vector<Match> inliers;  ///< matches within the threshold of their epipolar lines, input order
  /// Relative pose T_ji = (R_ji, t_ji), mapping points of camera i into camera j
  /// (X_j = R_ji X_i + t_ji, DESIGN.md section 3). Translation has unit norm: monocular scale is
  /// unknown. Meaningless when the cameras only rotated (see median_parallax_deg).
  Eigen::Matrix3d R_ji = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_ji = Eigen::Vector3d::Zero();
  /// Inliers whose triangulation lies in front of both cameras under the chosen pose.
  int cheirality_inliers = 0;
  /// [degrees] Median angle between the rays of the inliers once the rotation is undone: how much
  /// the translation is constrained (≈ 0: pure rotation, t_ji is noise).
  double median_parallax_deg = 0;
};

/// Verifies `matches` (Match::i into `keypoints_i`, Match::j into `keypoints_j`), both frames seen
/// by the same undistorted `camera` [pixels]. Throws std::out_of_range for a match index outside
/// its keypoints, UsageError for options out of range.
TwoViewGeometry verify_matches(const std::vector<Keypoint>& keypoints_i, const std::vector<Keypoint>& keypoints_j,
                               const std::vector<Match>& matches, const PinholeCamera& camera,
                               const VerificationOptions& options);

}  // namespace df
