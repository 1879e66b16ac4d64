#pragma once
// The direct index of one image: its features grouped by the vocabulary node they pass through at
// a chosen level (PlaceDatabaseOptions::direct_index_level), so that matching two images compares
// only features under the same node instead of all pairs (DBoW2's FeatureVector idea).
#include <vector>

#include "features/descriptors.h"
#include "features/matcher.h"

namespace df {

struct NodeFeatures {
  int node = 0;               ///< node id (vocabulary-specific)
  std::vector<int> features;  ///< rows of the image's descriptors, increasing
};

/// Entries in strictly increasing order of node.
using DirectIndex = std::vector<NodeFeatures>;

/// Groups features by node: nodes[k] is the node of feature k (a negative node: left out).
DirectIndex make_direct_index(const std::vector<int>& nodes);

/// Mutual nearest neighbours within `max_distance` bits, searched only among features that share a
/// node of the direct indices (`ia` of `a`, `ib` of `b`). Matches in increasing order of i.
std::vector<Match> match_by_direct_index(const Descriptors& a, const DirectIndex& ia, const Descriptors& b,
                                         const DirectIndex& ib, int max_distance);

}  // namespace df
