#pragma once
// A bag-of-words vector: the tf-idf weight of each word an image contains, sorted by word, and
// the normalised L1 similarity of two of them (Nistér & Stewénius, CVPR 2006; the score DBoW2
// uses, Gálvez-López & Tardós, T-RO 2012).
#include <utility>
#include <vector>

namespace df {

struct BowEntry {
  int word = 0;       ///< word id, in [0, vocabulary size)
  double weight = 0;  ///< tf-idf weight (>= 0); after normalise_l1 the weights sum to 1
};

/// Entries in strictly increasing order of word.
using BowVector = std::vector<BowEntry>;

/// tf-idf bag of words of the features whose words are `words` (one entry per feature; a feature
/// may give several words, e.g. one per hash table): tf = occurrences / words.size(), times
/// idf[word]; then L1-normalised. Words with zero idf are left out. Empty input: empty vector.
BowVector make_bow_vector(const std::vector<int>& words, const std::vector<double>& idf);

/// Scales the weights to sum to 1 (a vector of zero sum is left as it is).
void normalise_l1(BowVector& v);

/// Normalised L1 similarity 1 − ½‖a − b‖₁ of two L1-normalised vectors: 1 for identical vectors,
/// 0 for vectors without a common word, in between otherwise. For non-negative weights it equals
/// Σ_common min(a_w, b_w), which is how it is computed (one pass over both).
double l1_score(const BowVector& a, const BowVector& b);

}  // namespace df
