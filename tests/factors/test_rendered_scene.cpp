// Ground truth on rendered data: with P0 the true proximity and the zero code, every factor's
// residuals vanish at the true poses (up to interpolation and rendering effects), and a perturbed
// pose raises each error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "factors/geometric_factor.h"
#include "factors/photometric_factor.h"
#include "factors/reprojection_factor.h"
#include "rendered_scene.h"

namespace df {
namespace {

constexpr int kCode = 8;
constexpr double kAvgDepth = 2.0;

class RenderedScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    views_ = new test::RenderedViews(
        test::render_views(128, 96, 3, kCode, kAvgDepth, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.08, 0.03, 0.04)}));
  }
  static void TearDownTestSuite() { delete views_; }

  Values truth() const {
    Values v;
    for (int k = 0; k < 2; ++k) {
      v.insert(Key::keyframe_pose(k), views_->T_wc[k]);
      v.insert(Key::keyframe_code(k), Eigen::VectorXd(Eigen::VectorXd::Zero(kCode)));
    }
    return v;
  }
  static Values perturbed(Values v) {
    Eigen::Matrix<double, 6, 1> xi;
    xi << 0.01, -0.005, 0.005, 0.004, -0.006, 0.003;  // ~1 cm, ~0.45°
    v.retract(Key::keyframe_pose(1), xi);
    return v;
  }

  static test::RenderedViews* views_;
};
test::RenderedViews* RenderedScene::views_ = nullptr;

double rms_of_valid(const Eigen::VectorXd& r, int* count) {
  double s = 0;
  int n = 0;
  for (int k = 0; k < r.size(); ++k)
    if (r[k] != 0) s += r[k] * r[k], ++n;
  *count = n;
  return n ? std::sqrt(s / n) : 0;
}

TEST_F(RenderedScene, PhotometricResidualVanishesAtTheTruth) {
  PhotometricOptions o;
  o.pixel_share = 1;  // every pixel of the view
  const PhotometricFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), views_->keyframes[0],
                            views_->keyframes[1], 0, o);
  int n = 0;
  const double rms = rms_of_valid(f.whitened_residuals(truth()), &n);
  EXPECT_GT(n, 128 * 96 / 2);
  // Bilinear resampling of an image with texture at the pixel scale, occlusion boundaries and
  // mip-filtered textures seen at two distances leave a small residual; intensities span [0, 1].
  std::printf("photometric RMS at truth %.4f over %d pixels\n", rms, n);
  EXPECT_LT(rms, 0.03);
  const double e0 = f.error(truth()), e1 = f.error(perturbed(truth()));
  std::printf("photometric error truth %.3f perturbed %.3f\n", e0, e1);
  EXPECT_GT(e1, 2 * e0);
}

TEST_F(RenderedScene, GeometricResidualVanishesAtTheTruth) {
  GeometricOptions o;
  o.samples = 2000;
  const GeometricFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), Key::keyframe_code(1),
                          views_->keyframes[0], views_->keyframes[1], 0, o);
  Eigen::VectorXd r = f.whitened_residuals(truth()) * o.sigma;
  std::vector<double> a;
  for (int k = 0; k < r.size(); ++k)
    if (r[k] != 0) a.push_back(std::abs(r[k]));
  ASSERT_GT(a.size(), 1000u);
  std::sort(a.begin(), a.end());
  const double median = a[a.size() / 2], p90 = a[a.size() * 9 / 10];
  std::printf("geometric |r| median %.5f m, 90%% %.5f m over %zu samples\n", median, p90, a.size());
  // Bilinear interpolation of proximity on smooth surfaces is exact to second order; the tail is
  // occlusion boundaries, where interpolating across a depth edge is meaningless.
  EXPECT_LT(median, 2e-3);
  EXPECT_LT(p90, 2e-2);
  EXPECT_GT(f.error(perturbed(truth())), 2 * f.error(truth()));
}

TEST_F(RenderedScene, ReprojectionOfExactCorrespondencesIsZero) {
  const auto& kf0 = views_->keyframes[0];
  const PinholeCamera& cam = views_->camera;
  const SE3d T_10 = views_->T_wc[1].inverse() * views_->T_wc[0];
  std::vector<Correspondence> matches;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> ux(2, 125), uy(2, 93);
  while (matches.size() < 200) {
    const int x = ux(rng), y = uy(rng);
    const double d = kf0->depth(0, x, y, Eigen::VectorXd(Eigen::VectorXd::Zero(kCode)));
    if (d <= 0) continue;
    const Eigen::Vector3d q = T_10 * cam.unproject(Eigen::Vector2d(x, y), d);
    if (q.z() <= 0) continue;
    const Eigen::Vector2d xj = cam.project(q);
    if (!cam.in_image(xj)) continue;
    matches.push_back({Eigen::Vector2d(x, y), xj, 1.0});
  }
  const ReprojectionFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), kf0, cam, matches);
  const Eigen::VectorXd r = f.whitened_residuals(truth());
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(f.error(truth()), 1e-10);
  EXPECT_GT(f.error(perturbed(truth())), 1.0);
}

}  // namespace
}  // namespace df
