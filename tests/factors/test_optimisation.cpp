// The factors in the back end: three rendered keyframes of a textured wall (no occlusions, which
// would bias the photometric minimum: see docs/factors.md), the poses of two perturbed, photometric
// and geometric factors in both directions between every pair plus code priors and a pose prior on
// the first, solved in batch (relinearisation thresholds 0) by graph's IncrementalSolver coarse to
// fine (levels 2, 1, 0): the poses come back to the truth. And two views of the office scene,
// which has occlusions, where masking the occluded pixels brings the photometric minimum closer
// to the truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "factors/geometric_factor.h"
#include "factors/photometric_factor.h"
#include "factors/priors.h"
#include "graph/incremental_solver.h"
#include "rendered_scene.h"

namespace df {
namespace {

constexpr int kCode = 8;

TEST(Optimisation, PhotometricAndGeometricFactorsRecoverThePoses) {
  const test::RenderedViews views = test::render_views(
      128, 96, 3, kCode, 2.0,
      {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.08, 0.03, 0.04), Eigen::Vector3d(-0.06, 0.04, 0.02)},
      synth::SceneFamily::kTexturedWall);
  const int n = 3;
  Values initial;
  Eigen::Matrix<double, 6, 1> xi1, xi2;
  xi1 << 0.02, -0.01, 0.015, 0.01, -0.015, 0.008;  // ~2.7 cm, ~1°
  xi2 << -0.015, 0.02, -0.01, -0.012, 0.008, 0.01;
  for (int k = 0; k < n; ++k) {
    SE3d T = views.T_wc[k];
    if (k == 1) T = T.retract(xi1);
    if (k == 2) T = T.retract(xi2);
    initial.insert(Key::keyframe_pose(k), T);
    initial.insert(Key::keyframe_code(k), Eigen::VectorXd(Eigen::VectorXd::Zero(kCode)));
  }

  GraphOptions go;
  go.relinearize_threshold_pose = 0;  // batch
  go.relinearize_threshold_vector = 0;
  go.max_iterations_per_update = 15;
  IncrementalSolver solver(go);
  CodePriorOptions code_prior;  // codes free to move, N(0, 1)
  code_prior.sigma = 1.0;
  std::vector<std::shared_ptr<const Factor>> fixed{make_pose_prior(Key::keyframe_pose(0), views.T_wc[0])};
  for (int k = 0; k < n; ++k) fixed.push_back(make_code_prior(Key::keyframe_code(k), kCode, code_prior));
  solver.update(fixed, initial);

  PhotometricOptions pho;
  pho.sigma = 0.05;  // about the rendered images' residual at the truth, so that the images outweigh the code prior
  GeometricOptions geo;
  std::vector<FactorId> previous;
  for (int level = 2; level >= 0; --level) {
    std::vector<std::shared_ptr<const Factor>> factors;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        factors.push_back(std::make_shared<PhotometricFactor>(Key::keyframe_pose(i), Key::keyframe_code(i),
                                                              Key::keyframe_pose(j), views.keyframes[i],
                                                              views.keyframes[j], level, pho));
        factors.push_back(std::make_shared<GeometricFactor>(Key::keyframe_pose(i), Key::keyframe_code(i),
                                                            Key::keyframe_pose(j), Key::keyframe_code(j),
                                                            views.keyframes[i], views.keyframes[j], level, geo));
      }
    Values truth = initial;
    for (int k = 0; k < n; ++k) truth.pose(Key::keyframe_pose(k)) = views.T_wc[k];
    double e_truth = 0, e_est = 0;
    for (const auto& f : factors) e_truth += f->error(truth);
    const UpdateStats stats = solver.update(factors, {}, previous);
    for (const auto& f : factors) e_est += f->error(solver.estimate());
    std::printf("level %d: dense error at truth %.4f, at the estimate %.4f\n", level, e_truth, e_est);
    std::printf("level %d: error %.4f -> %.4f in %d iterations\n", level, stats.error_before, stats.error_after,
                stats.iterations);
    EXPECT_FALSE(stats.failed);
    previous = stats.new_factor_ids;
  }
  for (int k = 1; k < n; ++k) {
    const Eigen::Matrix<double, 6, 1> e = views.T_wc[k].local(solver.pose(Key::keyframe_pose(k)));
    std::printf("keyframe %d: translation error %.2e m, rotation error %.2e rad\n", k, e.head<3>().norm(),
                e.tail<3>().norm());
    // From ~2.7 cm and ~1.1° to within 5 mm and 0.25° (4.4e-3 rad): the rendered images' own
    // residual at the truth (RMS ~0.03, texture resampling) with the free codes moves the minimum
    // by a few mm along the weakly observed translation-rotation direction (measured: 1.6 mm /
    // 0.05° and 3.8 mm / 0.15°).
    EXPECT_LT(e.head<3>().norm(), 5e-3);
    EXPECT_LT(e.tail<3>().norm(), 4.4e-3);
  }
}

