// Hamming matching: agreement with a naive search and with OpenCV's BFMatcher, the cross-check and
// ratio tests each rejecting a planted wrong match, the distance cap, and bad input.
#include <gtest/gtest.h>

#include <climits>
#include <random>

#include "core/error.h"
#include "features/descriptors.h"
#include "features/matcher.h"

namespace df {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes random_descriptor(std::mt19937& rng, int bytes = 64) {
  Bytes d(static_cast<std::size_t>(bytes));
  for (auto& b : d) b = static_cast<std::uint8_t>(rng() & 0xff);
  return d;
}

/// `d` with `bits` distinct bits flipped, starting at bit `first`.
Bytes flip(Bytes d, int bits, int first = 0) {
  for (int k = first; k < first + bits; ++k)
    d[static_cast<std::size_t>(k / 8)] ^= static_cast<std::uint8_t>(1u << (k % 8));
  return d;
}

Descriptors make(const std::vector<Bytes>& rows, int bytes = 64) {
  Descriptors d(bytes);
  for (const Bytes& r : rows) d.push_back(r.data());
  return d;
}

bool has_match(const std::vector<Match>& m, int i, int j) {
  for (const Match& x : m)
    if (x.i == i && x.j == j) return true;
  return false;
}

MatcherOptions options(bool cross_check, double ratio, int max_distance = 512) {
  MatcherOptions o;
  o.cross_check = cross_check;
  o.ratio = ratio;
  o.max_distance = max_distance;
  return o;
}

TEST(Descriptors, PopcountDistance) {
  std::mt19937 rng(1);
  const Bytes a = random_descriptor(rng);
  const Descriptors d = make({a, flip(a, 37, 100)});
  EXPECT_EQ(hamming_distance(d.words(0), d.words(1), d.words_per_row()), 37);
  EXPECT_EQ(d.bits(), 512);
  EXPECT_EQ(0, std::memcmp(d.row(0), a.data(), 64));
  // A size that is not a whole number of words is zero-padded: the padding adds nothing.
  const Bytes b = random_descriptor(rng, 12);
  const Descriptors e = make({b, flip(b, 5, 90)}, 12);
  EXPECT_EQ(e.words_per_row(), 2);
  EXPECT_EQ(hamming_distance(e.words(0), e.words(1), 2), 5);
  EXPECT_THROW(Descriptors(0), std::invalid_argument);
}

TEST(Matcher, AgreesWithNaiveSearchAndOpenCv) {
  std::mt19937 rng(2);
  std::vector<Bytes> a, b;
  for (int k = 0; k < 200; ++k) a.push_back(random_descriptor(rng));
  // b: noisy copies of 150 of them (shuffled), and 100 unrelated descriptors.
  std::vector<int> perm(150);
  for (int k = 0; k < 150; ++k) perm[static_cast<std::size_t>(k)] = k;
  std::shuffle(perm.begin(), perm.end(), rng);
  for (int k : perm)
    b.push_back(flip(a[static_cast<std::size_t>(k)], 10 + static_cast<int>(rng() % 60), static_cast<int>(rng() % 400)));
  for (int k = 0; k < 100; ++k) b.push_back(random_descriptor(rng));
  const Descriptors da = make(a), db = make(b);
  for (const MatcherOptions& o : {options(true, 1.0, 90), options(false, 0.8, 512), options(true, 0.9, 120)}) {
    // Naive: full distance table.
    std::vector<std::vector<int>> dist(a.size(), std::vector<int>(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        dist[i][j] = hamming_distance(da.words(static_cast<int>(i)), db.words(static_cast<int>(j)), 8);
    std::vector<Match> expected;
    for (int i = 0; i < da.size(); ++i) {
      int best = INT_MAX, second = INT_MAX, bj = -1;
      for (int j = 0; j < db.size(); ++j) {
        const int d = dist[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        if (d < best) {
          second = best;
          best = d;
          bj = j;
        } else if (d < second) {
          second = d;
        }
      }
      if (best > o.max_distance || (o.ratio < 1 && !(best < o.ratio * second))) continue;
      if (o.cross_check) {
        bool mutual = true;
        for (int k = 0; k < da.size(); ++k) {
          const int d = dist[static_cast<std::size_t>(k)][static_cast<std::size_t>(bj)];
          if (d < best || (d == best && k < i)) mutual = false;
        }
        if (!mutual) continue;
      }
      expected.push_back({i, bj, best});
    }
    const std::vector<Match> got = match_descriptors(da, db, o);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].i, expected[k].i);
      EXPECT_EQ(got[k].j, expected[k].j);
      EXPECT_EQ(got[k].distance, expected[k].distance);
    }
    EXPECT_GE(got.size(), 100u);
    // OpenCV's BFMatcher finds the same pairs (random descriptors leave no ties among the best).
    const std::vector<Match> cv = match_descriptors_opencv(da, db, o);
    ASSERT_EQ(cv.size(), got.size());
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_TRUE(has_match(cv, got[k].i, got[k].j));
  }
}

TEST(Matcher, CrossCheckRejectsAPlantedWrongMatch) {
  std::mt19937 rng(3);
  const Bytes x = random_descriptor(rng), other = random_descriptor(rng);
  // a0 is x with 5 bits flipped; a1 (the planted wrong one) is x with 30 other bits flipped.
  // b0 = x: both a0 and a1 have b0 as their nearest neighbour, but b0's nearest is a0, so
  // a1 → b0 is not mutual.
  const Descriptors a = make({flip(x, 5, 0), flip(x, 30, 200)});
  const Descriptors b = make({x, other});
  const std::vector<Match> plain = match_descriptors(a, b, options(false, 1.0));
  EXPECT_TRUE(has_match(plain, 1, 0)) << "without the check the wrong match is accepted";
  const std::vector<Match> checked = match_descriptors(a, b, options(true, 1.0));
  EXPECT_TRUE(has_match(checked, 0, 0));
  EXPECT_FALSE(has_match(checked, 1, 0));
  EXPECT_EQ(checked.size(), 1u);
}

TEST(Matcher, RatioTestRejectsAnAmbiguousMatch) {
  std::mt19937 rng(4);
  const Bytes x = random_descriptor(rng), y = random_descriptor(rng);
  // a0's two nearest in b are 20 and 22 bits away: ambiguous (repeated texture). a1 is clear.
  const Descriptors a = make({x, y});
  const Descriptors b = make({flip(x, 20, 0), flip(x, 22, 300), flip(y, 10, 0)});
  const std::vector<Match> cross = match_descriptors(a, b, options(true, 1.0));
  EXPECT_TRUE(has_match(cross, 0, 0)) << "mutual nearest neighbours, so cross-check alone keeps it";
  const std::vector<Match> ratio = match_descriptors(a, b, options(false, 0.8));
  EXPECT_FALSE(has_match(ratio, 0, 0));
  EXPECT_TRUE(has_match(ratio, 1, 2));
  EXPECT_EQ(ratio.size(), 1u);
}

TEST(Matcher, MaxDistanceCapsMatches) {
  std::mt19937 rng(5);
  const Bytes x = random_descriptor(rng), y = random_descriptor(rng);
  const Descriptors a = make({x, y}), b = make({flip(x, 40), flip(y, 100)});
  const std::vector<Match> m = match_descriptors(a, b, options(true, 1.0, 60));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].i, 0);
  EXPECT_EQ(m[0].distance, 40);
}

