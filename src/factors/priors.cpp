#include "factors/priors.h"

#include <stdexcept>

#include "core/proximity.h"
#include "factors/keyframe.h"

namespace df {

std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, int code_size, const CodePriorOptions& options) {
  return std::make_shared<VectorPriorFactor>(code, Eigen::VectorXd::Zero(code_size),
                                             NoiseModel::isotropic(code_size, options.sigma));
}

std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, const Eigen::VectorXd& mean, const CodePriorOptions& options) {
  return std::make_shared<VectorPriorFactor>(code, mean, NoiseModel::isotropic(static_cast<int>(mean.size()), options.sigma));
}

std::shared_ptr<LinearFormPriorFactor> make_scale_prior(Key code, const Keyframe& keyframe, const Eigen::VectorXd& code_value,
                                                        double relative_sigma) {
  if (!(relative_sigma > 0)) throw std::invalid_argument("make_scale_prior: relative_sigma must be > 0");
  if (!keyframe.has_depth()) throw std::invalid_argument("make_scale_prior: the keyframe has no depth");
  const int C = keyframe.code_size();
  if (code_value.size() != C) throw std::invalid_argument("make_scale_prior: code size differs from the keyframe's");
  const KeyframeLevel& l = keyframe.level(0);
  const Eigen::VectorXf c = code_value.cast<float>();
  Eigen::VectorXd a = Eigen::VectorXd::Zero(C);
  double mean = 0;
  int n = 0;
  // Decoded here in double rather than by Keyframe::proximity_image, which rounds each p to float.
  for (int idx = 0; idx < l.width() * l.height(); ++idx) {
    const Eigen::Map<const Eigen::VectorXf> J(l.jacobian(idx, C), C);
    const double p = double(l.p0.data()[idx]) + double(J.dot(c));
    if (!valid_proximity(p)) continue;
    a += J.cast<double>();
    mean += p;
    ++n;
  }
  if (n == 0) throw std::invalid_argument("make_scale_prior: no pixel has a valid proximity");
  a /= n;
  mean /= n;
  // mean proximity(c) = mean p0 + aᵀc, so r = aᵀc − aᵀc_value is its change from code_value.
  return std::make_shared<LinearFormPriorFactor>(code, a, a.dot(code_value), relative_sigma * mean);
}

std::shared_ptr<PosePriorFactor> make_pose_prior(Key pose, const SE3d& T_wc, const PosePriorOptions& options) {
  Eigen::Matrix<double, 6, 1> sigmas;
  sigmas << Eigen::Vector3d::Constant(options.sigma_translation), Eigen::Vector3d::Constant(options.sigma_rotation);
  return std::make_shared<PosePriorFactor>(pose, T_wc, NoiseModel::sigmas(sigmas));
}

}  // namespace df
