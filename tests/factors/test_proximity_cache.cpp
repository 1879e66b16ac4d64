// The shared decode of a keyframe level's proximity (factors/proximity_cache.h): the same values
// as decoding pixel by pixel, one decode per level and code, a bounded number kept, thread-safe.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "factor_test_util.h"
#include "factors/keyframe.h"

namespace df {
namespace {

TEST(ProximityCache, DecodesEveryPixelLikeProximity) {
  std::mt19937 rng(1);
  const auto kf = test::random_keyframe(rng, 32, 24, 2, 8, 1.7);
  const Eigen::VectorXd code = test::random_code(rng, 8, 1.0);
  for (int level = 0; level < 2; ++level) {
    const auto p = kf->shared_proximity(level, code);
    const KeyframeLevel& l = kf->level(level);
    ASSERT_EQ(p->size(), std::size_t(l.width() * l.height()));
    for (int y = 0; y < l.height(); ++y)
      for (int x = 0; x < l.width(); ++x)
        EXPECT_EQ((*p)[std::size_t(y * l.width() + x)], kf->proximity(level, x, y, code)) << x << " " << y;
  }
}

TEST(ProximityCache, DecodesASelectionOnlyAndKeepsItApart) {
  std::mt19937 rng(3);
  const auto kf = test::random_keyframe(rng, 32, 24, 2, 8, 1.7);
  const Eigen::VectorXd code = test::random_code(rng, 8, 1.0);
  const auto pixels = kf->strongest_pixels(0, 0.3);
  ASSERT_GT(pixels->size(), 10u);
  const auto p = kf->shared_proximity(0, code, pixels);
  const KeyframeLevel& l = kf->level(0);
  std::vector<char> chosen(std::size_t(l.width() * l.height()), 0);
  for (int idx : *pixels) chosen[std::size_t(idx)] = 1;
  for (int idx = 0; idx < l.width() * l.height(); ++idx) {
    if (chosen[std::size_t(idx)])
      EXPECT_EQ((*p)[std::size_t(idx)], kf->proximity(0, idx % l.width(), idx / l.width(), code)) << idx;
    else
      EXPECT_TRUE(std::isnan((*p)[std::size_t(idx)])) << idx << ": not selected, not decoded";
  }
  EXPECT_EQ(kf->shared_proximity(0, code, pixels), p);  // kept
  const auto every = kf->shared_proximity(0, code);     // every pixel: another decode
  EXPECT_NE(every, p);
  for (std::size_t k = 0; k < every->size(); ++k) EXPECT_FALSE(std::isnan((*every)[k]));
}

TEST(ProximityCache, OneDecodePerLevelAndCodeAndABoundedNumberKept) {
  std::mt19937 rng(2);
  const auto kf = test::random_keyframe(rng, 16, 12, 2, 4, 2.0);
  const Eigen::VectorXd c1 = test::random_code(rng, 4, 1.0);
  Eigen::VectorXd c2 = c1;
  c2[3] = std::nextafter(c2[3], 1e9);  // one bit apart: another code
  const auto a = kf->shared_proximity(0, c1);
  EXPECT_EQ(kf->shared_proximity(0, c1), a);  // the same decode, not a new one
  EXPECT_NE(kf->shared_proximity(0, c2), a);
  EXPECT_NE(kf->shared_proximity(1, c1), a);  // another level
  EXPECT_EQ(kf->shared_proximity(0, c1), a);  // still kept: three entries
  // Asking for kEntries other decodes pushes the first one out; a new decode gives equal values.
  for (int k = 0; k < ProximityCache::kEntries; ++k)
    kf->shared_proximity(0, Eigen::VectorXd::Constant(4, 0.1 * (k + 1)));
  const auto again = kf->shared_proximity(0, c1);
  EXPECT_NE(again, a);
  EXPECT_EQ(*again, *a);
  // A copied keyframe starts empty (its levels could differ after the copy).
  const Keyframe copy = *kf;
  EXPECT_NE(copy.shared_proximity(0, c1), again);
}

TEST(ProximityCache, ConcurrentCallersShareOneDecode) {
  std::mt19937 rng(3);
  const auto kf = test::random_keyframe(rng, 64, 48, 1, 8, 2.0);
  const Eigen::VectorXd code = test::random_code(rng, 8, 1.0);
  std::vector<std::shared_ptr<const std::vector<double>>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) threads.emplace_back([&, t] { got[t] = kf->shared_proximity(0, code); });
  for (std::thread& t : threads) t.join();
  for (const auto& g : got) EXPECT_EQ(g, got[0]);
}

}  // namespace
}  // namespace df
