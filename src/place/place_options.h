#pragma once
// Every tunable of place recognition (DESIGN.md section 3): the vocabulary tree (k-majority
// clustering of BRISK bits), the vocabulary-free hash words, the keyframe database and the
// ground truth used to measure it. Defaults and their measurements: docs/place.md.
#include <string>

#include "core/options.h"

namespace df {

/// Training of the vocabulary tree (hierarchical k-majority over binary descriptors).
struct VocabularyTreeOptions {
  /// Children per node.
  int branching = 10;
  /// Levels below the root; the leaves are the words. 3 (10^3 words): trained on the ~110,000
  /// descriptors of the shipped training scenes it recalled more on generated room loops than depth
  /// 4 (10^4 words, ~11 descriptors a word) and queried as fast (docs/place.md).
  int depth = 3;
  /// Most k-majority iterations per node (it also stops when no assignment changes).
  int iterations = 10;
  /// Seed of the k-means++ style seeding; the same seed and descriptors give the same tree.
  int seed = 1;

  void visit(OptionsVisitor& v) {
    v.field("branching", branching, "children per vocabulary tree node, >= 2");
    v.field("depth", depth, "levels of the vocabulary tree below the root, >= 1");
    v.field("iterations", iterations, "most k-majority iterations per node, >= 1");
    v.field("seed", seed, "seed of the cluster seeding");
  }
};

/// The vocabulary-free words: each of `tables` hash functions reads `bits` fixed, randomly chosen
/// bits of the descriptor; a feature gives one word per table (tables × 2^bits words in all).
struct HashVocabularyOptions {
  /// Bits read per table. Two descriptors of the same corner (40–70 of 512 bits apart) share a
  /// table's word with probability ~(1 − d/512)^bits: 0.1–0.3 at 14 bits, so long words need
  /// several tables; but each table adds an inverted list per feature to every query. 14 bits × 2
  /// tables queried as fast as the shipped tree at 2,400 keyframes and recalled as much on the
  /// generated room loops; 10 × 4 and 12 × 4 were 2–3× slower (docs/place.md).
  int bits = 14;
  /// Hash tables: words per feature.
  int tables = 2;
  /// Seed of the bit selection.
  int seed = 1;

  void visit(OptionsVisitor& v) {
    v.field("bits", bits, "descriptor bits per hash word, 1..20");
    v.field("tables", tables, "hash tables (words per feature), >= 1");
    v.field("seed", seed, "seed of the bit selection");
  }
};

/// The keyframe database (inverted and direct index).
struct PlaceDatabaseOptions {
  /// Level of the vocabulary tree (0 = root, depth = words) whose nodes the direct index groups
  /// features by; matching then compares only features under the same node. For hash words: the
  /// number of leading bits of the first table's word (0 = one group).
  int direct_index_level = 2;
  /// Candidates whose score is below this are not returned (0: all with a common word).
  double min_score = 0.0;

  void visit(OptionsVisitor& v) {
    v.field("direct_index_level", direct_index_level, "tree level (hash: bits) the direct index groups features by");
    v.field("min_score", min_score, "candidates scoring lower are not returned, in [0, 1]");
  }
};

/// When two frames see the same place (ground truth for measuring recall and precision).
struct SamePlaceOptions {
  /// [m] Camera centres further apart than this are never the same place.
  double max_distance = 1.0;
  /// Fraction of the depth-valid pixels of each frame that are seen by the other (projected inside
  /// it, in front, and not occluded: within `depth_tolerance` of its depth); the smaller of the two
  /// fractions must reach this for the same place.
  double min_overlap = 0.5;
  /// Relative depth difference up to which a projected point counts as visible in the other frame.
  double depth_tolerance = 0.1;
  /// Pixels between the samples of the overlap test (at the network resolution).
  int sample_step = 8;

  void visit(OptionsVisitor& v) {
    v.field("max_distance", max_distance, "largest camera distance of the same place [m]");
    v.field("min_overlap", min_overlap, "smallest mutual view overlap of the same place, in (0, 1]");
    v.field("depth_tolerance", depth_tolerance, "relative depth agreement of a visible point");
    v.field("sample_step", sample_step, "pixels between overlap samples, >= 1");
  }
};

/// The `place` section of the configuration.
struct PlaceOptions {
  /// Vocabulary file; empty: the shipped models/vocabulary.bin.
  std::string vocabulary = "";
  VocabularyTreeOptions tree;
  HashVocabularyOptions hash;
  PlaceDatabaseOptions database;
  SamePlaceOptions same_place;

  void visit(OptionsVisitor& v) {
    v.field("vocabulary", vocabulary, "vocabulary file (tree or hash); empty: the shipped models/vocabulary.bin");
    v.section("tree", tree, "vocabulary tree training");
    v.section("hash", hash, "vocabulary-free hash words");
    v.section("database", database, "keyframe database");
    v.section("same_place", same_place, "ground truth of the place recognition measurement");
  }
};

/// Throws UsageError naming the field when an option is out of range.
void validate(const VocabularyTreeOptions& o);
void validate(const HashVocabularyOptions& o);
void validate(const PlaceDatabaseOptions& o);
void validate(const SamePlaceOptions& o);

}  // namespace df
