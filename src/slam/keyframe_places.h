#pragma once
// The system's place-recognition index of keyframes: a KeyframeDatabase (src/place) behind a
// reader–writer lock, so that the mapping side adds keyframes (and queries for global loops) while
// the tracking side queries for relocalisation. Keyframes are identified by their map id.
#include <memory>
#include <shared_mutex>
#include <vector>

#include "features/keypoints.h"
#include "place/keyframe_database.h"
#include "place/place_options.h"

namespace df {

class KeyframePlaces {
 public:
  /// Loads options.vocabulary (empty: the shipped models/vocabulary.bin); InputError naming the
  /// file when it cannot be read.
  explicit KeyframePlaces(const PlaceOptions& options);

  /// Adds keyframe `id` with its BRISK features (none: stored, never returned). Thread-safe.
  void add(int id, const FrameFeatures& features);
  /// The best `max_results` keyframes for `features`, best first, without those `exclude` names.
  /// Thread-safe (concurrent with add()).
  std::vector<PlaceCandidate> query(const FrameFeatures& features, int max_results,
                                    const KeyframeDatabase::Exclude& exclude = {}) const;
  int size() const;

 private:
  mutable std::shared_mutex mutex_;
  std::unique_ptr<KeyframeDatabase> database_;
};

}  // namespace df
