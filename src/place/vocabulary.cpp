#include "place/vocabulary.h"

#include <stdexcept>

#include "io/atomic_file.h"
#include "place/hash_vocabulary.h"
#include "place/vocabulary_tree.h"

namespace df {

ImageWords Vocabulary::transform(const Descriptors& d, int direct_level) const {
  if (!d.empty() && d.bytes() != descriptor_bytes())
    throw std::invalid_argument("Vocabulary::transform: descriptors of " + std::to_string(d.bytes()) +
                                " bytes, the vocabulary's are " + std::to_string(descriptor_bytes()));
  std::vector<int> words, nodes;
  quantise(d, direct_level, words, nodes);
  return {make_bow_vector(words, idf()), make_direct_index(nodes)};
}

void save_vocabulary(const Vocabulary& v, const std::filesystem::path& path, bool overwrite) {
  write_file_atomic(path, v.to_file_bytes(), overwrite ? Overwrite::kYes : Overwrite::kNo);
}

std::unique_ptr<Vocabulary> vocabulary_from_bytes(std::string_view bytes, const std::string& file) {
  if (peek_vocabulary_kind(bytes, file) == VocabularyKind::kTree)
    return std::make_unique<VocabularyTree>(VocabularyTree::from_file_bytes(bytes, file));
  return std::make_unique<HashVocabulary>(HashVocabulary::from_file_bytes(bytes, file));
}

std::unique_ptr<Vocabulary> load_vocabulary(const std::filesystem::path& path) {
  return vocabulary_from_bytes(read_file(path), path.string());
}

std::string default_vocabulary_path() { return std::string(DFSLAM_MODEL_DIR) + "/vocabulary.bin"; }

}  // namespace df
