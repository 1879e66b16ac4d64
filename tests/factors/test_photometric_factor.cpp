// Photometric factor: analytic gradient and Hessian against central differences on the manifold,
// for every key, in the Huber's quadratic and robust regions; threads and uncertainty weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/proximity.h"
#include "factor_test_util.h"
#include "factors/photometric_factor.h"

namespace df {
namespace {

constexpr int kCode = 8;
constexpr double kAvgDepth = 2.0;

struct PhotometricSetup {
  std::shared_ptr<Keyframe> i, j;
  Values values;
  std::vector<Key> keys{Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1)};
};

PhotometricSetup make_setup(unsigned seed) {
  std::mt19937 rng(seed);
  PhotometricSetup s;
  s.i = test::random_keyframe(rng, 48, 36, 2, kCode, kAvgDepth);
  s.j = test::random_keyframe(rng, 48, 36, 2, kCode, kAvgDepth);
  const SE3d T_wi = test::random_pose(rng, 1.0, 0.5);
  s.values.insert(s.keys[0], T_wi);
  s.values.insert(s.keys[1], test::random_code(rng, kCode, 1.0));
  s.values.insert(s.keys[2], T_wi * test::random_pose(rng, 0.05, 0.03));
  return s;
}

PhotometricOptions exact_options(double huber) {
  PhotometricOptions o;
  o.exact_image_gradient = true;  // the derivative of the interpolant error() samples
  o.huber_delta = huber;
  o.pixel_share = 1;  // every pixel: the checks cover the whole image (a share has its own test)
  return o;
}

TEST(PhotometricFactor, GradientMatchesNumericalInQuadraticRegion) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const PhotometricSetup s = make_setup(seed);
    const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(10.0));
    EXPECT_GT(f.valid_pixels(s.values), 1000);
    const auto check = numerical::check_gradient(f, s.values, 1e-7);
    EXPECT_TRUE(check.ok(1e-3)) << check.report;
  }
}

TEST(PhotometricFactor, GradientMatchesNumericalInRobustRegion) {
  for (unsigned seed : {4u, 5u}) {
    const PhotometricSetup s = make_setup(seed);
    const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(0.02));
    const auto check = numerical::check_gradient(f, s.values, 1e-7);
    EXPECT_TRUE(check.ok(1e-3)) << check.report;
  }
}

TEST(PhotometricFactor, GradientAtCoarserLevel) {
  const PhotometricSetup s = make_setup(6);
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 1, exact_options(0.05));
  const auto check = numerical::check_gradient(f, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
}

TEST(PhotometricFactor, HessianIsJtJOfTheResiduals) {
  const PhotometricSetup s = make_setup(7);
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(10.0));
  const LinearFactor lf = f.linearize(s.values);
  ASSERT_EQ(lf.dim(), 12 + kCode);
  EXPECT_LT(test::hessian_mismatch(
                lf.H, [&](const Values& v) { return f.whitened_residuals(v); }, s.values, s.keys),
            1e-3);
  EXPECT_NEAR(lf.error, 0.5 * f.whitened_residuals(s.values).squaredNorm(), 1e-4 * lf.error);
}

