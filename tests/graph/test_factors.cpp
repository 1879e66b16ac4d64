// Every factor the back end ships (and the test's point-projection factor): analytic Jacobians
// against central differences on the manifold, at random values; plus the pieces they are built of.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "graph/between_factor.h"
#include "graph/key.h"
#include "graph/linear_form_prior_factor.h"
#include "graph/linear_prior_factor.h"
#include "graph/noise_model.h"
#include "graph/numerical_jacobian.h"
#include "graph/pose_prior_factor.h"
#include "graph/vector_prior_factor.h"
#include "point_projection_factor.h"
#include "test_problems.h"

namespace df {
namespace {

constexpr double kTol = 1e-6;

NoiseModel random_noise(std::mt19937& rng, int dim) {
  // A full (correlated) information matrix, so whitening by a non-diagonal R is covered.
  Eigen::MatrixXd A = test::random_vector(rng, dim * dim).reshaped(dim, dim);
  return NoiseModel::information(A * A.transpose() + dim * Eigen::MatrixXd::Identity(dim, dim));
}

TEST(Key, PrintsAndOrders) {
  EXPECT_EQ(Key::keyframe_pose(3).str(), "T_kf3");
  EXPECT_EQ(Key::keyframe_code(3).str(), "c_kf3");
  EXPECT_EQ(Key::frame_pose(12).str(), "T_f12");
  EXPECT_EQ(Key::point(5).str(), "p5");
  std::ostringstream os;
  os << Key::keyframe_pose(7);
  EXPECT_EQ(os.str(), "T_kf7");
  EXPECT_NE(Key::keyframe_pose(1), Key::keyframe_code(1));
  EXPECT_LT(Key::keyframe_pose(9), Key::keyframe_code(0));  // kind first
  EXPECT_EQ(std::hash<Key>()(Key::point(2)), std::hash<Key>()(Key::point(2)));
}

TEST(Values, RetractAndLocalAreInverse) {
  std::mt19937 rng(1);
  Values v;
  v.insert(Key::keyframe_pose(0), test::random_pose(rng));
  v.insert(Key::keyframe_code(0), test::random_vector(rng, 32));
  const std::vector<Key> keys = {Key::keyframe_pose(0), Key::keyframe_code(0)};
  EXPECT_EQ(v.dim(keys), 38);
  const Eigen::VectorXd d = test::random_vector(rng, 38, 0.3);
  const Values moved = v.retracted(keys, d);
  EXPECT_LT((v.local(keys, moved) - d).norm(), 1e-12);
  // The pose moves by the right perturbation T · Exp(δ).
  const SE3d expect = v.pose(keys[0]) * SE3d::exp(d.head<6>());
  EXPECT_LT((moved.pose(keys[0]).matrix() - expect.matrix()).norm(), 1e-12);
  EXPECT_THROW(v.insert(keys[0], SE3d()), std::invalid_argument);
  EXPECT_THROW(v.vector(keys[0]), std::invalid_argument);
}

TEST(NoiseModel, WhitensToUnitCovariance) {
  std::mt19937 rng(2);
  Eigen::MatrixXd A = test::random_vector(rng, 16).reshaped(4, 4);
  const Eigen::MatrixXd cov = A * A.transpose() + Eigen::MatrixXd::Identity(4, 4);
  const NoiseModel m = NoiseModel::covariance(cov);
  const Eigen::MatrixXd R = m.sqrt_information();
  EXPECT_LT((R * cov * R.transpose() - Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-10);
  const NoiseModel s = NoiseModel::sigmas(Eigen::Vector3d(1, 2, 4));
  EXPECT_TRUE(s.is_diagonal());
  EXPECT_LT((s.whiten(Eigen::VectorXd(Eigen::Vector3d(1, 2, 4))) - Eigen::Vector3d(1, 1, 1)).norm(), 1e-15);
}

TEST(PosePriorFactor, JacobianMatchesNumerical) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Values v;
    v.insert(Key::keyframe_pose(0), test::random_pose(rng));
    const PosePriorFactor f(Key::keyframe_pose(0), test::random_pose(rng), random_noise(rng, 6));
    const auto check = numerical::check_jacobians(f, v);
    EXPECT_TRUE(check.ok(kTol)) << check.report;
    EXPECT_TRUE(numerical::check_gradient(f, v).ok(kTol));
  }
}

TEST(BetweenFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    Values v;
    v.insert(Key::keyframe_pose(0), test::random_pose(rng));
    v.insert(Key::frame_pose(3), test::random_pose(rng));
    const BetweenFactor f(Key::keyframe_pose(0), Key::frame_pose(3), test::random_pose(rng), random_noise(rng, 6));
    const auto check = numerical::check_jacobians(f, v);
    EXPECT_TRUE(check.ok(kTol)) << check.report;
    EXPECT_TRUE(numerical::check_gradient(f, v).ok(kTol));
  }
}

