// Code, scale and pose priors: Jacobians, and the error they put on a deviation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "factor_test_util.h"
#include "factors/priors.h"

namespace df {
namespace {

TEST(Priors, CodePriorIsZeroMeanWithSigma) {
  CodePriorOptions o;
  o.sigma = 0.5;
  const auto f = make_code_prior(Key::keyframe_code(3), 4, o);
  Values v;
  v.insert(Key::keyframe_code(3), Eigen::VectorXd(Eigen::VectorXd::Constant(4, 1.0)));
  EXPECT_NEAR(f->error(v), 0.5 * 4 * (1.0 / 0.25), 1e-12);
  EXPECT_TRUE(numerical::check_jacobians(*f, v).ok(1e-6));
  EXPECT_TRUE(numerical::check_gradient(*f, v).ok(1e-6));
}

TEST(Priors, PosePriorFixesThePose) {
  std::mt19937 rng(1);
  const SE3d T = test::random_pose(rng, 1, 1);
  PosePriorOptions o;
  const auto f = make_pose_prior(Key::keyframe_pose(0), T, o);
  Values v;
  v.insert(Key::keyframe_pose(0), T);
  EXPECT_NEAR(f->error(v), 0, 1e-18);
  v.pose(Key::keyframe_pose(0)) = T * test::random_pose(rng, 0.01, 0.01);
  EXPECT_TRUE(numerical::check_jacobians(*f, v).ok(1e-6));
  const Eigen::Matrix<double, 6, 1> d = T.local(v.pose(Key::keyframe_pose(0)));
  const double expected = 0.5 * (d.head<3>().squaredNorm() / (o.sigma_translation * o.sigma_translation) +
                                 d.tail<3>().squaredNorm() / (o.sigma_rotation * o.sigma_rotation));
  EXPECT_NEAR(f->error(v), expected, 1e-9 * expected);
}

/// The mean level-0 proximity of `kf` at `code`, over the pixels valid there.
double mean_proximity(const Keyframe& kf, const Eigen::VectorXd& code) {
  const ImageF p = kf.proximity_image(0, code);
  double sum = 0;
  int n = 0;
  for (int y = 0; y < p.height(); ++y)
    for (int x = 0; x < p.width(); ++x)
      if (p(x, y) > 0 && p(x, y) < 1) sum += p(x, y), ++n;
  return sum / n;
}

TEST(Priors, ScalePriorHoldsTheMeanProximityAndLeavesTheShapeFree) {
  std::mt19937 rng(2);
  const auto kf = test::random_keyframe(rng, 32, 24, 2, 8, 2.0);
  const Eigen::VectorXd c0 = test::random_code(rng, 8, 1.0);
  const double sigma = 0.02;
  const auto f = make_scale_prior(Key::keyframe_code(0), *kf, c0, sigma);
  Values v;
  v.insert(Key::keyframe_code(0), c0);
  EXPECT_LT(f->error(v), 1e-9);  // zero at the code it was built at (float decode round-off)
  // Another code: the error is that of the mean proximity's relative change, σ = sigma × mean.
  const Eigen::VectorXd c1 = c0 + test::random_code(rng, 8, 0.5);
  v.vector(Key::keyframe_code(0)) = c1;
  const double m0 = mean_proximity(*kf, c0), m1 = mean_proximity(*kf, c1);
  const double expected = 0.5 * std::pow((m1 - m0) / (sigma * m0), 2);
  EXPECT_GT(expected, 1e-3);
  EXPECT_NEAR(f->error(v), expected, 1e-4 * expected + 1e-9);
  EXPECT_TRUE(numerical::check_jacobians(*f, v).ok(1e-6));
  EXPECT_TRUE(numerical::check_gradient(*f, v).ok(1e-6));
  // A change of the code that keeps the mean proximity (orthogonal to the form) costs nothing.
  std::vector<Eigen::MatrixXd> J(1);
  f->evaluate(v, &J);
  const Eigen::VectorXd a = J[0].row(0).transpose();
  Eigen::VectorXd d = test::random_code(rng, 8, 1.0);
  d -= a * (a.dot(d) / a.squaredNorm());
  v.vector(Key::keyframe_code(0)) = c0 + d;
  EXPECT_LT(f->error(v), 1e-9);
}

TEST(Priors, ScalePriorRejectsWhatItCannotHold) {
  std::mt19937 rng(3);
  const auto kf = test::random_keyframe(rng, 16, 12, 1, 4, 2.0);
  EXPECT_THROW(make_scale_prior(Key::keyframe_code(0), *kf, Eigen::VectorXd::Zero(4), 0.0), std::invalid_argument);
  EXPECT_THROW(make_scale_prior(Key::keyframe_code(0), *kf, Eigen::VectorXd::Zero(5), 0.1), std::invalid_argument);
  const Keyframe no_depth;
  EXPECT_THROW(make_scale_prior(Key::keyframe_code(0), no_depth, Eigen::VectorXd::Zero(4), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace df
