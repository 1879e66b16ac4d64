#include "place/vocabulary_tree.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>

#include "io/atomic_file.h"
#include "place/kmajority.h"

namespace df {
namespace {

/// log(N / n) per word from the words of each image (n = 0: as if 1).
std::vector<double> idf_from_counts(const std::vector<int>& images_with_word, int images) {
  std::vector<double> idf(images_with_word.size());
  for (std::size_t w = 0; w < idf.size(); ++w)
    idf[w] = static_cast<float>(std::log(static_cast<double>(images) / std::max(1, images_with_word[w])));  // as stored
  return idf;
}

}  // namespace

VocabularyTree VocabularyTree::train(const std::vector<Descriptors>& images, const VocabularyTreeOptions& o,
                                     const Progress& progress) {
  validate(o);
  int bytes = 0;
  std::size_t total = 0;
  for (const Descriptors& d : images) {
    if (d.empty()) continue;
    if (bytes != 0 && d.bytes() != bytes) throw std::invalid_argument("VocabularyTree::train: mixed descriptor sizes");
    bytes = d.bytes();
    total += static_cast<std::size_t>(d.size());
  }
  if (total == 0) throw std::invalid_argument("VocabularyTree::train: no descriptors");
  Descriptors all(bytes);
  all.reserve(static_cast<int>(total));
  std::vector<int> image_of_row;
  int used_images = 0;
  for (const Descriptors& d : images) {
    if (d.empty()) continue;
    for (int r = 0; r < d.size(); ++r) {
      all.push_back(d.row(r));
      image_of_row.push_back(used_images);
    }
    ++used_images;
  }

  VocabularyTree t;
  t.branching_ = o.branching;
  t.depth_ = o.depth;
  t.training_images_ = used_images;
  t.centres_ = Descriptors(bytes);
  t.nodes_.push_back({});
  t.centres_.resize(1);
  std::mt19937_64 rng(static_cast<std::uint64_t>(o.seed));
  struct Pending {
    int node;
    std::vector<int> rows;
  };
  std::deque<Pending> queue;
  {
    std::vector<int> rows(total);
    for (std::size_t r = 0; r < total; ++r) rows[r] = static_cast<int>(r);
    queue.push_back({0, std::move(rows)});
  }
  int reported = 0;
  while (!queue.empty()) {
    Pending p = std::move(queue.front());
    queue.pop_front();
    const int level = t.nodes_[static_cast<std::size_t>(p.node)].level;
    if (level >= o.depth || p.rows.size() <= 1) continue;  // a leaf
    if (progress && level + 1 > reported) progress(reported = level + 1, o.depth);
    const KMajorityResult km = kmajority(all, p.rows, o.branching, o.iterations, rng);
    std::vector<std::vector<int>> members(static_cast<std::size_t>(km.centres.size()));
    for (std::size_t i = 0; i < p.rows.size(); ++i)
      members[static_cast<std::size_t>(km.assignment[i])].push_back(p.rows[i]);
    const int first = t.node_count();
    int children = 0;
    for (int c = 0; c < km.centres.size(); ++c) {
      if (members[static_cast<std::size_t>(c)].empty()) continue;
      Node n;
      n.level = level + 1;
      t.nodes_.push_back(n);
      t.centres_.push_back(km.centres.row(c));
      queue.push_back({first + children, std::move(members[static_cast<std::size_t>(c)])});
      ++children;
    }
    t.nodes_[static_cast<std::size_t>(p.node)].first_child = first;
    t.nodes_[static_cast<std::size_t>(p.node)].children = children;
  }
  t.number_words();

  std::vector<int> images_with_word(static_cast<std::size_t>(t.size()), 0);
  std::vector<int> last_image(static_cast<std::size_t>(t.size()), -1);
  for (std::size_t r = 0; r < total; ++r) {
    const auto w = static_cast<std::size_t>(t.word(all.words(static_cast<int>(r))));
    if (last_image[w] != image_of_row[r]) {
      last_image[w] = image_of_row[r];
      ++images_with_word[w];
    }
  }
  t.idf_ = idf_from_counts(images_with_word, used_images);
  return t;
}

void VocabularyTree::number_words() {
  int words = 0;
  for (Node& n : nodes_) n.word = n.children == 0 ? words++ : -1;
  if (static_cast<int>(idf_.size()) != words) idf_.assign(static_cast<std::size_t>(words), 0.0);
}

int VocabularyTree::word(const std::uint64_t* d, int direct_level, int* node) const {
  const int words = centres_.words_per_row();
  int id = 0;
  if (node) *node = 0;
  while (nodes_[static_cast<std::size_t>(id)].children > 0) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    int best = n.first_child, best_d = INT_MAX;
    for (int c = n.first_child; c < n.first_child + n.children; ++c) {
      const int dc = hamming_distance(centres_.words(c), d, words);
      if (dc < best_d) best_d = dc, best = c;
    }
    id = best;
    if (node && nodes_[static_cast<std::size_t>(id)].level <= direct_level) *node = id;
  }
  return nodes_[static_cast<std::size_t>(id)].word;
}

