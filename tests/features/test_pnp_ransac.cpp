// PnP RANSAC: recovers a known pose from exact and noisy correspondences with a third outliers,
// flags the outliers, is deterministic, and refuses too few points or mismatched inputs.
#include <gtest/gtest.h>

#include <random>

#include "features/pnp_ransac.h"

namespace df {
namespace {

const PinholeCamera kCamera{200, 200, 127.5, 95.5, 256, 192};

struct Problem {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<bool> outlier;
  SE3d T_qm;
};

Problem make_problem(int n, double outlier_share, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, noise_px);
  Problem p;
  SE3d::Tangent xi;
  xi << 0.3, -0.1, 0.2, 0.1, -0.25, 0.05;
  p.T_qm = SE3d::exp(xi);
  while (int(p.points.size()) < n) {
    const Eigen::Vector3d X(u(rng) * 1.5, u(rng) * 1.0, 2.0 + u(rng));
    const Eigen::Vector3d q = p.T_qm * X;
    if (q.z() < 0.2) continue;
    Eigen::Vector2d x(kCamera.fx * q.x() / q.z() + kCamera.cx, kCamera.fy * q.y() / q.z() + kCamera.cy);
    if (x.x() < 0 || x.y() < 0 || x.x() > 255 || x.y() > 191) continue;
    const bool out = u(rng) * 0.5 + 0.5 < outlier_share;
    if (out) x = Eigen::Vector2d(128 + 120 * u(rng), 96 + 90 * u(rng));
    else x += Eigen::Vector2d(g(rng), g(rng));
    p.points.push_back(X);
    p.pixels.push_back(x);
    p.outlier.push_back(out);
  }
  return p;
}

TEST(PnpRansac, RecoversThePoseThroughOutliers) {
  const Problem p = make_problem(120, 0.3, 0.5, 7);
  const PnpResult r = solve_pnp_ransac(p.points, p.pixels, kCamera);
  ASSERT_TRUE(r.valid);
  EXPECT_LT((r.T_qm.translation() - p.T_qm.translation()).norm(), 0.01);
  EXPECT_LT((r.T_qm.so3().inverse() * p.T_qm.so3()).log().norm(), 0.005);
  int true_inliers = 0, flagged_outliers = 0;
  for (int k : r.inliers) {
    true_inliers += !p.outlier[std::size_t(k)];
    flagged_outliers += p.outlier[std::size_t(k)];
  }
  int inliers = 0;
  for (bool o : p.outlier) inliers += !o;
  EXPECT_GE(true_inliers, int(0.95 * inliers));
  EXPECT_LE(flagged_outliers, 2);  // a random pixel may land within 3 px of the right one
}

TEST(PnpRansac, IsDeterministic) {
  const Problem p = make_problem(80, 0.4, 1.0, 3);
  const PnpResult a = solve_pnp_ransac(p.points, p.pixels, kCamera);
  const PnpResult b = solve_pnp_ransac(p.points, p.pixels, kCamera);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.T_qm.translation(), b.T_qm.translation());
}

TEST(PnpRansac, RefusesTooFewPointsAndPureNoise) {
  const Problem few = make_problem(10, 0.0, 0.0, 1);
  EXPECT_FALSE(solve_pnp_ransac(few.points, few.pixels, kCamera).valid);  // fewer than min_inliers (20)
  const Problem noise = make_problem(100, 1.0, 0.0, 2);
  EXPECT_FALSE(solve_pnp_ransac(noise.points, noise.pixels, kCamera).valid);
  std::vector<Eigen::Vector2d> short_pixels(few.pixels.begin(), few.pixels.end() - 1);
  EXPECT_THROW(solve_pnp_ransac(few.points, short_pixels, kCamera), std::invalid_argument);
}

}  // namespace
}  // namespace df
