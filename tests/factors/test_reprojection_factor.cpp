// Reprojection factor: gradient and Hessian against central differences for every key, Cauchy
// quadratic and robust regions, per-match weights.
#include <gtest/gtest.h>

#include "factor_test_util.h"
#include "factors/reprojection_factor.h"

namespace df {
namespace {

constexpr int kCode = 8;

struct ReprojectionSetup {
  std::shared_ptr<Keyframe> i;
  PinholeCamera cam_j;
  Values values;
  std::vector<Correspondence> matches;
  std::vector<Key> keys{Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1)};
};

ReprojectionSetup make_setup(unsigned seed, double noise_px) {
  std::mt19937 rng(seed);
  ReprojectionSetup s;
  s.i = test::random_keyframe(rng, 64, 48, 1, kCode, 2.0);
  s.cam_j = s.i->level(0).camera;
  const SE3d T_wi = test::random_pose(rng, 1.0, 0.5);
  s.values.insert(s.keys[0], T_wi);
  s.values.insert(s.keys[1], test::random_code(rng, kCode, 1.0));
  s.values.insert(s.keys[2], T_wi * test::random_pose(rng, 0.05, 0.03));
  std::uniform_real_distribution<double> ux(0, 63), uy(0, 47), uw(0.5, 2);
  std::normal_distribution<double> n(0, noise_px);
  for (int k = 0; k < 50; ++k)
    s.matches.push_back({Eigen::Vector2d(ux(rng), uy(rng)),
                         Eigen::Vector2d(ux(rng), uy(rng)) * 0.1 + Eigen::Vector2d(25 + n(rng), 20 + n(rng)), uw(rng)});
  return s;
}

TEST(ReprojectionFactor, GradientAndHessianMatchNumerical) {
  for (double scale : {1e4, 2.0}) {  // quadratic region, then robust
    const ReprojectionSetup s = make_setup(1, 5.0);
    ReprojectionOptions o;
    o.cauchy_scale = scale;
    const ReprojectionFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.cam_j, s.matches, o);
    EXPECT_EQ(f.num_matches(), 50);
    const auto check = numerical::check_gradient(f, s.values, 1e-6);
    EXPECT_TRUE(check.ok(1e-5)) << check.report;
    if (scale > 100) {
      const LinearFactor lf = f.linearize(s.values);
      EXPECT_LT(test::hessian_mismatch(
                    lf.H, [&](const Values& v) { return f.whitened_residuals(v); }, s.values, s.keys, 1e-6),
                1e-4);
    }
  }
}

TEST(ReprojectionFactor, WeightsScaleTheError) {
  ReprojectionSetup s = make_setup(2, 1.0);
  const ReprojectionFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.cam_j, s.matches);
  for (auto& m : s.matches) m.weight *= 3;
  const ReprojectionFactor f3(s.keys[0], s.keys[1], s.keys[2], s.i, s.cam_j, s.matches);
  EXPECT_NEAR(f3.error(s.values), 3 * f.error(s.values), 1e-9 * f.error(s.values));
  for (auto& m : s.matches) m.weight = 0;
  const ReprojectionFactor f0(s.keys[0], s.keys[1], s.keys[2], s.i, s.cam_j, s.matches);
  EXPECT_EQ(f0.linearize(s.values).g.norm(), 0);
}

TEST(ReprojectionFactor, DropsMatchesOutsideTheImage) {
  ReprojectionSetup s = make_setup(3, 1.0);
  s.matches.push_back({Eigen::Vector2d(-3, 4), Eigen::Vector2d(1, 1), 1});
  s.matches.push_back({Eigen::Vector2d(3, 47.5), Eigen::Vector2d(1, 1), 1});
  const ReprojectionFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.cam_j, s.matches);
  EXPECT_EQ(f.num_matches(), 50);
}

}  // namespace
}  // namespace df
