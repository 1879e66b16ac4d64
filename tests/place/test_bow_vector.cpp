// tf-idf bags of words and the normalised L1 score.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "place/bow_vector.h"

namespace df {
namespace {

TEST(BowVector, TfIdfWeightsNormalised) {
  // Word 1 twice (tf 2/3, idf 2), word 2 once (tf 1/3, idf 1), word 0 once with idf 0 (dropped).
  const BowVector v = make_bow_vector({1, 2, 1, 0}, {0.0, 2.0, 1.0});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].word, 1);
  EXPECT_EQ(v[1].word, 2);
  // Unnormalised 2/4·2 = 1 and 1/4·1 = 0.25; L1-normalised 0.8 and 0.2.
  EXPECT_NEAR(v[0].weight, 0.8, 1e-12);
  EXPECT_NEAR(v[1].weight, 0.2, 1e-12);
  EXPECT_TRUE(make_bow_vector({}, {1.0}).empty());
}

TEST(BowVector, L1ScoreOfIdenticalIsOneOfDisjointIsZero) {
  const BowVector a = make_bow_vector({0, 1, 1, 3}, {1, 1, 1, 1, 1});
  const BowVector b = make_bow_vector({2, 4, 4}, {1, 1, 1, 1, 1});
  EXPECT_NEAR(l1_score(a, a), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(l1_score(a, b), 0.0);
  EXPECT_DOUBLE_EQ(l1_score(a, {}), 0.0);
}

TEST(BowVector, L1ScoreIsOneMinusHalfTheL1DistanceAndSymmetric) {
  std::mt19937 rng(2);
  std::vector<double> idf(50);
  for (double& x : idf) x = 0.1 + (rng() % 100) / 50.0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> wa, wb;
    for (int k = 0; k < 30; ++k) wa.push_back(static_cast<int>(rng() % 50)), wb.push_back(static_cast<int>(rng() % 50));
    const BowVector a = make_bow_vector(wa, idf), b = make_bow_vector(wb, idf);
    std::vector<double> da(50, 0), db(50, 0);
    for (const BowEntry& e : a) da[static_cast<std::size_t>(e.word)] = e.weight;
    for (const BowEntry& e : b) db[static_cast<std::size_t>(e.word)] = e.weight;
    double l1 = 0;
    for (int w = 0; w < 50; ++w) l1 += std::abs(da[static_cast<std::size_t>(w)] - db[static_cast<std::size_t>(w)]);
    EXPECT_NEAR(l1_score(a, b), 1 - 0.5 * l1, 1e-12);
    EXPECT_DOUBLE_EQ(l1_score(a, b), l1_score(b, a));
    EXPECT_GT(l1_score(a, b), 0);
    EXPECT_LT(l1_score(a, b), 1);
  }
}

}  // namespace
}  // namespace df
