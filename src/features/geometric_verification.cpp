#include "features/geometric_verification.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace df {
namespace {

constexpr int kMinimalSample = 5;  // the five-point solver's sample size (not a tunable)

void check_options(const VerificationOptions& o) {
  auto fail = [](const std::string& what) { throw UsageError("features.verification." + what); };
  if (!(o.threshold > 0)) fail("threshold must be > 0");
  if (!(o.confidence > 0 && o.confidence < 1)) fail("confidence must be in (0, 1)");
  if (o.max_iterations < 1) fail("max_iterations must be >= 1");
  if (o.min_inliers < kMinimalSample) fail("min_inliers must be >= 5");
  if (!(o.max_depth_in_baselines > 0)) fail("max_depth_in_baselines must be > 0");
}

int cv_method(const std::string& name) {
  if (name == "ransac") return cv::RANSAC;
  if (name == "usac_default") return cv::USAC_DEFAULT;
  if (name == "usac_accurate") return cv::USAC_ACCURATE;
  if (name == "usac_magsac") return cv::USAC_MAGSAC;
  if (name == "lmeds") return cv::LMEDS;
  throw UsageError(
      "features.verification.method must be ransac, usac_default, usac_accurate, usac_magsac or lmeds, not '" + name +
      "'");
}

}  // namespace

TwoViewGeometry verify_matches(const std::vector<Keypoint>& keypoints_i, const std::vector<Keypoint>& keypoints_j,
                               const std::vector<Match>& matches, const PinholeCamera& camera,
                               const VerificationOptions& o) {
  check_options(o);
  const int method = cv_method(o.method);
  TwoViewGeometry out;
  const int n = static_cast<int>(matches.size());
  std::vector<cv::Point2d> pi(matches.size()), pj(matches.size());
  for (int k = 0; k < n; ++k) {
    const Match& m = matches[static_cast<std::size_t>(k)];
    if (m.i < 0 || m.j < 0 || m.i >= static_cast<int>(keypoints_i.size()) ||
        m.j >= static_cast<int>(keypoints_j.size()))
      throw std::out_of_range("verify_matches: match " + std::to_string(k) + " (" + std::to_string(m.i) + ", " +
                              std::to_string(m.j) + ") is outside the keypoints (" +
                              std::to_string(keypoints_i.size()) + ", " + std::to_string(keypoints_j.size()) + ")");
    const Eigen::Vector2f& a = keypoints_i[static_cast<std::size_t>(m.i)].pixel;
    const Eigen::Vector2f& b = keypoints_j[static_cast<std::size_t>(m.j)].pixel;
    pi[static_cast<std::size_t>(k)] = {a.x(), a.y()};
    pj[static_cast<std::size_t>(k)] = {b.x(), b.y()};
  }
  if (n < o.min_inliers) return out;

  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat ransac_mask;
  // Points of i first: E satisfies x_jᵀ E x_i = 0, so the pose recovered below maps i into j.
  cv::Mat E = cv::findEssentialMat(pi, pj, K, method, o.confidence, o.threshold, o.max_iterations, ransac_mask);
  if (E.rows < 3 || E.cols != 3 || ransac_mask.empty()) return out;
  E.rowRange(0, 3).convertTo(E, CV_64F);  // the solver may stack several candidate solutions

  if (cv::countNonZero(ransac_mask) < o.min_inliers) return out;

  // Inliers are decided here, by one metric whatever the estimator (OpenCV's RANSAC and USAC
  // measure differently): the Sampson distance [pixels] to the epipolar geometry of E.
  Eigen::Matrix3d E_n;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) E_n(r, c) = E.at<double>(r, c);
  const Eigen::Matrix3d Kinv = camera.K().inverse();
  const Eigen::Matrix3d F = Kinv.transpose() * E_n * Kinv;
  std::vector<Match> inliers;
  std::vector<Eigen::Vector3d> rays_i, rays_j;  // normalised image coordinates (z = 1) of the inliers
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d a(pi[static_cast<std::size_t>(k)].x, pi[static_cast<std::size_t>(k)].y, 1);
    const Eigen::Vector3d b(pj[static_cast<std::size_t>(k)].x, pj[static_cast<std::size_t>(k)].y, 1);
    const Eigen::Vector3d Fa = F * a, Ftb = F.transpose() * b;
    const double e = b.dot(Fa);
    const double sampson2 = e * e / (Fa.head<2>().squaredNorm() + Ftb.head<2>().squaredNorm());
    if (!(sampson2 <= o.threshold * o.threshold)) continue;
    inliers.push_back(matches[static_cast<std::size_t>(k)]);
    rays_i.push_back(Kinv * a);
    rays_j.push_back(Kinv * b);
  }
  if (static_cast<int>(inliers.size()) < o.min_inliers) return out;

  // Of E's four decompositions (R1 or R2, ±t), the one that puts most inliers in front of both
  // cameras, within max_depth_in_baselines (what cv::recoverPose does; done here because it would
  // triangulate every match, not only the inliers, at ~1 ms per 100 matches).
  cv::Mat R1, R2, t_cv;
  cv::decomposeEssentialMat(E, R1, R2, t_cv);
  const auto to_eigen = [](const cv::Mat& m) {
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r(a, b) = m.at<double>(a, b);
    return r;
  };
  const Eigen::Matrix3d Rs[2] = {to_eigen(R1), to_eigen(R2)};
  const Eigen::Vector3d t0 = Eigen::Vector3d(t_cv.at<double>(0), t_cv.at<double>(1), t_cv.at<double>(2)).normalized();
  int best = -1;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Matrix3d& R = Rs[c / 2];
    const Eigen::Vector3d t = c % 2 ? Eigen::Vector3d(-t0) : t0;
    int count = 0;
    for (std::size_t k = 0; k < rays_i.size(); ++k) {
      // Depths (λ_i, λ_j) that bring λ_i·R·f_i + t closest to λ_j·f_j (least squares, 2×2).
      const Eigen::Vector3d a = R * rays_i[k], &b = rays_j[k];
      const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b), at = a.dot(t), bt = b.dot(t);
      const double det = aa * bb - ab * ab;
      if (!(det > 0)) continue;  // parallel rays: at infinity, counted nowhere
      const double li = (-at * bb + ab * bt) / det;
      const double zj = (li * a + t).z();
      if (li > 0 && zj > 0 && li < o.max_depth_in_baselines && zj < o.max_depth_in_baselines) ++count;
    }
    if (count > best) {
      best = count;
      out.R_ji = R;
      out.t_ji = t;
    }
  }
  out.cheirality_inliers = best;

  // Parallax: the angle between the ray of j and the rotated ray of i, per inlier.
  std::vector<double> angles;
  angles.reserve(inliers.size());
  for (std::size_t k = 0; k < rays_i.size(); ++k) {
    const Eigen::Vector3d ri = (out.R_ji * rays_i[k]).normalized(), rj = rays_j[k].normalized();
    angles.push_back(std::atan2(ri.cross(rj).norm(), ri.dot(rj)));
  }
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  out.median_parallax_deg = angles[angles.size() / 2] * 180.0 / M_PI;

  out.inliers = std::move(inliers);
  out.valid = true;
  return out;
}

}  // namespace df