TEST(PhotometricFactor, SampledImageGradientIsCloseToTheExactOne) {
  // Central-difference gradients of a smooth image differ from the interpolant's slope by O(h²I'''); compared on H
  // (g is a sum of cancelling terms, so its relative change says little).
  const PhotometricSetup s = make_setup(8);
  PhotometricOptions o;
  o.huber_delta = 10;
  o.pixel_share = 1;
  const PhotometricFactor sampled(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  const PhotometricFactor exact(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(10.0));
  const Eigen::MatrixXd H0 = sampled.linearize(s.values).H, H1 = exact.linearize(s.values).H;
  EXPECT_LT((H0 - H1).norm(), 0.1 * H1.norm());
}

TEST(PhotometricFactor, ThreadCountAndBlockSizeDoNotChangeTheResult) {
  const PhotometricSetup s = make_setup(9);
  PhotometricOptions o = exact_options(0.05);
  o.threads = 1;
  o.min_pixels_per_thread = 1;  // really two threads on this small image
  o.block_size = 7;
  const LinearFactor a = PhotometricFactor(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o).linearize(s.values);
  o.threads = 2;
  o.block_size = 128;
  const PhotometricFactor f2(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  const LinearFactor b = f2.linearize(s.values);
  EXPECT_LT((a.H - b.H).cwiseAbs().maxCoeff(), 1e-5 * a.H.cwiseAbs().maxCoeff());
  EXPECT_LT((a.g - b.g).cwiseAbs().maxCoeff(), 1e-5 * a.g.cwiseAbs().maxCoeff());
  EXPECT_NEAR(a.error, b.error, 1e-9 * a.error);
  EXPECT_NEAR(b.error, f2.error(s.values), 1e-5 * b.error);
  EXPECT_TRUE(b.H.isApprox(b.H.transpose()));
}

TEST(PhotometricFactor, UncertaintyWeightsKeepTheGradientExact) {
  const PhotometricSetup s = make_setup(10);
  PhotometricOptions o = exact_options(0.05);
  o.uncertainty_power = 2;
  const PhotometricFactor weighted(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  const auto check = numerical::check_gradient(weighted, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
  const PhotometricFactor plain(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(0.05));
  EXPECT_NE(weighted.error(s.values), plain.error(s.values));
}

TEST(PhotometricFactor, APixelShareUsesTheLargestGradientsAndKeepsTheGradientExact) {
  const PhotometricSetup s = make_setup(13);
  PhotometricOptions o = exact_options(0.05);
  o.pixel_share = 0.25;
  const PhotometricFactor part(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  const PhotometricFactor all(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(0.05));
  const int n_all = all.valid_pixels(s.values), n_part = part.valid_pixels(s.values);
  EXPECT_LE(n_part, int(std::ceil(0.25 * 48 * 36)));
  EXPECT_GT(n_part, n_all / 8);
  const auto check = numerical::check_gradient(part, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
  // The used pixels are those of largest |∇I_i|: every unused pixel's residual is 0 in the
  // whitened residuals, and the smallest used gradient is at least the largest unused one.
  const Eigen::VectorXd r = part.whitened_residuals(s.values);
  const KeyframeLevel& li = s.i->level(0);
  double min_used = 1e300, max_unused = 0;
  const Eigen::VectorXd r_all = all.whitened_residuals(s.values);
  for (int k = 0; k < int(r.size()); ++k) {
    const double g = std::hypot(li.gx.data()[k], li.gy.data()[k]);
    if (r[k] != 0) min_used = std::min(min_used, g);
    else if (r_all[k] != 0) max_unused = std::max(max_unused, g);
  }
  EXPECT_GE(min_used, max_unused);
  // Same linear model as the dense factor restricted to those pixels: H and error are smaller.
  EXPECT_LT(part.error(s.values), all.error(s.values));
}

TEST(PhotometricFactor, PixelsWarpedOutsideJAreSkipped) {
  PhotometricSetup s = make_setup(11);
  // j looking the other way: nothing lands in front of it.
  s.values.pose(s.keys[2]) =
      s.values.pose(s.keys[0]) * SE3d::exp((Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, M_PI, 0).finished());
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(0.1));
  EXPECT_EQ(f.valid_pixels(s.values), 0);
  const LinearFactor lf = f.linearize(s.values);
  EXPECT_EQ(lf.error, 0);
  EXPECT_EQ(lf.H.norm(), 0);
}

/// A keyframe of the random setup's image whose level-0 depth is `far` [m] everywhere except the
/// box [x0, x1) × [y0, y1), which is at `near` (J zero: the code does not move the depth).
std::shared_ptr<Keyframe> box_keyframe(const Keyframe& like, double far, double near, int x0, int x1, int y0, int y1) {
  const KeyframeLevel& l = like.level(0);
  ProximityLevel pl;
  pl.p0 = ImageF(l.width(), l.height());
  pl.J.assign(std::size_t(l.width()) * l.height() * kCode, 0.f);
  for (int y = 0; y < l.height(); ++y)
    for (int x = 0; x < l.width(); ++x) {
      const bool in_box = x >= x0 && x < x1 && y >= y0 && y < y1;
      pl.p0(x, y) = float(depth_to_proximity(in_box ? near : far, kAvgDepth));
    }
  return std::make_shared<Keyframe>(make_keyframe(l.image, l.camera, {pl}, kAvgDepth, kCode));
}

TEST(PhotometricFactor, PixelsBehindJsSurfaceAreLeftOutAsOccluded) {
  PhotometricSetup s = make_setup(21);
  // i sees a wall at 3 m; j, at the same pose, has a box at 1 m in front of part of it: those
  // pixels of i are hidden in j.
  const auto i = box_keyframe(*s.i, 3.0, 3.0, 0, 0, 0, 0);
  const auto j = box_keyframe(*s.j, 3.0, 1.0, 10, 30, 8, 20);  // another image: residuals are not 0
  s.values.pose(s.keys[2]) = s.values.pose(s.keys[0]);
  s.values.vector(s.keys[1]).setZero();
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], i, j, 0, exact_options(0.1));
  EXPECT_EQ(f.occluded_pixels(), 0);
  const auto masked = f.without_occluded(s.values, Eigen::VectorXd::Zero(kCode));
  const Eigen::VectorXd r = masked->whitened_residuals(s.values);
  const Eigen::VectorXd r_all = f.whitened_residuals(s.values);
  int left_out = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 48; ++x) {
      const int k = y * 48 + x;
      if (r[k] == 0 && r_all[k] != 0) ++left_out;
      // Inside the box: hidden. Farther than the stencil (and a rounding of x̂ = x) from it: kept.
      if (x >= 10 && x < 30 && y >= 8 && y < 20) {
        EXPECT_EQ(r[k], 0) << x << "," << y;
      }
      if (x < 8 || x > 30 || y < 6 || y > 20) {
        EXPECT_EQ(r[k], r_all[k]) << x << "," << y;
      }
    }
  EXPECT_GE(left_out, 20 * 12);
  EXPECT_EQ(masked->occluded_pixels(), left_out);
  EXPECT_EQ(masked->valid_pixels(s.values), f.valid_pixels(s.values) - left_out);
  // The other way round nothing is hidden: the box is in front of the wall.
  const PhotometricFactor back(s.keys[0], s.keys[1], s.keys[2], j, i, 0, exact_options(0.1));
  EXPECT_EQ(back.without_occluded(s.values, Eigen::VectorXd::Zero(kCode))->occluded_pixels(), 0);
  // A wall only a little deeper than j's surface is inside the tolerance and stays.
  const auto close = box_keyframe(*s.j, 3.0, 2.8, 10, 30, 8, 20);
  const PhotometricFactor near(s.keys[0], s.keys[1], s.keys[2], i, close, 0, exact_options(0.1));
  EXPECT_EQ(near.without_occluded(s.values, Eigen::VectorXd::Zero(kCode))->occluded_pixels(), 0);
}

TEST(PhotometricFactor, AnOcclusionMaskKeepsTheGradientExact) {
  const PhotometricSetup s = make_setup(22);
  PhotometricOptions o = exact_options(0.05);
  o.occlusion_tolerance = 0.01;  // the random depths differ by tens of percent: some pixels go
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  std::mt19937 rng(5);
  const Eigen::VectorXd code_j = test::random_code(rng, kCode, 1.0);
  const auto masked = f.without_occluded(s.values, code_j);
  EXPECT_GT(masked->occluded_pixels(), 50);
  EXPECT_GT(masked->valid_pixels(s.values), 200);
  const auto check = numerical::check_gradient(*masked, s.values, 1e-7);
  EXPECT_TRUE(check.ok(1e-3)) << check.report;
  // Masking again at the same values leaves out nothing more.
  EXPECT_EQ(masked->without_occluded(s.values, code_j)->valid_pixels(s.values), masked->valid_pixels(s.values));
  // With a pixel share the mask applies to the shared pixels only.
  o.pixel_share = 0.3;
  const PhotometricFactor part(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, o);
  EXPECT_LE(part.without_occluded(s.values, code_j)->valid_pixels(s.values), part.valid_pixels(s.values));
}

TEST(PhotometricFactor, OcclusionMaskNeedsJsDepthAndItsCode) {
  const PhotometricSetup s = make_setup(23);
  const auto frame =
      std::make_shared<Keyframe>(make_keyframe(s.j->level(0).image, s.j->level(0).camera, {}, 2.0, kCode, 2));
  const PhotometricFactor to_frame(s.keys[0], s.keys[1], s.keys[2], s.i, frame, 0, exact_options(0.1));
  const auto same = to_frame.without_occluded(s.values, Eigen::VectorXd());
  EXPECT_EQ(same->occluded_pixels(), 0);
  EXPECT_DOUBLE_EQ(same->error(s.values), to_frame.error(s.values));
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0, exact_options(0.1));
  EXPECT_THROW(f.without_occluded(s.values, Eigen::VectorXd::Zero(kCode + 1)), std::invalid_argument);
}

TEST(PhotometricFactor, RejectsMissingLevelOrDepth) {
  const PhotometricSetup s = make_setup(12);
  EXPECT_THROW(PhotometricFactor(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 5), std::invalid_argument);
  const auto frame =
      std::make_shared<Keyframe>(make_keyframe(s.j->level(0).image, s.j->level(0).camera, {}, 2.0, kCode, 2));
  EXPECT_THROW(PhotometricFactor(s.keys[0], s.keys[1], s.keys[2], frame, s.j, 0), std::invalid_argument);
  // A frame without depth may be j.
  EXPECT_NO_THROW(PhotometricFactor(s.keys[0], s.keys[1], s.keys[2], s.i, frame, 0));
  // A code variable of the wrong size is refused, not read out of bounds.
  Values wrong = s.values;
  wrong.vector(s.keys[1]) = Eigen::VectorXd::Zero(kCode + 1);
  const PhotometricFactor f(s.keys[0], s.keys[1], s.keys[2], s.i, s.j, 0);
  EXPECT_THROW(f.linearize(wrong), std::invalid_argument);
  EXPECT_THROW(f.error(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace df
