// Code and pose priors: Jacobians, and the error they put on a deviation.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace df
