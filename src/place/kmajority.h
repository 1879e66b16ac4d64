#pragma once
// k-majority clustering of binary descriptors (Grana et al., 2013): k-means in Hamming space,
// where a cluster's centre is the bitwise majority of its members. Seeded as k-means++ (first
// centre uniform, each next one drawn with probability proportional to the squared Hamming
// distance to the nearest centre so far). Deterministic for a given random engine state.
#include <cstdint>
#include <random>
#include <vector>

#include "features/descriptors.h"

namespace df {

struct KMajorityResult {
  Descriptors centres;          ///< k rows (fewer when there are fewer distinct rows than k)
  std::vector<int> assignment;  ///< for each of the clustered rows, its centre (nearest; ties: lowest index)
  int iterations = 0;           ///< assignment rounds run
};

/// Bitwise majority of rows `rows` of `data` into `out` (data.words_per_row() words): a bit is set
/// when more than half of the rows have it set (a tie gives 0). No rows: all zero.
void majority_descriptor(const Descriptors& data, const std::vector<int>& rows, std::uint64_t* out);

/// Clusters rows `rows` of `data` into at most k clusters, iterating assignment and majority
/// update until no assignment changes or `max_iterations` rounds. When there are no more rows
/// than k, each row is its own centre. A cluster that becomes empty keeps its centre.
KMajorityResult kmajority(const Descriptors& data, const std::vector<int>& rows, int k, int max_iterations,
                          std::mt19937_64& rng);

}  // namespace df
