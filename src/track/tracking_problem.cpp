#include "track/tracking_problem.h"

#include <cmath>

#include "core/pyramid.h"

namespace df {

TrackingProblem make_tracking_problem(const KeyframePyramid& kf) {
  TrackingProblem problem;
  problem.T_wk = kf.T_wk;
  for (int l = 0; l < kf.levels(); ++l) {
    const ImageF& img = kf.images[l];
    const ImageF& depth = kf.depths[l];
    const ImageGradients grad = compute_gradients(img);
    TrackingLevel level;
    level.camera = kf.cameras[l];
    const PinholeCamera& c = level.camera;
    // Sized for every pixel up front: growing ten arrays pixel by pixel copied and re-faulted them.
    const std::size_t pixels = std::size_t(img.width()) * std::size_t(img.height());
    for (auto* a : {&level.x, &level.y, &level.z, &level.intensity}) a->reserve(pixels);
    for (auto& a : level.jacobian) a.reserve(pixels);
    for (int v = 0; v < img.height(); ++v) {
      for (int u = 0; u < img.width(); ++u) {
        const double d = depth(u, v);
        if (!(d > 0) || !std::isfinite(d)) continue;
        const Eigen::Vector3d p = c.unproject(Eigen::Vector2d(u, v), d);
        // dI/dp = ∇I · ∂π/∂p; translation part as is, rotation part p × (dI/dp) (see header).
        const Eigen::Vector3d jt = Eigen::RowVector2d(grad.dx(u, v), grad.dy(u, v)) * c.project_jacobian(p);
        const Eigen::Vector3d jw = p.cross(jt);
        level.x.push_back(float(p.x()));
        level.y.push_back(float(p.y()));
        level.z.push_back(float(p.z()));
        level.intensity.push_back(img(u, v));
        for (int k = 0; k < 3; ++k) {
          level.jacobian[k].push_back(float(jt[k]));
          level.jacobian[3 + k].push_back(float(jw[k]));
        }
      }
    }
    problem.levels.push_back(std::move(level));
  }
  return problem;
}

}  // namespace df
