// Essential-matrix RANSAC: exact synthetic correspondences with planted outliers, conventions of the
// returned pose, rejection of degenerate input.
#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "feature_test_data.h"
#include "features/geometric_verification.h"

namespace df {
namespace {

struct Correspondences {
  std::vector<Keypoint> kp_i, kp_j;
  std::vector<Match> matches;
  std::vector<bool> outlier;
};

/// Random points 1–4 m in front of camera i seen by both cameras, pixel noise `sigma`, and a
/// fraction `outliers` of the matches replaced by random pixel pairs.
Correspondences make_correspondences(const PinholeCamera& cam, const SE3d& T_ji, int n, double sigma, double outliers,
                                     unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  Correspondences c;
  while (static_cast<int>(c.matches.size()) < n) {
    const Eigen::Vector2d px(u(rng) * (cam.width - 1), u(rng) * (cam.height - 1));
    const Eigen::Vector3d X_i = cam.unproject(px, 1 + 3 * u(rng));
    const Eigen::Vector3d X_j = T_ji * X_i;
    if (X_j.z() < 0.1) continue;
    Eigen::Vector2d q = cam.project(X_j);
    if (!cam.in_image(q)) continue;
    Eigen::Vector2d p = px + Eigen::Vector2d(noise(rng), noise(rng));
    q += Eigen::Vector2d(noise(rng), noise(rng));
    const bool bad = u(rng) < outliers;
    if (bad) q = Eigen::Vector2d(u(rng) * (cam.width - 1), u(rng) * (cam.height - 1));
    const int k = static_cast<int>(c.matches.size());
    c.kp_i.push_back({p.cast<float>(), 1, 0});
    c.kp_j.push_back({q.cast<float>(), 1, 0});
    c.matches.push_back({k, k, 0});
    c.outlier.push_back(bad);
  }
  return c;
}

PinholeCamera camera() { return PinholeCamera{210, 210, 127.5, 95.5, 256, 192}; }

SE3d motion(double tx, double ty, double tz, double wx, double wy, double wz) {
  return SE3d::exp((Eigen::Matrix<double, 6, 1>() << tx, ty, tz, wx, wy, wz).finished());
}

TEST(GeometricVerification, RecoversPoseAndRejectsPlantedOutliers) {
  const PinholeCamera cam = camera();
  const SE3d T_ji = motion(0.15, -0.05, 0.08, 0.04, -0.06, 0.03);
  const Correspondences c = make_correspondences(cam, T_ji, 200, 0.3, 0.3, 1);
  const TwoViewGeometry g = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  ASSERT_TRUE(g.valid);
  const double rot_err = test::rotation_angle_deg(T_ji.rotation().transpose() * g.R_ji);
  const double dir_err = test::angle_between_deg(T_ji.translation(), g.t_ji);
  std::printf(
      "exact scene, 30%% outliers, 0.3 px noise: %zu inliers, rotation error %.3f deg, translation direction "
      "error %.2f deg, parallax %.2f deg\n",
      g.inliers.size(), rot_err, dir_err, g.median_parallax_deg);
  // At 256×192 (62° field of view) sideways translation and rotation about the other image axis
  // are hard to tell apart: 0.3 px of noise leaves a few degrees of translation direction.
  EXPECT_LT(rot_err, 0.5);
  EXPECT_LT(dir_err, 8.0);
  EXPECT_NEAR(g.t_ji.norm(), 1.0, 1e-9);
  int true_inliers = 0, planted_kept = 0;
  for (const Match& m : g.inliers) {
    if (c.outlier[static_cast<std::size_t>(m.i)]) {
      ++planted_kept;  // a random pair can land near its epipolar line by chance
    } else {
      ++true_inliers;
    }
  }
  int planted = 0;
  for (bool o : c.outlier) planted += o;
  EXPECT_GT(true_inliers, (200 - planted) * 9 / 10);
  EXPECT_LT(planted_kept, planted / 10);
  EXPECT_GT(g.cheirality_inliers, true_inliers * 9 / 10);
}

TEST(GeometricVerification, ConventionIsTji) {
  // Pure forward motion of j along i's +z: points of i appear closer in j, so t_ji = −z direction.
  const PinholeCamera cam = camera();
  const SE3d T_wi;
  const SE3d T_wj = SE3d(SO3d(), Eigen::Vector3d(0.02, 0, 0.3));
  const SE3d T_ji = T_wj.inverse() * T_wi;
  const Correspondences c = make_correspondences(cam, T_ji, 100, 0.1, 0.0, 2);
  const TwoViewGeometry g = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  ASSERT_TRUE(g.valid);
  EXPECT_LT(test::angle_between_deg(g.t_ji, Eigen::Vector3d(-0.02, 0, -0.3)), 2.0);
  EXPECT_LT(test::rotation_angle_deg(g.R_ji), 0.2);
}

TEST(GeometricVerification, IsDeterministic) {
  const PinholeCamera cam = camera();
  const Correspondences c = make_correspondences(cam, motion(0.1, 0, 0.05, 0, 0.05, 0), 150, 0.5, 0.4, 3);
  const TwoViewGeometry a = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  const TwoViewGeometry b = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  ASSERT_EQ(a.inliers.size(), b.inliers.size());
  EXPECT_EQ(a.R_ji, b.R_ji);
  EXPECT_EQ(a.t_ji, b.t_ji);
}

TEST(GeometricVerification, PureRotationHasNoParallax) {
  const PinholeCamera cam = camera();
  const Correspondences c = make_correspondences(cam, motion(0, 0, 0, 0.02, 0.05, 0), 100, 0.2, 0.0, 4);
  const TwoViewGeometry g = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  ASSERT_TRUE(g.valid);
  EXPECT_LT(g.median_parallax_deg, 0.2);
}

TEST(GeometricVerification, TooFewMatchesIsInvalid) {
  const PinholeCamera cam = camera();
  const Correspondences c = make_correspondences(cam, motion(0.1, 0, 0, 0, 0, 0), 10, 0.1, 0.0, 5);
  const TwoViewGeometry g = verify_matches(c.kp_i, c.kp_j, c.matches, cam, VerificationOptions());
  EXPECT_FALSE(g.valid);
  EXPECT_TRUE(g.inliers.empty());
  EXPECT_TRUE(verify_matches({}, {}, {}, cam, VerificationOptions()).inliers.empty());
}

TEST(GeometricVerification, AllOutliersIsInvalid) {
  const PinholeCamera cam = camera();
  const Correspondences c = make_correspondences(cam, motion(0.1, 0, 0, 0, 0, 0), 60, 0.1, 1.0, 6);
  VerificationOptions o;
  o.min_inliers = 30;
  EXPECT_FALSE(verify_matches(c.kp_i, c.kp_j, c.matches, cam, o).valid);
}

TEST(GeometricVerification, BadInputIsAnError) {
  const PinholeCamera cam = camera();
  const std::vector<Keypoint> kp(20);
  EXPECT_THROW(verify_matches(kp, kp, {{0, 20, 0}}, cam, VerificationOptions()), std::out_of_range);
  VerificationOptions o;
  o.method = "magic";
  EXPECT_THROW(verify_matches(kp, kp, {}, cam, o), UsageError);
  o = VerificationOptions();
  o.min_inliers = 4;
  EXPECT_THROW(verify_matches(kp, kp, {}, cam, o), UsageError);
}

}  // namespace
}  // namespace df
