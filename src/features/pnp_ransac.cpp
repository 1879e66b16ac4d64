#include "features/pnp_ransac.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

namespace df {

PnpResult solve_pnp_ransac(const std::vector<Eigen::Vector3d>& points_m, const std::vector<Eigen::Vector2d>& pixels_q,
                           const PinholeCamera& camera, const PnpOptions& o) {
  if (points_m.size() != pixels_q.size())
    throw std::invalid_argument("solve_pnp_ransac: " + std::to_string(points_m.size()) + " points but " +
                                std::to_string(pixels_q.size()) + " pixels");
  PnpResult out;
  const int n = int(points_m.size());
  if (n < std::max(4, o.min_inliers)) return out;
  std::vector<cv::Point3d> obj(points_m.size());
  std::vector<cv::Point2d> img(pixels_q.size());
  for (int k = 0; k < n; ++k) {
    obj[std::size_t(k)] = {points_m[std::size_t(k)].x(), points_m[std::size_t(k)].y(), points_m[std::size_t(k)].z()};
    img[std::size_t(k)] = {pixels_q[std::size_t(k)].x(), pixels_q[std::size_t(k)].y()};
  }
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  // Classic RANSAC with the AP3P minimal solver: its RANSAC seeds a local RNG (the same inputs
  // give the same pose) and returns inlier indices. (OpenCV 4.6's USAC overload is avoided: its
  // inlier output has changed convention between releases, mask or indices.)
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  bool ok = false;
  try {
    ok = cv::solvePnPRansac(obj, img, K, cv::noArray(), rvec, tvec, false, o.max_iterations, float(o.threshold),
                            o.confidence, inliers, cv::SOLVEPNP_AP3P);
  } catch (const cv::Exception&) {
    ok = false;  // degenerate input (collinear points and the like): no pose
  }
  if (!ok || int(inliers.size()) < o.min_inliers) return out;
  // Refine on the inliers (Levenberg–Marquardt on the reprojection error), then re-select the
  // inliers of the refined pose by the same threshold.
  std::vector<cv::Point3d> obj_in;
  std::vector<cv::Point2d> img_in;
  for (const int i : inliers) {
    if (i < 0 || i >= n) continue;
    obj_in.push_back(obj[std::size_t(i)]);
    img_in.push_back(img[std::size_t(i)]);
  }
  cv::solvePnPRefineLM(obj_in, img_in, K, cv::noArray(), rvec, tvec);
  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  cv::cv2eigen(R_cv, R);
  const Eigen::Vector3d t(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  const SE3d T(SO3d::from_matrix(R), t);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p = T * points_m[std::size_t(k)];
    if (!(p.z() > 0)) continue;
    const Eigen::Vector2d x(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy);
    if ((x - pixels_q[std::size_t(k)]).norm() <= o.threshold) out.inliers.push_back(k);
  }
  if (int(out.inliers.size()) < o.min_inliers) {
    out.inliers.clear();
    return out;
  }
  out.valid = true;
  out.T_qm = T;
  return out;
}

}  // namespace df
