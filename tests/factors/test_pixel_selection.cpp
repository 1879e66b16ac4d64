// The pixels a share of a photometric factor uses (factors/pixel_selection.h): the largest
// gradients, in memory order, deterministic, and chosen once per keyframe level and share.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "factor_test_util.h"
#include "factors/keyframe.h"

namespace df {
namespace {

TEST(PixelSelection, TheLargestGradientsInMemoryOrder) {
  std::mt19937 rng(3);
  const auto kf = test::random_keyframe(rng, 40, 30, 2, 8, 1.7);
  const KeyframeLevel& l = kf->level(0);
  const int count = l.width() * l.height();
  const std::vector<int> p = strongest_gradient_pixels(l, 0.3);
  ASSERT_EQ(int(p.size()), int(std::ceil(0.3 * count)));
  EXPECT_TRUE(std::is_sorted(p.begin(), p.end()));
  EXPECT_EQ(std::adjacent_find(p.begin(), p.end()), p.end());  // no pixel twice
  auto g2 = [&](int k) { return l.gx.data()[k] * l.gx.data()[k] + l.gy.data()[k] * l.gy.data()[k]; };
  std::vector<char> used(std::size_t(count), 0);
  float min_used = 1e30f, max_unused = 0;
  for (int k : p) used[std::size_t(k)] = 1, min_used = std::min(min_used, g2(k));
  for (int k = 0; k < count; ++k)
    if (!used[std::size_t(k)]) max_unused = std::max(max_unused, g2(k));
  EXPECT_GE(min_used, max_unused);
  EXPECT_EQ(strongest_gradient_pixels(l, 1.0).size(), std::size_t(count));
  EXPECT_EQ(strongest_gradient_pixels(l, 1e-9).size(), 1u);  // at least one
}

TEST(PixelSelection, AKeyframeChoosesOncePerLevelAndShare) {
  std::mt19937 rng(4);
  const auto kf = test::random_keyframe(rng, 40, 30, 2, 8, 1.7);
  const auto a = kf->strongest_pixels(0, 0.35);
  EXPECT_EQ(kf->strongest_pixels(0, 0.35), a);  // the same selection, not a new one
  EXPECT_EQ(*a, strongest_gradient_pixels(kf->level(0), 0.35));
  EXPECT_NE(kf->strongest_pixels(1, 0.35), a);
  EXPECT_EQ(*kf->strongest_pixels(1, 0.35), strongest_gradient_pixels(kf->level(1), 0.35));
  EXPECT_EQ(kf->strongest_pixels(0, 0.5)->size(), std::size_t(std::ceil(0.5 * 40 * 30)));
  const Keyframe copy = *kf;  // a copy chooses again (its levels may change), with the same result
  EXPECT_NE(copy.strongest_pixels(0, 0.35), a);
  EXPECT_EQ(*copy.strongest_pixels(0, 0.35), *a);
}

}  // namespace
}  // namespace df