void VocabularyTree::quantise(const Descriptors& d, int direct_level, std::vector<int>& words,
                              std::vector<int>& nodes) const {
  for (int r = 0; r < d.size(); ++r) {
    int node = 0;
    words.push_back(word(d.words(r), direct_level, &node));
    nodes.push_back(node);
  }
}

std::string VocabularyTree::to_file_bytes() const {
  ByteWriter w;
  w.u32(static_cast<std::uint32_t>(branching_));
  w.u32(static_cast<std::uint32_t>(depth_));
  w.u32(static_cast<std::uint32_t>(centres_.bytes()));
  w.u32(static_cast<std::uint32_t>(training_images_));
  w.u32(static_cast<std::uint32_t>(nodes_.size()));
  w.u32(static_cast<std::uint32_t>(idf_.size()));
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    w.u32(static_cast<std::uint32_t>(nodes_[k].first_child));
    w.u32(static_cast<std::uint32_t>(nodes_[k].children));
    w.bytes(centres_.row(static_cast<int>(k)), static_cast<std::size_t>(centres_.bytes()));
  }
  for (double v : idf_) w.f32(static_cast<float>(v));
  return pack_vocabulary_file(VocabularyKind::kTree, w.str());
}

VocabularyTree VocabularyTree::from_file_bytes(std::string_view bytes, const std::string& file) {
  ByteReader r(unpack_vocabulary_file(bytes, VocabularyKind::kTree, file), file);
  VocabularyTree t;
  t.branching_ = static_cast<int>(r.u32("branching"));
  t.depth_ = static_cast<int>(r.u32("depth"));
  const std::uint32_t descriptor_bytes = r.u32("descriptor size");
  t.training_images_ = static_cast<int>(r.u32("training image count"));
  const std::uint32_t node_count = r.u32("node count");
  const std::uint32_t word_count = r.u32("word count");
  if (t.branching_ < 2 || t.branching_ > 256) r.fail("branching " + std::to_string(t.branching_) + " out of 2..256");
  if (t.depth_ < 1 || t.depth_ > 8) r.fail("depth " + std::to_string(t.depth_) + " out of 1..8");
  if (descriptor_bytes < 1 || descriptor_bytes > 1024) r.fail("descriptor size " + std::to_string(descriptor_bytes));
  if (node_count < 1) r.fail("no nodes");
  const std::size_t per_node = 8 + descriptor_bytes;
  if (r.remaining() / per_node < node_count) r.fail("truncated payload reading " + std::to_string(node_count) + " nodes");
  t.centres_ = Descriptors(static_cast<int>(descriptor_bytes));
  t.centres_.resize(static_cast<int>(node_count));
  t.nodes_.resize(node_count);
  for (std::uint32_t k = 0; k < node_count; ++k) {
    t.nodes_[k].first_child = static_cast<int>(r.u32("node"));
    t.nodes_[k].children = static_cast<int>(r.u32("node"));
    r.bytes(t.centres_.row(static_cast<int>(k)), descriptor_bytes, "node centre");
  }
  // Structure: children blocks after their parent, inside the array, each node (but the root)
  // the child of exactly one parent, levels within the depth.
  std::vector<int> parents(node_count, 0);
  for (std::uint32_t k = 0; k < node_count; ++k) {
    const Node& n = t.nodes_[k];
    if (n.children == 0) continue;
    if (n.children > t.branching_ || n.first_child <= static_cast<int>(k) ||
        static_cast<std::uint64_t>(n.first_child) + static_cast<std::uint64_t>(n.children) > node_count)
      r.fail("node " + std::to_string(k) + " has invalid children");
    for (int c = n.first_child; c < n.first_child + n.children; ++c) {
      ++parents[static_cast<std::size_t>(c)];
      t.nodes_[static_cast<std::size_t>(c)].level = n.level + 1;
      if (n.level + 1 > t.depth_) r.fail("node " + std::to_string(c) + " is deeper than the depth");
    }
  }
  for (std::uint32_t k = 1; k < node_count; ++k)
    if (parents[k] != 1) r.fail("node " + std::to_string(k) + " has " + std::to_string(parents[k]) + " parents");
  t.number_words();
  if (static_cast<std::uint32_t>(t.size()) != word_count)
    r.fail("word count " + std::to_string(word_count) + " but " + std::to_string(t.size()) + " leaves");
  for (std::uint32_t w = 0; w < word_count; ++w) {
    const float v = r.f32("idf weights");
    if (!std::isfinite(v) || v < 0) r.fail("idf weight of word " + std::to_string(w) + " is not a finite value >= 0");
    t.idf_[w] = v;
  }
  r.expect_end();
  return t;
}

VocabularyTree VocabularyTree::load(const std::filesystem::path& path) {
  return from_file_bytes(read_file(path), path.string());
}

std::string VocabularyTree::description() const {
  return "vocabulary tree: branching " + std::to_string(branching_) + ", depth " + std::to_string(depth_) + ", " +
         std::to_string(size()) + " words, " + std::to_string(node_count()) + " nodes, trained on " +
         std::to_string(training_images_) + " images";
}

}  // namespace df
