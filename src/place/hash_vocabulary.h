#pragma once
// Vocabulary-free visual words: each of `tables` hash functions reads `bits` fixed, randomly
// chosen bit positions of a binary descriptor and concatenates them; the word of a feature in table
// t is t·2^bits + those bits, so a feature gives `tables` words (as a hash-based bag of words does,
// with no clustering to train). Optionally, idf weights are counted on training images; untrained,
// every word weighs 1.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "place/place_options.h"
#include "place/vocabulary.h"

namespace df {

class HashVocabulary : public Vocabulary {
 public:
  /// Bit positions drawn from `options.seed` (deterministic); idf all 1. UsageError for options
  /// out of range.
  explicit HashVocabulary(const HashVocabularyOptions& options = HashVocabularyOptions(), int descriptor_bytes = 64);
  /// The same bits, with idf weights counted on `images` (one descriptor array per image).
  static HashVocabulary train(const std::vector<Descriptors>& images, const HashVocabularyOptions& options);
  /// Reads the bytes of a hash vocabulary file; InputError naming `file` for anything wrong.
  static HashVocabulary from_file_bytes(std::string_view bytes, const std::string& file);
  static HashVocabulary load(const std::filesystem::path& path);

  VocabularyKind kind() const override { return VocabularyKind::kHash; }
  int size() const override { return tables_ << bits_; }
  int descriptor_bytes() const override { return descriptor_bytes_; }
  const std::vector<double>& idf() const override { return idf_; }
  /// `tables` words per row; the direct-index node is the leading `direct_level` bits (at most
  /// `bits`) of the row's first-table hash.
  void quantise(const Descriptors& d, int direct_level, std::vector<int>& words,
                std::vector<int>& nodes) const override;
  std::string to_file_bytes() const override;
  std::string description() const override;

  int bits() const { return bits_; }
  int tables() const { return tables_; }
  int training_images() const { return training_images_; }
  /// Bit positions of table t (bits() of them, in [0, 8·descriptor_bytes())).
  const int* positions(int t) const { return positions_.data() + static_cast<std::size_t>(t) * static_cast<std::size_t>(bits_); }
  /// The hash of one descriptor in table t, in [0, 2^bits).
  int hash(const std::uint64_t* descriptor, int t) const;

 private:
  HashVocabulary(int bits, int tables, int descriptor_bytes);
  int bits_ = 0, tables_ = 0, descriptor_bytes_ = 0, training_images_ = 0;
  std::uint64_t seed_ = 0;
  std::vector<int> positions_;  ///< tables × bits
  std::vector<double> idf_;
};

}  // namespace df