/// Two office views 9 cm apart (desk and chairs occlude the wall behind them), the second's pose
/// perturbed, photometric factors both ways at levels 2 → 0, codes held at the true depth by a
/// tight prior: the pose error at the end, with or without the occlusion mask refreshed at the
/// estimate before each level.
Eigen::Matrix<double, 6, 1> office_pair_error(const test::RenderedViews& views, bool mask, int* occluded) {
  Eigen::Matrix<double, 6, 1> xi;
  xi << 0.015, -0.01, 0.01, 0.006, -0.008, 0.005;  // ~2 cm, ~0.7°
  Values initial;
  for (int k = 0; k < 2; ++k) {
    initial.insert(Key::keyframe_pose(k), k == 1 ? views.T_wc[k].retract(xi) : views.T_wc[k]);
    initial.insert(Key::keyframe_code(k), Eigen::VectorXd(Eigen::VectorXd::Zero(kCode)));
  }
  GraphOptions go;
  go.relinearize_threshold_pose = 0;
  go.relinearize_threshold_vector = 0;
  go.max_iterations_per_update = 15;
  IncrementalSolver solver(go);
  CodePriorOptions code_prior;
  code_prior.sigma = 1e-3;  // P0 is the true proximity: the depth stays true, only the pose is free
  std::vector<std::shared_ptr<const Factor>> fixed{make_pose_prior(Key::keyframe_pose(0), views.T_wc[0])};
  for (int k = 0; k < 2; ++k) fixed.push_back(make_code_prior(Key::keyframe_code(k), kCode, code_prior));
  solver.update(fixed, initial);
  PhotometricOptions pho;
  pho.sigma = 0.05;
  pho.pixel_share = 1;
  *occluded = 0;
  std::vector<FactorId> previous;
  for (int level = 2; level >= 0; --level) {
    const Values now = solver.estimate();
    std::vector<std::shared_ptr<const Factor>> factors;
    for (int i = 0; i < 2; ++i) {
      const int j = 1 - i;
      auto f = std::make_shared<PhotometricFactor>(Key::keyframe_pose(i), Key::keyframe_code(i), Key::keyframe_pose(j),
                                                   views.keyframes[i], views.keyframes[j], level, pho);
      if (mask) {
        f = f->without_occluded(now, now.vector(Key::keyframe_code(j)));
        *occluded += f->occluded_pixels();
      }
      factors.push_back(f);
    }
    const UpdateStats stats = solver.update(factors, {}, previous);
    EXPECT_FALSE(stats.failed);
    previous = stats.new_factor_ids;
  }
  return views.T_wc[1].local(solver.pose(Key::keyframe_pose(1)));
}

TEST(Optimisation, MaskingOccludedPixelsMovesThePhotometricMinimumTowardsTheTruth) {
  const test::RenderedViews views = test::render_views(128, 96, 3, kCode, 2.0,
                                                       {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.08, 0.03, 0.04)});
  int occluded_off = 0, occluded_on = 0;
  const Eigen::Matrix<double, 6, 1> off = office_pair_error(views, false, &occluded_off);
  const Eigen::Matrix<double, 6, 1> on = office_pair_error(views, true, &occluded_on);
  std::printf("unmasked: %.2f mm, %.3f deg; masked (%d pixels over 3 levels): %.2f mm, %.3f deg\n",
              1e3 * off.head<3>().norm(), off.tail<3>().norm() * 180 / M_PI, occluded_on, 1e3 * on.head<3>().norm(),
              on.tail<3>().norm() * 180 / M_PI);
  EXPECT_EQ(occluded_off, 0);
  EXPECT_GT(occluded_on, 100);
  EXPECT_LT(on.head<3>().norm(), 0.5 * off.head<3>().norm());
}

}  // namespace
}  // namespace df
