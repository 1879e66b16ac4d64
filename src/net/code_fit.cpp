#include "net/code_fit.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace df::net {

Eigen::VectorXf fit_code(const Prediction& p, const ImageF& target, int level, double lambda) {
  const LevelPrediction& L = p.levels.at(level);
  const int C = static_cast<int>(p.code.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(C, C) * lambda;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(C);
  for (std::size_t k = 0; k < target.size(); ++k) {
    const float t = target.data()[k];
    if (!(t > 0 && t < 1)) continue;
    const Eigen::Map<const Eigen::VectorXf> j(L.J.data() + k * C, C);
    const Eigen::VectorXd jd = j.cast<double>();
    H.selfadjointView<Eigen::Lower>().rankUpdate(jd);
    g += jd * (t - L.p0.data()[k]);
  }
  H.triangularView<Eigen::StrictlyUpper>() = H.transpose();
  return H.ldlt().solve(g).cast<float>();
}

ImageF depth_to_proximity(const NetConfig& c, const ImageF& depth) {
  ImageF p(depth.width(), depth.height(), 0.f);
  for (std::size_t k = 0; k < depth.size(); ++k) {
    const float d = depth.data()[k];
    if (d > 0 && std::isfinite(d)) p.data()[k] = static_cast<float>(c.to_proximity(d));
  }
  return p;
}

}  // namespace df::net
