#include "slam/keyframe_places.h"

#include <mutex>

#include "place/vocabulary.h"

namespace df {

KeyframePlaces::KeyframePlaces(const PlaceOptions& options) {
  std::shared_ptr<const Vocabulary> v =
      load_vocabulary(options.vocabulary.empty() ? default_vocabulary_path() : options.vocabulary);
  database_ = std::make_unique<KeyframeDatabase>(std::move(v), options.database);
}

void KeyframePlaces::add(int id, const FrameFeatures& features) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  database_->add(id, features);
}

std::vector<PlaceCandidate> KeyframePlaces::query(const FrameFeatures& features, int max_results,
                                                  const KeyframeDatabase::Exclude& exclude) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return database_->query(features, max_results, exclude);
}

int KeyframePlaces::size() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return database_->size();
}

}  // namespace df
