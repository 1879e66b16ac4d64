#include "place/keyframe_database.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace df {

KeyframeDatabase::KeyframeDatabase(std::shared_ptr<const Vocabulary> vocabulary, const PlaceDatabaseOptions& options)
    : vocabulary_(std::move(vocabulary)), options_(options) {
  if (!vocabulary_) throw std::invalid_argument("KeyframeDatabase: no vocabulary");
  validate(options_);
  inverted_.resize(static_cast<std::size_t>(vocabulary_->size()));
}

ImageWords KeyframeDatabase::transform(const Descriptors& d) const {
  return vocabulary_->transform(d, options_.direct_index_level);
}

void KeyframeDatabase::add(int keyframe_id, const FrameFeatures& f) { add(keyframe_id, f.descriptors); }

void KeyframeDatabase::add(int keyframe_id, const Descriptors& d) {
  if (contains(keyframe_id))
    throw std::invalid_argument("KeyframeDatabase::add: keyframe " + std::to_string(keyframe_id) + " is already in");
  Entry e{keyframe_id, transform(d), d};
  const int slot = size();
  for (const BowEntry& b : e.words.bow)
    inverted_[static_cast<std::size_t>(b.word)].push_back({slot, static_cast<float>(b.weight)});
  entries_.push_back(std::move(e));
  slot_[keyframe_id] = slot;
}

std::vector<PlaceCandidate> KeyframeDatabase::query(const FrameFeatures& f, int max_results,
                                                    const Exclude& exclude) const {
  return query(f.descriptors, max_results, exclude);
}

std::vector<PlaceCandidate> KeyframeDatabase::query(const Descriptors& d, int max_results,
                                                    const Exclude& exclude) const {
  return query(transform(d), max_results, exclude);
}

std::vector<PlaceCandidate> KeyframeDatabase::query(const ImageWords& words, int max_results,
                                                    const Exclude& exclude) const {
  std::vector<PlaceCandidate> out;
  if (max_results <= 0 || entries_.empty()) return out;
  // L1 score = Σ over common words of min(query weight, keyframe weight), accumulated along the
  // inverted lists of the query's words.
  std::vector<double> score(entries_.size(), 0.0);
  std::vector<int> touched;
  std::vector<char> seen(entries_.size(), 0);
  for (const BowEntry& b : words.bow) {
    for (const Posting& p : inverted_[static_cast<std::size_t>(b.word)]) {
      double& s = score[static_cast<std::size_t>(p.entry)];
      if (!seen[static_cast<std::size_t>(p.entry)]) seen[static_cast<std::size_t>(p.entry)] = 1, touched.push_back(p.entry);
      s += std::min(b.weight, static_cast<double>(p.weight));
    }
  }
  for (int slot : touched) {
    const Entry& e = entries_[static_cast<std::size_t>(slot)];
    const double s = score[static_cast<std::size_t>(slot)];
    if (s <= 0 || s < options_.min_score || (exclude && exclude(e.id))) continue;
    out.push_back({e.id, std::min(1.0, s)});
  }
  const auto better = [](const PlaceCandidate& a, const PlaceCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.keyframe_id < b.keyframe_id;
  };
  if (static_cast<int>(out.size()) > max_results) {
    std::partial_sort(out.begin(), out.begin() + max_results, out.end(), better);
    out.resize(static_cast<std::size_t>(max_results));
  } else {
    std::sort(out.begin(), out.end(), better);
  }
  return out;
}

KeyframeDatabase::Exclude KeyframeDatabase::exclude_near(int query_id, int min_gap, bool only_earlier) {
  return [=](int id) {
    if (only_earlier && id > query_id) return true;
    const long gap = static_cast<long>(id) - query_id;
    return (gap < 0 ? -gap : gap) < min_gap;
  };
}

const KeyframeDatabase::Entry& KeyframeDatabase::entry(int keyframe_id) const {
  const auto it = slot_.find(keyframe_id);
  if (it == slot_.end()) throw std::out_of_range("KeyframeDatabase: no keyframe " + std::to_string(keyframe_id));
  return entries_[static_cast<std::size_t>(it->second)];
}

const ImageWords& KeyframeDatabase::words(int keyframe_id) const { return entry(keyframe_id).words; }
const Descriptors& KeyframeDatabase::descriptors(int keyframe_id) const { return entry(keyframe_id).descriptors; }

std::vector<Match> KeyframeDatabase::match(const Descriptors& query, const ImageWords& query_words, int keyframe_id,
                                           int max_distance) const {
  const Entry& e = entry(keyframe_id);
  return match_by_direct_index(query, query_words.direct, e.descriptors, e.words.direct, max_distance);
}

}  // namespace df