TEST(BetweenFactor, ZeroAtTheMeasurement) {
  std::mt19937 rng(5);
  const SE3d Ti = test::random_pose(rng), Tj = test::random_pose(rng);
  Values v;
  v.insert(Key::keyframe_pose(0), Ti);
  v.insert(Key::keyframe_pose(1), Tj);
  const BetweenFactor f(Key::keyframe_pose(0), Key::keyframe_pose(1), Ti.inverse() * Tj, NoiseModel::unit(6));
  EXPECT_LT(f.error(v), 1e-20);
}

TEST(VectorPriorFactor, JacobianMatchesNumerical) {
  std::mt19937 rng(6);
  Values v;
  v.insert(Key::keyframe_code(0), test::random_vector(rng, 32));
  const VectorPriorFactor f(Key::keyframe_code(0), test::random_vector(rng, 32), random_noise(rng, 32));
  const auto check = numerical::check_jacobians(f, v);
  EXPECT_TRUE(check.ok(kTol)) << check.report;
  EXPECT_TRUE(numerical::check_gradient(f, v).ok(kTol));
}

TEST(LinearFormPriorFactor, JacobianMatchesNumericalAndErrorIsTheForms) {
  std::mt19937 rng(16);
  Values v;
  const Eigen::VectorXd x = test::random_vector(rng, 8), a = test::random_vector(rng, 8);
  v.insert(Key::keyframe_code(0), x);
  const LinearFormPriorFactor f(Key::keyframe_code(0), a, 0.3, 0.5);
  EXPECT_NEAR(f.error(v), 0.5 * std::pow((a.dot(x) - 0.3) / 0.5, 2), 1e-12);
  const auto check = numerical::check_jacobians(f, v);
  EXPECT_TRUE(check.ok(kTol)) << check.report;
  EXPECT_TRUE(numerical::check_gradient(f, v).ok(kTol));
  EXPECT_THROW(LinearFormPriorFactor(Key::keyframe_code(0), Eigen::VectorXd(), 0, 1), std::invalid_argument);
  EXPECT_THROW(LinearFormPriorFactor(Key::keyframe_code(0), a, 0, 0), std::invalid_argument);
  Values wrong;
  wrong.insert(Key::keyframe_code(0), test::random_vector(rng, 7));
  EXPECT_THROW(f.error(wrong), std::invalid_argument);
}

TEST(PointProjectionFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(7);
  const PinholeCamera cam{300, 310, 160, 120, 320, 240};
  for (int trial = 0; trial < 20; ++trial) {
    const SE3d T = test::random_pose(rng);
    // A point 2–5 m in front of the camera.
    const Eigen::Vector3d pc(0.5 * rng() / double(rng.max()), -0.3, 2 + 3 * rng() / double(rng.max()));
    Values v;
    v.insert(Key::keyframe_pose(0), T);
    v.insert(Key::point(0), Eigen::VectorXd(T * pc));
    const PointProjectionFactor f(Key::keyframe_pose(0), Key::point(0), cam, Eigen::Vector2d(150, 100),
                                  NoiseModel::isotropic(2, 1.5));
    const auto check = numerical::check_jacobians(f, v);
    EXPECT_TRUE(check.ok(kTol)) << check.report;
    EXPECT_TRUE(numerical::check_gradient(f, v).ok(kTol));
  }
}

