#pragma once
// What turns an image's binary descriptors into visual words: a trained vocabulary tree
// (vocabulary_tree.h) or vocabulary-free hash words (hash_vocabulary.h). The keyframe database
// works with either. Vocabulary files (vocabulary_file.h) say which kind they hold.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "features/descriptors.h"
#include "place/bow_vector.h"
#include "place/direct_index.h"
#include "place/vocabulary_file.h"

namespace df {

/// An image in words: its tf-idf bag of words and its direct index.
struct ImageWords {
  BowVector bow;
  DirectIndex direct;
};

class Vocabulary {
 public:
  virtual ~Vocabulary() = default;

  virtual VocabularyKind kind() const = 0;
  /// Number of words; word ids are in [0, size()).
  virtual int size() const = 0;
  /// Bytes per descriptor it quantises (BRISK: 64).
  virtual int descriptor_bytes() const = 0;
  /// idf weight of each word (size() of them): log(N / n_w) over the N training images, n_w of
  /// which contain word w; 1 for every word of an untrained hash vocabulary.
  virtual const std::vector<double>& idf() const = 0;
  /// The words of every descriptor row, appended to `words` (one per row for a tree, one per table
  /// for hash words), and each row's direct-index node at `direct_level` in `nodes` (one per row).
  virtual void quantise(const Descriptors& d, int direct_level, std::vector<int>& words,
                        std::vector<int>& nodes) const = 0;
  /// The file's bytes (vocabulary_file.h container).
  virtual std::string to_file_bytes() const = 0;
  /// One line for people: kind, shape, word count.
  virtual std::string description() const = 0;

  /// Bag of words and direct index of an image. Throws std::invalid_argument when the descriptor
  /// size differs from descriptor_bytes().
  ImageWords transform(const Descriptors& d, int direct_level) const;
};

/// Writes `v` atomically (io/atomic_file.h); an existing file only with Overwrite::kYes.
void save_vocabulary(const Vocabulary& v, const std::filesystem::path& path, bool overwrite);

/// Reads a vocabulary file of either kind. InputError naming the file for anything wrong with it.
std::unique_ptr<Vocabulary> load_vocabulary(const std::filesystem::path& path);
std::unique_ptr<Vocabulary> vocabulary_from_bytes(std::string_view bytes, const std::string& file);

/// The shipped vocabulary, models/vocabulary.bin in the source tree.
std::string default_vocabulary_path();

}  // namespace df
