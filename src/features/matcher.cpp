#include "features/matcher.h"

#include <climits>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>

#include "core/error.h"

namespace df {
namespace {

void check(const Descriptors& a, const Descriptors& b, const MatcherOptions& o) {
  if (!a.empty() && !b.empty() && a.bytes() != b.bytes())
    throw std::invalid_argument("match_descriptors: descriptor sizes differ (" + std::to_string(a.bytes()) + " and " +
                                std::to_string(b.bytes()) + " bytes)");
  if (!(o.ratio > 0 && o.ratio <= 1)) throw UsageError("features.matching.ratio must be in (0, 1]");
  if (o.max_distance < 0) throw UsageError("features.matching.max_distance must be >= 0");
}

struct RowBest {
  int d1 = INT_MAX, d2 = INT_MAX, j = -1;
};

// Why our own loop rather than cv::BFMatcher (kept below as match_descriptors_opencv, the reference):
// bench_features measured 0.26 ms against 1.7 ms of CPU for 300 × 300 BRISK descriptors. One pass
// over all (i, j) keeps each row's best and second best and (for cross-check) each column's best,
// where BFMatcher needs a knnMatch and a reverse match; and `Words` > 0 fixes the descriptor
// length at compile time (BRISK: 8 words), so that the popcount loop unrolls fully.
template <int Words, bool kColumns>
void scan(const Descriptors& a, const Descriptors& b, std::vector<RowBest>& rows, std::vector<int>& col_d,
          std::vector<int>& col_i) {
  const int na = a.size(), nb = b.size();
  const int words = Words > 0 ? Words : a.words_per_row();
  for (int i = 0; i < na; ++i) {
    const std::uint64_t* ai = a.words(i);
    RowBest r;
    for (int j = 0; j < nb; ++j) {
      const std::uint64_t* bj = b.words(j);
      int d = 0;
      for (int k = 0; k < words; ++k) d += __builtin_popcountll(ai[k] ^ bj[k]);
      if (d < r.d2) {
        if (d < r.d1) {
          r.d2 = r.d1;
          r.d1 = d;
          r.j = j;
        } else {
          r.d2 = d;
        }
      }
      if constexpr (kColumns) {
        if (d < col_d[static_cast<std::size_t>(j)]) {
          col_d[static_cast<std::size_t>(j)] = d;
          col_i[static_cast<std::size_t>(j)] = i;
        }
      }
    }
    rows[static_cast<std::size_t>(i)] = r;
  }
}

bool passes(const RowBest& r, int i, const std::vector<int>& col_i, const MatcherOptions& o) {
  if (r.j < 0 || r.d1 > o.max_distance) return false;
  // Ratio on distances; with one candidate there is no second best to compare with.
  if (o.ratio < 1 && r.d2 != INT_MAX && !(r.d1 < o.ratio * r.d2)) return false;
  return !o.cross_check || col_i[static_cast<std::size_t>(r.j)] == i;
}

}  // namespace

std::vector<Match> match_descriptors(const Descriptors& a, const Descriptors& b, const MatcherOptions& o) {
  check(a, b, o);
  std::vector<Match> out;
  if (a.empty() || b.empty()) return out;
  std::vector<RowBest> rows(static_cast<std::size_t>(a.size()));
  std::vector<int> col_d, col_i;
  if (o.cross_check) {
    col_d.assign(static_cast<std::size_t>(b.size()), INT_MAX);
    col_i.assign(static_cast<std::size_t>(b.size()), -1);
  }
  const bool brisk = a.words_per_row() == 8;
  if (o.cross_check)
    brisk ? scan<8, true>(a, b, rows, col_d, col_i) : scan<0, true>(a, b, rows, col_d, col_i);
  else
    brisk ? scan<8, false>(a, b, rows, col_d, col_i) : scan<0, false>(a, b, rows, col_d, col_i);
  for (int i = 0; i < a.size(); ++i) {
    const RowBest& r = rows[static_cast<std::size_t>(i)];
    if (passes(r, i, col_i, o)) out.push_back({i, r.j, r.d1});
  }
  return out;
}

std::vector<Match> match_descriptors_opencv(const Descriptors& a, const Descriptors& b, const MatcherOptions& o) {
  check(a, b, o);
  std::vector<Match> out;
  if (a.empty() || b.empty()) return out;
  // Zero-copy views: rows are words_per_row() × 8 bytes apart, the first bytes() of them used.
  const cv::Mat ma(a.size(), a.bytes(), CV_8U, const_cast<std::uint8_t*>(a.row(0)), std::size_t(a.words_per_row()) * 8);
  const cv::Mat mb(b.size(), b.bytes(), CV_8U, const_cast<std::uint8_t*>(b.row(0)), std::size_t(b.words_per_row()) * 8);
  cv::BFMatcher bf(cv::NORM_HAMMING, false);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(ma, mb, knn, 2);
  std::vector<int> col_i;
  if (o.cross_check) {
    std::vector<cv::DMatch> back;
    bf.match(mb, ma, back);
    col_i.assign(static_cast<std::size_t>(b.size()), -1);
    for (const cv::DMatch& m : back) col_i[static_cast<std::size_t>(m.queryIdx)] = m.trainIdx;
  }
  for (const auto& k : knn) {
    if (k.empty()) continue;
    RowBest r;
    r.j = k[0].trainIdx;
    r.d1 = static_cast<int>(k[0].distance);
    if (k.size() > 1) r.d2 = static_cast<int>(k[1].distance);
    if (passes(r, k[0].queryIdx, col_i, o)) out.push_back({k[0].queryIdx, r.j, r.d1});
  }
  return out;
}

}  // namespace df
