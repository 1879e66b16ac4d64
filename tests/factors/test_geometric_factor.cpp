// Sparse geometric factor: gradient and Hessian against central differences for all four keys,
// sampling and resampling.
#include <gtest/gtest.h>

#include "factor_test_util.h"
#include "factors/geometric_factor.h"

namespace df {
namespace {

constexpr int kCode = 8;

struct GeometricSetup {
  std::shared_ptr<Keyframe> i, j;
  Values values;
  std::vector<Key> keys{Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), Key::keyframe_code(1)};
};

GeometricSetup make_setup(unsigned seed) {
  std::mt19937 rng(seed);
  GeometricSetup s;
  s.i = test::random_keyframe(rng, 48, 36, 2, kCode, 2.0);
  s.j = test::random_keyframe(rng, 48, 36, 2, kCode, 2.0);
  const SE3d T_wi = test::random_pose(rng, 1.0, 0.5);
  s.values.insert(s.keys[0], T_wi);
  s.values.insert(s.keys[1], test::random_code(rng, kCode, 1.0));
  s.values.insert(s.keys[2], T_wi * test::random_pose(rng, 0.05, 0.03));
  s.values.insert(s.keys[3], test::random_code(rng, kCode, 1.0));
  return s;
}

GeometricOptions options(double huber) {
  GeometricOptions o;
  o.huber_delta = huber;
  o.samples = 400;
  return o;
}

std::unique_ptr<GeometricFactor> make_factor(const GeometricSetup& s, const GeometricOptions& o, int level = 0) {
  return std::make_unique<GeometricFactor>(s.keys[0], s.keys[1], s.keys[2], s.keys[3], s.i, s.j, level, o);
}

TEST(GeometricFactor, GradientMatchesNumericalInQuadraticRegion) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const GeometricSetup s = make_setup(seed);
    const auto f = make_factor(s, options(100.0));
    const auto check = numerical::check_gradient(*f, s.values, 1e-7);
    EXPECT_TRUE(check.ok(1e-3)) << check.report;
  }
}

TEST(GeometricFactor, GradientMatchesNumericalInRobustRegion) {
  const GeometricSetup s = make_setup(4);
  const auto f = make_factor(s, options(0.01), 1);
  const auto check = numerical::check_gradient(*f, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
  // Some residuals are beyond the threshold, so the robust branch is exercised.
  EXPECT_GT((f->whitened_residuals(s.values).array().abs() * f->options().sigma > 0.01).count(), 10);
}

TEST(GeometricFactor, HessianIsJtJOfTheResiduals) {
  const GeometricSetup s = make_setup(5);
  const auto f = make_factor(s, options(100.0));
  const LinearFactor lf = f->linearize(s.values);
  ASSERT_EQ(lf.dim(), 12 + 2 * kCode);
  EXPECT_LT(test::hessian_mismatch(
                lf.H, [&](const Values& v) { return f->whitened_residuals(v); }, s.values, s.keys),
            1e-3);
  EXPECT_NEAR(lf.error, f->error(s.values), 1e-5 * lf.error);
}

TEST(GeometricFactor, SampleIsFixedUnlessResampling) {
  const GeometricSetup s = make_setup(6);
  GeometricOptions o = options(0.1);
  const auto fixed = make_factor(s, o);
  const std::vector<int> first = fixed->sample();
  fixed->linearize(s.values);
  EXPECT_EQ(fixed->sample(), first);
  EXPECT_EQ(int(first.size()), o.samples);
  o.seed = 1;
  EXPECT_NE(make_factor(s, o)->sample(), first);

  // Resampling is explicit: linearising never changes the sample; resampled() is the next epoch.
  const std::shared_ptr<GeometricFactor> next = fixed->resampled();
  EXPECT_EQ(fixed->epoch(), 0u);
  EXPECT_EQ(next->epoch(), 1u);
  EXPECT_EQ(next->keys(), fixed->keys());
  EXPECT_NE(next->sample(), first);
  EXPECT_EQ(next->resampled()->sample(), fixed->resampled()->resampled()->sample());
  const LinearFactor lf = next->linearize(s.values);
  EXPECT_EQ(next->epoch(), 1u);
  // error() evaluates the same sample as linearize(), so the two agree.
  EXPECT_NEAR(lf.error, next->error(s.values), 1e-5 * lf.error);
  const auto check = numerical::check_gradient(*next, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
}

}  // namespace
}  // namespace df
