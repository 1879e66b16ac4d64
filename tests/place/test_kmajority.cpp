// k-majority clustering: the bitwise majority of known bit patterns, and clusters of noisy copies
// of known descriptors recovered exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "place/kmajority.h"
#include "place_test_data.h"

namespace df {
namespace {

Descriptors rows_of(const std::vector<std::vector<std::uint8_t>>& rows) {
  Descriptors d(64);
  for (const auto& r : rows) d.push_back(r.data());
  return d;
}

std::vector<int> all_rows(const Descriptors& d) {
  std::vector<int> r(static_cast<std::size_t>(d.size()));
  for (int k = 0; k < d.size(); ++k) r[static_cast<std::size_t>(k)] = k;
  return r;
}

TEST(KMajority, MajorityOfKnownBitPatterns) {
  std::vector<std::uint8_t> a(64, 0), b(64, 0), c(64, 0);
  a[0] = 0b0111;  // bit 0 in all three, bit 1 in two, bit 2 in one (a), bit 3 in none
  b[0] = 0b0011;
  c[0] = 0b0001;
  a[0] |= 0b0100;
  a[63] = 0x80;  // the last bit in one of three: not set
  b[63] = 0x80;  // now in two of three: set
  const Descriptors d = rows_of({a, b, c});
  std::uint64_t out[8];
  majority_descriptor(d, {0, 1, 2}, out);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(out);
  EXPECT_EQ(bytes[0], 0b0011);
  EXPECT_EQ(bytes[63], 0x80);
  for (int k = 1; k < 63; ++k) EXPECT_EQ(bytes[k], 0) << k;
  // A tie (one of two) leaves the bit clear.
  majority_descriptor(d, {0, 2}, out);
  EXPECT_EQ(reinterpret_cast<const std::uint8_t*>(out)[0], 0b0001);
}

TEST(KMajority, RecoversThreeClustersOfNoisyCopies) {
  std::mt19937 rng(3);
  std::vector<std::vector<std::uint8_t>> centres, rows;
  std::vector<int> truth;
  for (int c = 0; c < 3; ++c) centres.push_back(test::random_descriptor(rng));
  for (int k = 0; k < 60; ++k) {
    rows.push_back(test::flipped(centres[static_cast<std::size_t>(k % 3)], 30, rng));  // 30 of 512 bits
    truth.push_back(k % 3);
  }
  const Descriptors d = rows_of(rows);
  std::mt19937_64 engine(1);
  const KMajorityResult r = kmajority(d, all_rows(d), 3, 20, engine);
  ASSERT_EQ(r.centres.size(), 3);
  // Same partition as the truth (up to relabelling) and centres equal to the true patterns: each
  // bit is flipped in ~6% of a cluster's copies, so the majority restores it.
  std::vector<int> label_of_truth(3, -1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    int& l = label_of_truth[static_cast<std::size_t>(truth[k])];
    if (l < 0) l = r.assignment[k];
    EXPECT_EQ(r.assignment[k], l) << "row " << k;
  }
  for (int c = 0; c < 3; ++c) {
    const int l = label_of_truth[static_cast<std::size_t>(c)];
    ASSERT_GE(l, 0);
    EXPECT_TRUE(std::equal(centres[static_cast<std::size_t>(c)].begin(), centres[static_cast<std::size_t>(c)].end(),
                           r.centres.row(l)))
        << "cluster " << c;
  }
  EXPECT_LE(r.iterations, 20);
}

TEST(KMajority, FewerRowsThanClustersGivesOneCentreEach) {
  std::mt19937 rng(4);
  const Descriptors d = rows_of({test::random_descriptor(rng), test::random_descriptor(rng)});
  std::mt19937_64 engine(1);
  const KMajorityResult r = kmajority(d, {0, 1}, 5, 10, engine);
  ASSERT_EQ(r.centres.size(), 2);
  EXPECT_EQ(r.assignment, (std::vector<int>{0, 1}));
  EXPECT_TRUE(std::equal(d.row(1), d.row(1) + 64, r.centres.row(1)));
}

TEST(KMajority, IdenticalRowsGiveOneCentre) {
  std::mt19937 rng(5);
  const auto a = test::random_descriptor(rng);
  const Descriptors d = rows_of({a, a, a, a, a});
  std::mt19937_64 engine(1);
  const KMajorityResult r = kmajority(d, all_rows(d), 3, 10, engine);
  EXPECT_EQ(r.centres.size(), 1);
  for (int x : r.assignment) EXPECT_EQ(x, 0);
}

TEST(KMajority, DeterministicForASeed) {
  std::mt19937 rng(6);
  std::vector<std::vector<std::uint8_t>> rows;
  for (int k = 0; k < 200; ++k) rows.push_back(test::random_descriptor(rng));
  const Descriptors d = rows_of(rows);
  std::mt19937_64 e1(9), e2(9), e3(10);
  const KMajorityResult a = kmajority(d, all_rows(d), 8, 10, e1), b = kmajority(d, all_rows(d), 8, 10, e2);
  const KMajorityResult c = kmajority(d, all_rows(d), 8, 10, e3);
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_NE(a.assignment, c.assignment) << "another seed, another clustering of random rows";
}

}  // namespace
}  // namespace df
