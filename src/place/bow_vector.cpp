#include "place/bow_vector.h"

#include <algorithm>
#include <cassert>

namespace df {

BowVector make_bow_vector(const std::vector<int>& words, const std::vector<double>& idf) {
  BowVector v;
  if (words.empty()) return v;
  std::vector<int> sorted = words;
  std::sort(sorted.begin(), sorted.end());
  const double tf_unit = 1.0 / static_cast<double>(sorted.size());
  for (std::size_t k = 0; k < sorted.size();) {
    std::size_t e = k;
    while (e < sorted.size() && sorted[e] == sorted[k]) ++e;
    assert(sorted[k] >= 0 && static_cast<std::size_t>(sorted[k]) < idf.size());
    const double w = tf_unit * static_cast<double>(e - k) * idf[static_cast<std::size_t>(sorted[k])];
    if (w > 0) v.push_back({sorted[k], w});
    k = e;
  }
  normalise_l1(v);
  return v;
}

void normalise_l1(BowVector& v) {
  double sum = 0;
  for (const BowEntry& e : v) sum += e.weight;
  if (sum <= 0) return;
  for (BowEntry& e : v) e.weight /= sum;
}

double l1_score(const BowVector& a, const BowVector& b) {
  double s = 0;
  auto ia = a.begin(), ib = b.begin();
  while (ia != a.end() && ib != b.end()) {
    if (ia->word < ib->word) {
      ++ia;
    } else if (ib->word < ia->word) {
      ++ib;
    } else {
      s += std::min(ia->weight, ib->weight);
      ++ia;
      ++ib;
    }
  }
  return s;
}

}  // namespace df
