#pragma once
// Brute-force Hamming matching of binary descriptors, filtered by cross-check (mutual nearest
// neighbours) and/or Lowe's ratio test, and by a distance cap (MatcherOptions).
#include <vector>

#include "features/descriptors.h"
#include "features/feature_options.h"

namespace df {

struct Match {
  int i = 0;         ///< row in the first (query) descriptor array, frame i
  int j = 0;         ///< row in the second (train) descriptor array, frame j
  int distance = 0;  ///< [bits] Hamming distance
};

/// For every descriptor of `a`, its nearest neighbour in `b`, kept when it passes the options'
/// tests; in increasing order of `i`. Either array empty: no matches. Throws std::invalid_argument
/// when the descriptor sizes differ, UsageError for options out of range.
std::vector<Match> match_descriptors(const Descriptors& a, const Descriptors& b, const MatcherOptions& options);

/// The same through OpenCV's cv::BFMatcher (NORM_HAMMING: knnMatch for the ratio test, a reverse
/// match for the cross-check). Kept as the reference for tests and the benchmark.
std::vector<Match> match_descriptors_opencv(const Descriptors& a, const Descriptors& b, const MatcherOptions& options);

}  // namespace df
