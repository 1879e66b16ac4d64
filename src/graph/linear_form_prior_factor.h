#pragma once
// A Gaussian prior on one linear function of a real vector variable: r = aᵀx − b (scalar). The
// map holds its monocular scale with it: a keyframe's mean proximity is linear in its code, so a
// prior on that one number fixes the scale without tying the depth's shape (factors/priors.h).
#include "graph/jacobian_factor.h"

namespace df {

class LinearFormPriorFactor : public JacobianFactor {
 public:
  /// r = aᵀx − b with standard deviation `sigma` (in the units of aᵀx); throws on sigma ≤ 0.
  LinearFormPriorFactor(Key key, Eigen::VectorXd a, double b, double sigma);

  Eigen::VectorXd evaluate(const Values& values, std::vector<Eigen::MatrixXd>* jacobians) const override;

 private:
  Eigen::VectorXd a_;
  double b_;
};

}  // namespace df
