#include "place/place_options.h"

#include <string>

#include "core/error.h"

namespace df {
namespace {
void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw UsageError(std::string("place.") + field + ": " + what);
}
}  // namespace

void validate(const VocabularyTreeOptions& o) {
  require(o.branching >= 2 && o.branching <= 256, "tree.branching", "must be in 2..256, got " + std::to_string(o.branching));
  require(o.depth >= 1 && o.depth <= 8, "tree.depth", "must be in 1..8, got " + std::to_string(o.depth));
  require(o.iterations >= 1, "tree.iterations", "must be >= 1, got " + std::to_string(o.iterations));
}

void validate(const HashVocabularyOptions& o) {
  require(o.bits >= 1 && o.bits <= 20, "hash.bits", "must be in 1..20, got " + std::to_string(o.bits));
  require(o.tables >= 1 && o.tables <= 64, "hash.tables", "must be in 1..64, got " + std::to_string(o.tables));
}

void validate(const PlaceDatabaseOptions& o) {
  require(o.direct_index_level >= 0, "database.direct_index_level",
          "must be >= 0, got " + std::to_string(o.direct_index_level));
  require(o.min_score >= 0 && o.min_score <= 1, "database.min_score", "must be in [0, 1]");
}

void validate(const SamePlaceOptions& o) {
  require(o.max_distance > 0, "same_place.max_distance", "must be positive");
  require(o.min_overlap > 0 && o.min_overlap <= 1, "same_place.min_overlap", "must be in (0, 1]");
  require(o.depth_tolerance > 0, "same_place.depth_tolerance", "must be positive");
  require(o.sample_step >= 1, "same_place.sample_step", "must be >= 1");
}

}  // namespace df