TEST(JacobianFactor, RobustLossGivesTheExactGradient) {
  // g = w·Jᵀr is the gradient of ρ(‖r‖) for every kernel, inliers and outliers alike.
  std::mt19937 rng(8);
  for (const RobustLoss loss : {RobustLoss(HuberKernel{0.5}), RobustLoss(CauchyKernel{0.7}), RobustLoss(TukeyKernel{6.0})}) {
    for (int trial = 0; trial < 10; ++trial) {
      Values v;
      v.insert(Key::keyframe_pose(0), test::random_pose(rng));
      v.insert(Key::keyframe_pose(1), test::random_pose(rng));
      const BetweenFactor f(Key::keyframe_pose(0), Key::keyframe_pose(1), test::random_pose(rng),
                            NoiseModel::isotropic(6, 0.5), loss);
      const auto check = numerical::check_gradient(f, v);
      EXPECT_TRUE(check.ok(kTol)) << check.report;
    }
  }
}

TEST(JacobianFactor, HessianIsWeightedJtJ) {
  std::mt19937 rng(9);
  Values v;
  v.insert(Key::keyframe_pose(0), test::random_pose(rng));
  v.insert(Key::keyframe_pose(1), test::random_pose(rng));
  const BetweenFactor f(Key::keyframe_pose(0), Key::keyframe_pose(1), test::random_pose(rng),
                        NoiseModel::isotropic(6, 0.5), RobustLoss(HuberKernel{1.0}));
  std::vector<Eigen::MatrixXd> J;
  const Eigen::VectorXd r = f.whitened(v, &J);
  Eigen::MatrixXd A(6, 12);
  A << J[0], J[1];
  const double w = HuberKernel{1.0}.weight(r.norm());
  const LinearFactor lf = f.linearize(v);
  EXPECT_LT((lf.H - w * A.transpose() * A).norm(), 1e-9 * lf.H.norm());
  EXPECT_NEAR(lf.error, HuberKernel{1.0}.loss(r.norm()), 1e-12);
}

TEST(LinearPriorFactor, GradientMatchesNumericalAwayFromItsPoint) {
  std::mt19937 rng(10);
  Values points;
  points.insert(Key::keyframe_pose(0), test::random_pose(rng));
  points.insert(Key::keyframe_code(0), test::random_vector(rng, 8));
  LinearFactor lf({Key::keyframe_pose(0), Key::keyframe_code(0)}, {6, 8});
  const Eigen::MatrixXd A = test::random_vector(rng, 14 * 20).reshaped(14, 20);
  lf.H = A * A.transpose();
  lf.g = test::random_vector(rng, 14);
  lf.error = 3;
  const LinearPriorFactor f(lf, points);
  EXPECT_NEAR(f.error(points), 3, 1e-12);
  const Values moved = points.retracted(lf.keys, test::random_vector(rng, 14, 0.2));
  const auto check = numerical::check_gradient(f, moved);
  EXPECT_TRUE(check.ok(kTol)) << check.report;
  // At its own point it returns the stored model unchanged.
  const LinearFactor at = f.linearize(points);
  EXPECT_LT((at.H - lf.H).norm(), 1e-12);
  EXPECT_LT((at.g - lf.g).norm(), 1e-12);
}

TEST(NumericalJacobian, DetectsAWrongJacobian) {
  // A factor whose Jacobian is off by a sign must fail the check (the checker is not vacuous).
  class Wrong : public JacobianFactor {
   public:
    using JacobianFactor::JacobianFactor;
    Eigen::VectorXd evaluate(const Values& v, std::vector<Eigen::MatrixXd>* J) const override {
      if (J) (*J)[0] = -Eigen::MatrixXd::Identity(3, 3);
      return v.vector(keys()[0]);
    }
  };
  Values v;
  v.insert(Key::point(0), Eigen::VectorXd(Eigen::Vector3d(1, 2, 3)));
  const Wrong f({Key::point(0)}, NoiseModel::unit(3));
  EXPECT_FALSE(numerical::check_jacobians(f, v).ok(kTol));
}

}  // namespace
}  // namespace df
