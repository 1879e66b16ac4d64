#include "place/kmajority.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace df {
namespace {

/// Uniform in [0, 1) from the engine's raw output (the same on every standard library).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

int nearest(const Descriptors& centres, const std::uint64_t* d, int words, int* distance) {
  int best = 0, best_d = INT_MAX;
  for (int c = 0; c < centres.size(); ++c) {
    const int dc = hamming_distance(centres.words(c), d, words);
    if (dc < best_d) best_d = dc, best = c;
  }
  if (distance) *distance = best_d;
  return best;
}

}  // namespace

void majority_descriptor(const Descriptors& data, const std::vector<int>& rows, std::uint64_t* out) {
  const int words = data.words_per_row();
  std::vector<int> counts(static_cast<std::size_t>(64 * words), 0);
  for (int r : rows) {
    const std::uint64_t* d = data.words(r);
    for (int w = 0; w < words; ++w) {
      const std::uint64_t x = d[w];
      int* c = counts.data() + 64 * w;
      for (int b = 0; b < 64; ++b) c[b] += static_cast<int>((x >> b) & 1u);
    }
  }
  const std::size_t n = rows.size();
  for (int w = 0; w < words; ++w) {
    std::uint64_t x = 0;
    for (int b = 0; b < 64; ++b)
      if (2 * static_cast<std::size_t>(counts[static_cast<std::size_t>(64 * w + b)]) > n) x |= std::uint64_t{1} << b;
    out[w] = x;
  }
}

KMajorityResult kmajority(const Descriptors& data, const std::vector<int>& rows, int k, int max_iterations,
                          std::mt19937_64& rng) {
  if (k < 1) throw std::invalid_argument("kmajority: k must be >= 1");
  const int words = data.words_per_row();
  const int n = static_cast<int>(rows.size());
  KMajorityResult r;
  r.centres = Descriptors(data.bytes() > 0 ? data.bytes() : 1);
  r.assignment.assign(rows.size(), 0);
  if (n == 0) return r;
  if (n <= k) {
    for (int i = 0; i < n; ++i) {
      r.centres.push_back(data.row(rows[static_cast<std::size_t>(i)]));
      r.assignment[static_cast<std::size_t>(i)] = i;
    }
    return r;
  }
  // k-means++ seeding on squared Hamming distances.
  std::vector<double> d2(rows.size(), 0);
  r.centres.push_back(data.row(rows[static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(n))]));
  for (int i = 0; i < n; ++i) {
    const double d = hamming_distance(r.centres.words(0), data.words(rows[static_cast<std::size_t>(i)]), words);
    d2[static_cast<std::size_t>(i)] = d * d;
  }
  while (r.centres.size() < k) {
    double total = 0;
    for (double v : d2) total += v;
    if (total <= 0) break;  // every row equals a centre already
    const double target = uniform01(rng) * total;
    double acc = 0;
    int pick = n - 1;
    for (int i = 0; i < n; ++i) {
      acc += d2[static_cast<std::size_t>(i)];
      if (acc > target && d2[static_cast<std::size_t>(i)] > 0) {
        pick = i;
        break;
      }
    }
    while (d2[static_cast<std::size_t>(pick)] <= 0) --pick;  // rounding at the end of the sum
    r.centres.push_back(data.row(rows[static_cast<std::size_t>(pick)]));
    const std::uint64_t* c = r.centres.words(r.centres.size() - 1);
    for (int i = 0; i < n; ++i) {
      const double d = hamming_distance(c, data.words(rows[static_cast<std::size_t>(i)]), words);
      d2[static_cast<std::size_t>(i)] = std::min(d2[static_cast<std::size_t>(i)], d * d);
    }
  }
  const int kc = r.centres.size();
  std::vector<std::vector<int>> members(static_cast<std::size_t>(kc));
  // Each round: centres from the last assignment (the seeds in the first), then a new assignment;
  // so the returned assignment is always the nearest-centre one for the returned centres.
  for (int it = 0; it < max_iterations; ++it) {
    if (it > 0)
      for (int c = 0; c < kc; ++c)
        if (!members[static_cast<std::size_t>(c)].empty())
          majority_descriptor(data, members[static_cast<std::size_t>(c)], r.centres.words(c));
    bool changed = it == 0;
    for (auto& m : members) m.clear();
    for (int i = 0; i < n; ++i) {
      const int row = rows[static_cast<std::size_t>(i)];
      const int c = nearest(r.centres, data.words(row), words, nullptr);
      if (c != r.assignment[static_cast<std::size_t>(i)]) changed = true;
      r.assignment[static_cast<std::size_t>(i)] = c;
      members[static_cast<std::size_t>(c)].push_back(row);
    }
    r.iterations = it + 1;
    if (!changed) break;
  }
  return r;
}

}  // namespace df
