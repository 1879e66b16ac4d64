#include "graph/linear_form_prior_factor.h"

#include <stdexcept>

namespace df {

LinearFormPriorFactor::LinearFormPriorFactor(Key key, Eigen::VectorXd a, double b, double sigma)
    : JacobianFactor({key}, NoiseModel::isotropic(1, sigma)), a_(std::move(a)), b_(b) {
  if (a_.size() == 0) throw std::invalid_argument("LinearFormPriorFactor: empty form");
}

Eigen::VectorXd LinearFormPriorFactor::evaluate(const Values& values, std::vector<Eigen::MatrixXd>* jacobians) const {
  const Eigen::VectorXd& x = values.vector(keys()[0]);
  if (x.size() != a_.size()) throw std::invalid_argument("LinearFormPriorFactor: variable size differs from the form's");
  if (jacobians) (*jacobians)[0] = a_.transpose();
  return Eigen::VectorXd::Constant(1, a_.dot(x) - b_);
}

}  // namespace df