TEST(Matcher, EmptyInputGivesNoMatches) {
  std::mt19937 rng(6);
  const Descriptors a = make({random_descriptor(rng)});
  EXPECT_TRUE(match_descriptors(a, Descriptors(64), MatcherOptions()).empty());
  EXPECT_TRUE(match_descriptors(Descriptors(), a, MatcherOptions()).empty());
  // A single candidate has no second best: the ratio test cannot reject it.
  EXPECT_EQ(match_descriptors(a, a, options(true, 0.5)).size(), 1u);
}

TEST(Matcher, MismatchedDescriptorSizesAreAClearError) {
  std::mt19937 rng(7);
  const Descriptors brisk = make({random_descriptor(rng, 64)}, 64);
  const Descriptors orb = make({random_descriptor(rng, 32)}, 32);
  try {
    match_descriptors(brisk, orb, MatcherOptions());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("64"), std::string::npos) << what;
    EXPECT_NE(what.find("32"), std::string::npos) << what;
  }
  EXPECT_THROW(match_descriptors_opencv(brisk, orb, MatcherOptions()), std::invalid_argument);
}

TEST(Matcher, BadOptionsAreUsageErrors) {
  const Descriptors a(64);
  EXPECT_THROW(match_descriptors(a, a, options(true, 0.0)), UsageError);
  EXPECT_THROW(match_descriptors(a, a, options(true, 1.5)), UsageError);
  EXPECT_THROW(match_descriptors(a, a, options(true, 1.0, -1)), UsageError);
}

}  // namespace
}  // namespace df
