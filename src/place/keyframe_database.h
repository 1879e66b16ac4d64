#pragma once
// The place-recognition database of keyframes: each keyframe's bag of words (tf-idf, from a
// vocabulary tree or hash words), an inverted index (word → keyframes that contain it, with the
// word's weight) that makes a query cost the length of the lists of the query's words rather than
// the number of keyframes, and a direct index per keyframe (features grouped by vocabulary node)
// that makes matching a candidate's features cheap. Scores are the normalised L1 similarity
// (bow_vector.h): 1 for identical bags of words, 0 for no common word.
//
// add() and query() are not to be called concurrently with add(); concurrent queries are fine.
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "features/keypoints.h"
#include "features/matcher.h"
#include "place/place_options.h"
#include "place/vocabulary.h"

namespace df {

struct PlaceCandidate {
  int keyframe_id = 0;
  double score = 0;  ///< normalised L1 similarity, in [0, 1]
};

class KeyframeDatabase {
 public:
  /// Which keyframe ids a query must not return (e.g. the query's temporal neighbours).
  using Exclude = std::function<bool(int keyframe_id)>;

  /// UsageError for options out of range; std::invalid_argument for a null vocabulary.
  explicit KeyframeDatabase(std::shared_ptr<const Vocabulary> vocabulary,
                            const PlaceDatabaseOptions& options = PlaceDatabaseOptions());

  /// Adds keyframe `keyframe_id` (any int, unique: std::invalid_argument if present) with its
  /// features; a keyframe without features is stored but never returned.
  void add(int keyframe_id, const FrameFeatures& features);
  void add(int keyframe_id, const Descriptors& descriptors);

  /// The keyframes that best match an image's features, best first (ties: smaller id), at most
  /// `max_results`, none excluded by `exclude` nor scoring below options().min_score nor without a
  /// common word.
  std::vector<PlaceCandidate> query(const FrameFeatures& features, int max_results, const Exclude& exclude = {}) const;
  std::vector<PlaceCandidate> query(const Descriptors& descriptors, int max_results, const Exclude& exclude = {}) const;
  /// The same for an image already in words (transform()).
  std::vector<PlaceCandidate> query(const ImageWords& words, int max_results, const Exclude& exclude = {}) const;

  /// Excludes ids within `min_gap` of `query_id` (|id − query_id| < min_gap) and, with
  /// `only_earlier`, every id after it: for loop closure among past keyframes.
  static Exclude exclude_near(int query_id, int min_gap, bool only_earlier = true);

  /// Bag of words and direct index of descriptors, with this database's vocabulary and options.
  ImageWords transform(const Descriptors& descriptors) const;

  /// Mutual nearest-neighbour matches within `max_distance` bits between the query's descriptors
  /// (with their words) and keyframe `keyframe_id`'s, compared only within direct-index nodes.
  /// Match::i is the query's row, Match::j the keyframe's. std::out_of_range for an unknown id.
  std::vector<Match> match(const Descriptors& query, const ImageWords& query_words, int keyframe_id,
                           int max_distance) const;

  int size() const { return static_cast<int>(entries_.size()); }
  bool contains(int keyframe_id) const { return slot_.count(keyframe_id) > 0; }
  /// The stored words of a keyframe; std::out_of_range for an unknown id.
  const ImageWords& words(int keyframe_id) const;
  const Descriptors& descriptors(int keyframe_id) const;
  const Vocabulary& vocabulary() const { return *vocabulary_; }
  const PlaceDatabaseOptions& options() const { return options_; }

 private:
  struct Entry {
    int id = 0;
    ImageWords words;
    Descriptors descriptors;
  };
  struct Posting {
    int entry = 0;
    float weight = 0;
  };
  const Entry& entry(int keyframe_id) const;

  std::shared_ptr<const Vocabulary> vocabulary_;
  PlaceDatabaseOptions options_;
  std::vector<Entry> entries_;
  std::unordered_map<int, int> slot_;          ///< keyframe id → entries_ index
  std::vector<std::vector<Posting>> inverted_;  ///< word → keyframes containing it
};

}  // namespace df
