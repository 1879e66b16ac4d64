// Keyframe levels: validation, decoding p = p0 + J·c and d = a(1 − p)/p, pyramid construction.
#include <gtest/gtest.h>

#include <stdexcept>

#include "factor_test_util.h"
#include "factors/keyframe.h"
#include "core/proximity.h"

namespace df {
namespace {

TEST(Keyframe, DecodesDepthFromTheAffineProximityModel) {
  std::mt19937 rng(1);
  const double a = 1.7;
  const auto kf = test::random_keyframe(rng, 32, 24, 2, 8, a);
  const Eigen::VectorXd code = test::random_code(rng, 8, 1.0);
  const KeyframeLevel& l = kf->level(1);
  for (int y = 0; y < l.height(); y += 3)
    for (int x = 0; x < l.width(); x += 5) {
      double p = l.p0(x, y);
      for (int k = 0; k < 8; ++k) p += l.J[(y * l.width() + x) * 8 + k] * code[k];
      EXPECT_NEAR(kf->proximity(1, x, y, code), p, 1e-12);
      EXPECT_NEAR(kf->depth(1, x, y, code), a * (1 - p) / p, 1e-9);
      EXPECT_NEAR(depth_to_proximity(proximity_to_depth(p, a), a), p, 1e-12);
    }
  EXPECT_FLOAT_EQ(kf->depth_image(1, code)(3, 4), float(kf->depth(1, 3, 4, code)));
}

TEST(Keyframe, InvalidProximityHasNoDepth) {
  std::mt19937 rng(2);
  const auto kf = test::random_keyframe(rng, 16, 12, 1, 2, 2.0);
  // A code large enough to push proximity out of (0, 1) somewhere gives depth 0 there.
  Eigen::VectorXd code = Eigen::VectorXd::Constant(2, 1e4);
  const ImageF d = kf->depth_image(0, code);
  const ImageF p = kf->proximity_image(0, code);
  for (std::size_t k = 0; k < d.size(); ++k)
    if (!valid_proximity(p.data()[k])) {
      EXPECT_EQ(d.data()[k], 0.f);
    }
}

TEST(Keyframe, MakeKeyframeBuildsThePyramidAndCameras) {
  std::mt19937 rng(3);
  const auto kf = test::random_keyframe(rng, 40, 30, 3, 4, 2.0);
  ASSERT_EQ(kf->num_levels(), 3);
  EXPECT_EQ(kf->level(2).width(), 10);
  EXPECT_EQ(kf->level(2).height(), 8);
  EXPECT_DOUBLE_EQ(kf->level(2).camera.fx, test::test_camera(40, 30).at_level(2).fx);
  EXPECT_EQ(kf->level(1).gx.width(), 20);
  EXPECT_TRUE(kf->has_depth());
  EXPECT_EQ(kf->code_size(), 4);
}

TEST(Keyframe, RejectsInconsistentLevels) {
  std::mt19937 rng(4);
  const auto kf = test::random_keyframe(rng, 16, 12, 1, 3, 2.0);
  KeyframeLevel l = kf->level(0);
  l.J.pop_back();
  EXPECT_THROW(Keyframe({l}, 2.0, 3), std::invalid_argument);
  l = kf->level(0);
  l.p0 = ImageF(5, 5);
  EXPECT_THROW(Keyframe({l}, 2.0, 3), std::invalid_argument);
  EXPECT_THROW(Keyframe({kf->level(0)}, 0.0, 3), std::invalid_argument);
  // A frame without depth is fine.
  const Keyframe frame = make_keyframe(kf->level(0).image, kf->level(0).camera, {}, 2.0, 3, 2);
  EXPECT_FALSE(frame.has_depth());
  EXPECT_EQ(frame.num_levels(), 2);
}

}  // namespace
}  // namespace df
