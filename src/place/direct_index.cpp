#include "place/direct_index.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace df {

DirectIndex make_direct_index(const std::vector<int>& nodes) {
  std::vector<std::pair<int, int>> order;  // (node, feature)
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (nodes[k] >= 0) order.emplace_back(nodes[k], static_cast<int>(k));
  std::sort(order.begin(), order.end());
  DirectIndex index;
  for (const auto& [node, feature] : order) {
    if (index.empty() || index.back().node != node) index.push_back({node, {}});
    index.back().features.push_back(feature);
  }
  return index;
}

std::vector<Match> match_by_direct_index(const Descriptors& a, const DirectIndex& ia, const Descriptors& b,
                                         const DirectIndex& ib, int max_distance) {
  if (a.words_per_row() != b.words_per_row() && !a.empty() && !b.empty())
    throw std::invalid_argument("match_by_direct_index: descriptor sizes differ");
  const int words = a.words_per_row();
  // Best partner and distance of each feature, over the features sharing a node with it.
  std::vector<int> best_ab(static_cast<std::size_t>(a.size()), -1), best_ba(static_cast<std::size_t>(b.size()), -1);
  std::vector<int> dist_ab(best_ab.size(), INT_MAX), dist_ba(best_ba.size(), INT_MAX);
  auto na = ia.begin(), nb = ib.begin();
  while (na != ia.end() && nb != ib.end()) {
    if (na->node < nb->node) {
      ++na;
    } else if (nb->node < na->node) {
      ++nb;
    } else {
      for (int i : na->features)
        for (int j : nb->features) {
          const int d = hamming_distance(a.words(i), b.words(j), words);
          if (d < dist_ab[static_cast<std::size_t>(i)]) dist_ab[static_cast<std::size_t>(i)] = d, best_ab[static_cast<std::size_t>(i)] = j;
          if (d < dist_ba[static_cast<std::size_t>(j)]) dist_ba[static_cast<std::size_t>(j)] = d, best_ba[static_cast<std::size_t>(j)] = i;
        }
      ++na;
      ++nb;
    }
  }
  std::vector<Match> matches;
  for (int i = 0; i < a.size(); ++i) {
    const int j = best_ab[static_cast<std::size_t>(i)];
    if (j >= 0 && best_ba[static_cast<std::size_t>(j)] == i && dist_ab[static_cast<std::size_t>(i)] <= max_distance)
      matches.push_back({i, j, dist_ab[static_cast<std::size_t>(i)]});
  }
  return matches;
}

}  // namespace df
