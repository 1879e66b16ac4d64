#include "slam/keyframe_cloud.h"

#include <algorithm>
#include <cmath>

namespace df {

ImageF depth_sigma_image(const Keyframe& kf, const Eigen::VectorXd& code, const Eigen::MatrixXd& cov) {
  const KeyframeLevel& L = kf.level(0);
  const int C = kf.code_size();
  const double a = kf.avg_depth();
  const Eigen::MatrixXf covf = cov.cast<float>();
  const Eigen::VectorXf codef = code.cast<float>();
  ImageF sigma(L.width(), L.height(), 0.f);
  for (int i = 0; i < L.width() * L.height(); ++i) {
    const Eigen::Map<const Eigen::RowVectorXf> J(L.jacobian(i, C), C);
    const float p = L.p0.data()[i] + J.dot(codef);
    if (!(p > 0.f && p < 1.f)) continue;
    const float var_p = std::max(0.f, (J * covf).dot(J));
    sigma.data()[i] = float(a / (double(p) * p) * std::sqrt(var_p));
  }
  return sigma;
}

void add_keyframe_points(PointCloud& cloud, const PinholeCamera& cam, const ImageF& depth, const ImageF& sigma,
                         const ImageRgb8& colour, const SE3d& T, const OutputOptions& o) {
  const int stride = std::max(1, o.cloud_stride);
  for (int y = 0; y < depth.height(); y += stride)
    for (int x = 0; x < depth.width(); x += stride) {
      const float d = depth(x, y);
      if (!(d > 0)) continue;
      const double rel = sigma(x, y) / d;
      if (!(rel <= o.max_relative_sigma)) continue;
      const Eigen::Vector3d p = T * cam.unproject(Eigen::Vector2d(x, y), double(d));
      cloud.positions.push_back(p.cast<float>());
      cloud.colours.push_back(colour(x, y));
      cloud.confidence.push_back(float(std::exp(-rel / o.confidence_scale)));
    }
}

}  // namespace df
