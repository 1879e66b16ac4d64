// The multi-view experiment on rendered views with a known depth model (P0 = the true proximity,
// J smooth random, so the true code is 0): from perturbed poses and a wrong code, every factor set
// must bring the poses and the depth closer to the truth. The textured-wall scene: in the office
// scene occlusions (not modelled by the photometric factor) bias the minimum by ~1 cm (docs/factors.md).
#include <gtest/gtest.h>

#include <random>

#include "../factors/rendered_scene.h"
#include "core/error.h"
#include "slam/sfm_experiment.h"

namespace df {
namespace {

constexpr int kCode = 8;

std::vector<SfmKeyframe> rendered_keyframes() {
  const test::RenderedViews v = test::render_views(
      128, 96, 3, kCode, 2.0, {{0, 0, 0}, {0.12, 0.02, 0}, {-0.1, -0.03, 0.05}}, synth::SceneFamily::kTexturedWall);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<SfmKeyframe> out;
  for (std::size_t k = 0; k < v.keyframes.size(); ++k) {
    Eigen::VectorXd code(kCode);
    for (int i = 0; i < kCode; ++i) code[i] = 1.5 * n(rng);
    out.push_back({v.keyframes[k], code, Eigen::VectorXd(), v.T_wc[k], v.depth[k]});
  }
  return out;
}

TEST(SfmExperiment, FactorSetNames) {
  EXPECT_EQ(sfm_factor_set_name(kSfmPhotometric | kSfmGeometric), "pho+geo");
  EXPECT_EQ(parse_sfm_factor_set("pho+rep"), kSfmPhotometric | kSfmReprojection);
  EXPECT_EQ(parse_sfm_factor_set("all"), kSfmPhotometric | kSfmReprojection | kSfmGeometric);
  EXPECT_THROW(parse_sfm_factor_set("pho+xyz"), UsageError);
}

TEST(SfmExperiment, MetricsAreZeroAtTheTruth) {
  const auto kfs = rendered_keyframes();
  std::vector<SE3d> T;
  std::vector<Eigen::VectorXd> zero;
  for (const auto& k : kfs) {
    T.push_back(k.T_wc_true);
    zero.push_back(Eigen::VectorXd::Zero(kCode));
  }
  const SfmMetrics m = sfm_metrics(kfs, T, zero);
  EXPECT_NEAR(m.translation_error, 0, 1e-12);
  EXPECT_NEAR(m.rotation_error, 0, 1e-9);
  EXPECT_LT(m.absrel, 1e-5);
  EXPECT_GT(m.pc110, 0.999);
}

TEST(SfmExperiment, AScaledEstimateHasItsScaleFoundAndOnlyThat) {
  // The true depth with every translation relative to keyframe 0 made 1.25 times too long: the
  // scale found is 0.8, the scaled translation error vanishes, and the depth scaled by 0.8 is
  // 20 % short everywhere.
  const auto kfs = rendered_keyframes();
  std::vector<SE3d> T;
  std::vector<Eigen::VectorXd> zero;
  const SE3d T0 = kfs[0].T_wc_true;
  for (const auto& k : kfs) {
    SE3d rel = T0.inverse() * k.T_wc_true;
    rel.translation() *= 1.25;  // the estimate is 1.25 times too large
    T.push_back(T0 * rel);
    zero.push_back(Eigen::VectorXd::Zero(kCode));
  }
  const SfmMetrics m = sfm_metrics(kfs, T, zero);
  EXPECT_NEAR(m.scale, 0.8, 1e-9);
  EXPECT_GT(m.translation_error, 1e-3);
  EXPECT_NEAR(m.translation_error_scaled, 0, 1e-9);
  EXPECT_NEAR(m.rotation_error, 0, 1e-9);
  EXPECT_LT(m.absrel, 1e-5);
  EXPECT_NEAR(m.absrel_scaled, 0.2, 1e-3);
}

// The four sets of the paper's table (the geometric factor alone leaves the rotation weakly
// constrained and is not one of them).
TEST(SfmExperiment, EveryFactorSetImprovesPosesAndDepth) {
  const auto kfs = rendered_keyframes();
  SfmOptions o;
  o.iterations_per_level = 10;
  FactorOptions fo;
  fo.photometric.threads = 1;
  for (unsigned set : std::vector<unsigned>{kSfmPhotometric, kSfmPhotometric | kSfmReprojection, kSfmPhotometric | kSfmGeometric,
                       kSfmPhotometric | kSfmReprojection | kSfmGeometric}) {
    const SfmRun r = run_sfm(kfs, set, o, fo, FeatureOptions{}, GraphOptions{});
    SCOPED_TRACE(sfm_factor_set_name(set));
    EXPECT_GT(r.before.absrel, 0.02);
    EXPECT_LT(r.after.absrel, 0.5 * r.before.absrel);
    EXPECT_LT(r.after.translation_error, 0.5 * r.before.translation_error);
    EXPECT_LT(r.after.rotation_error, 0.5 * r.before.rotation_error);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(SfmExperiment, NeedsTwoKeyframes) {
  auto kfs = rendered_keyframes();
  kfs.resize(1);
  EXPECT_THROW(run_sfm(kfs, kSfmPhotometric, {}, {}, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace df
