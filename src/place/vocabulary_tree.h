#pragma once
// A vocabulary tree over binary descriptors (Nistér & Stewénius, CVPR 2006, for binary words as in
// DBoW2, Gálvez-López & Tardós, T-RO 2012): each node splits its training descriptors into at most
// `branching` clusters by k-majority, down to `depth` levels; the leaves are the words. A
// descriptor's word is found by descending to the nearest child (Hamming distance) at each level:
// depth × branching distances. idf weights come from the training images.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "place/place_options.h"
#include "place/vocabulary.h"

namespace df {

class VocabularyTree : public Vocabulary {
 public:
  /// Called when training starts on tree level `level` (1..depth).
  using Progress = std::function<void(int level, int depth)>;

  /// Trains on the descriptors of a set of images (one array per image; all of one size; empty
  /// images are skipped). Deterministic for the same images and options. Throws UsageError for
  /// options out of range, std::invalid_argument for no descriptors or mixed sizes.
  static VocabularyTree train(const std::vector<Descriptors>& images, const VocabularyTreeOptions& options,
                              const Progress& progress = {});
  /// Reads the bytes of a tree vocabulary file; InputError naming `file` for anything wrong.
  static VocabularyTree from_file_bytes(std::string_view bytes, const std::string& file);
  static VocabularyTree load(const std::filesystem::path& path);

  VocabularyKind kind() const override { return VocabularyKind::kTree; }
  int size() const override { return static_cast<int>(idf_.size()); }
  int descriptor_bytes() const override { return centres_.bytes(); }
  const std::vector<double>& idf() const override { return idf_; }
  /// One word per row; `direct_level` 0 is the root, depth() the leaves (a leaf above that level
  /// stands for itself). Node ids are in [0, node_count()).
  void quantise(const Descriptors& d, int direct_level, std::vector<int>& words,
                std::vector<int>& nodes) const override;
  std::string to_file_bytes() const override;
  std::string description() const override;

  int branching() const { return branching_; }
  int depth() const { return depth_; }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  int training_images() const { return training_images_; }
  /// The word of one descriptor (descriptor_bytes() bytes as 64-bit words), and its node at
  /// `direct_level` in `node` when not null.
  int word(const std::uint64_t* descriptor, int direct_level = 0, int* node = nullptr) const;

 private:
  struct Node {
    int first_child = 0;  ///< id of the first child; children are contiguous; 0 for a leaf
    int children = 0;
    int word = -1;  ///< leaves only
    int level = 0;  ///< 0 for the root
  };
  VocabularyTree() = default;
  void number_words();

  int branching_ = 0, depth_ = 0, training_images_ = 0;
  std::vector<Node> nodes_;
  Descriptors centres_;  ///< one row per node (the root's is unused, zero)
  std::vector<double> idf_;
};

}  // namespace df
