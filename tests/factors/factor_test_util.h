#pragma once
// Test data for the factors without a trained network: smooth random images and a smooth random
// affine proximity model P0 + J·c, random poses and codes, numerical H checks.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "core/pinhole_camera.h"
#include "core/se3.h"
#include "factors/keyframe.h"
#include "graph/factor.h"
#include "graph/numerical_jacobian.h"
#include "graph/values.h"

namespace df::test {

/// A smooth random field: a sum of a few low-frequency sinusoids (periods ≥ min_period pixels of
/// level 0), evaluated at level-0 coordinates so that every level samples the same function.
class SmoothField {
 public:
  SmoothField(std::mt19937& rng, int waves, double min_period, double max_period) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < waves; ++k) {
      const double period = min_period + (max_period - min_period) * u(rng);
      const double angle = 2 * M_PI * u(rng);
      waves_.push_back(
          {2 * M_PI / period * std::cos(angle), 2 * M_PI / period * std::sin(angle), 2 * M_PI * u(rng), u(rng) - 0.5});
    }
  }
  /// Sum of the waves, amplitudes uniform in [−0.5, 0.5]; the caller scales.
  double operator()(double x, double y) const {
    double s = 0;
    for (const Wave& w : waves_) s += w.amp * std::sin(w.kx * x + w.ky * y + w.phase);
    return s;
  }

 private:
  struct Wave {
    double kx, ky, phase, amp;
  };
  std::vector<Wave> waves_;
};

inline PinholeCamera test_camera(int w, int h) { return {0.9 * w, 0.9 * w, (w - 1) / 2.0, (h - 1) / 2.0, w, h}; }

/// An image in [0.1, 0.9] with texture at periods of 6 to 30 level-0 pixels.
inline ImageF smooth_image(std::mt19937& rng, int w, int h) {
  const SmoothField f(rng, 12, 6, 30);
  ImageF img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img(x, y) = float(std::clamp(0.5 + 0.25 * f(x, y), 0.1, 0.9));
  return img;
}

/// A keyframe with a smooth random proximity model: depth 1.5–3 m for the zero code, J columns
/// smooth with amplitude `j_scale` [proximity per code unit].
inline std::shared_ptr<Keyframe> random_keyframe(std::mt19937& rng, int w, int h, int levels, int code_size,
                                                 double avg_depth, double j_scale = 0.01) {
  const PinholeCamera cam = test_camera(w, h);
  const ImageF img = smooth_image(rng, w, h);
  const SmoothField depth_field(rng, 4, 60, 200);
  std::vector<SmoothField> columns;
  for (int k = 0; k < code_size; ++k) columns.emplace_back(rng, 3, 40, 200);
  std::vector<ProximityLevel> depth(levels);
  for (int l = 0; l < levels; ++l) {
    const PinholeCamera c = cam.at_level(l);
    const double s = std::pow(2.0, l);
    ProximityLevel& pl = depth[l];
    pl.p0 = ImageF(c.width, c.height);
    pl.log_b = ImageF(c.width, c.height);
    pl.J.resize(std::size_t(c.width) * c.height * code_size);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        const double d = 2.25 + 0.75 * std::tanh(depth_field(x * s, y * s));
        pl.p0(x, y) = float(avg_depth / (avg_depth + d));
        pl.log_b(x, y) = float(-4 + depth_field(y * s, x * s));
        for (int k = 0; k < code_size; ++k)
          pl.J[(std::size_t(y) * c.width + x) * code_size + k] = float(j_scale * columns[k](x * s, y * s));
      }
  }
  return std::make_shared<Keyframe>(make_keyframe(img, cam, std::move(depth), avg_depth, code_size));
}

inline SE3d random_pose(std::mt19937& rng, double t_sigma, double r_sigma) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Matrix<double, 6, 1> xi;
  for (int k = 0; k < 6; ++k) xi[k] = n(rng) * (k < 3 ? t_sigma : r_sigma);
  return SE3d::exp(xi);
}

inline Eigen::VectorXd random_code(std::mt19937& rng, int n, double sigma) {
  std::normal_distribution<double> d(0, sigma);
  Eigen::VectorXd c(n);
  for (int k = 0; k < n; ++k) c[k] = d(rng);
  return c;
}

/// max |H − JᵀJ| / max |JᵀJ| with J the central-difference Jacobian of `residuals` over `keys`.
inline double hessian_mismatch(const Eigen::MatrixXd& H, const std::function<Eigen::VectorXd(const Values&)>& residuals,
                               const Values& values, const std::vector<Key>& keys, double h = 1e-7) {
  std::vector<Eigen::MatrixXd> blocks;
  int cols = 0;
  for (Key k : keys) {
    blocks.push_back(numerical::jacobian(residuals, values, k, h));
    cols += int(blocks.back().cols());
  }
  Eigen::MatrixXd J(blocks[0].rows(), cols);
  int c = 0;
  for (const auto& b : blocks) {
    J.middleCols(c, b.cols()) = b;
    c += int(b.cols());
  }
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  return (H - JtJ).cwiseAbs().maxCoeff() / JtJ.cwiseAbs().maxCoeff();
}

}  // namespace df::test
