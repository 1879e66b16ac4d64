#include "factors/priors.h"

namespace df {

std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, int code_size, const CodePriorOptions& options) {
  return std::make_shared<VectorPriorFactor>(code, Eigen::VectorXd::Zero(code_size),
                                             NoiseModel::isotropic(code_size, options.sigma));
}

std::shared_ptr<VectorPriorFactor> make_code_prior(Key code, const Eigen::VectorXd& mean, const CodePriorOptions& options) {
  return std::make_shared<VectorPriorFactor>(code, mean, NoiseModel::isotropic(static_cast<int>(mean.size()), options.sigma));
}

std::shared_ptr<PosePriorFactor> make_pose_prior(Key pose, const SE3d& T_wc, const PosePriorOptions& options) {
  Eigen::Matrix<double, 6, 1> sigmas;
  sigmas << Eigen::Vector3d::Constant(options.sigma_translation), Eigen::Vector3d::Constant(options.sigma_rotation);
  return std::make_shared<PosePriorFactor>(pose, T_wc, NoiseModel::sigmas(sigmas));
}

}  // namespace df
