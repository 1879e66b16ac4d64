#include "place/hash_vocabulary.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/error.h"
#include "io/atomic_file.h"

namespace df {

HashVocabulary::HashVocabulary(int bits, int tables, int descriptor_bytes)
    : bits_(bits), tables_(tables), descriptor_bytes_(descriptor_bytes) {
  idf_.assign(static_cast<std::size_t>(size()), 1.0);
}

HashVocabulary::HashVocabulary(const HashVocabularyOptions& o, int descriptor_bytes) {
  validate(o);
  if (descriptor_bytes < 1 || 8 * descriptor_bytes < o.bits)
    throw UsageError("place.hash.bits: " + std::to_string(o.bits) + " bits do not fit a descriptor of " +
                     std::to_string(descriptor_bytes) + " bytes");
  *this = HashVocabulary(o.bits, o.tables, descriptor_bytes);
  seed_ = static_cast<std::uint64_t>(o.seed);
  std::mt19937_64 rng(seed_);
  const int n = 8 * descriptor_bytes;
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int t = 0; t < tables_; ++t) {
    for (int k = 0; k < n; ++k) all[static_cast<std::size_t>(k)] = k;
    for (int k = 0; k < bits_; ++k) {  // partial Fisher–Yates: bits_ distinct positions
      const int pick = k + static_cast<int>(rng() % static_cast<std::uint64_t>(n - k));
      std::swap(all[static_cast<std::size_t>(k)], all[static_cast<std::size_t>(pick)]);
      positions_.push_back(all[static_cast<std::size_t>(k)]);
    }
  }
}

HashVocabulary HashVocabulary::train(const std::vector<Descriptors>& images, const HashVocabularyOptions& o) {
  HashVocabulary v(o, images.empty() || images.front().bytes() == 0 ? 64 : images.front().bytes());
  std::vector<int> count(static_cast<std::size_t>(v.size()), 0), last(static_cast<std::size_t>(v.size()), -1);
  int n = 0;
  for (const Descriptors& d : images) {
    if (d.empty()) continue;
    if (d.bytes() != v.descriptor_bytes_) throw std::invalid_argument("HashVocabulary::train: mixed descriptor sizes");
    for (int r = 0; r < d.size(); ++r)
      for (int t = 0; t < v.tables_; ++t) {
        const auto w = static_cast<std::size_t>((t << v.bits_) + v.hash(d.words(r), t));
        if (last[w] != n) last[w] = n, ++count[w];
      }
    ++n;
  }
  if (n == 0) throw std::invalid_argument("HashVocabulary::train: no descriptors");
  v.training_images_ = n;
  for (std::size_t w = 0; w < v.idf_.size(); ++w)
    v.idf_[w] = static_cast<float>(std::log(static_cast<double>(n) / std::max(1, count[w])));  // as stored
  return v;
}

int HashVocabulary::hash(const std::uint64_t* d, int t) const {
  const int* p = positions(t);
  int h = 0;
  for (int k = 0; k < bits_; ++k) h = (h << 1) | static_cast<int>((d[p[k] >> 6] >> (p[k] & 63)) & 1u);
  return h;
}

void HashVocabulary::quantise(const Descriptors& d, int direct_level, std::vector<int>& words,
                              std::vector<int>& nodes) const {
  const int shift = bits_ - std::clamp(direct_level, 0, bits_);
  for (int r = 0; r < d.size(); ++r) {
    for (int t = 0; t < tables_; ++t) {
      const int h = hash(d.words(r), t);
      words.push_back((t << bits_) + h);
      if (t == 0) nodes.push_back(h >> shift);
    }
  }
}

std::string HashVocabulary::to_file_bytes() const {
  ByteWriter w;
  w.u32(static_cast<std::uint32_t>(bits_));
  w.u32(static_cast<std::uint32_t>(tables_));
  w.u32(static_cast<std::uint32_t>(descriptor_bytes_));
  w.u64(seed_);
  w.u32(static_cast<std::uint32_t>(training_images_));
  for (int p : positions_) w.u32(static_cast<std::uint32_t>(p));
  for (double v : idf_) w.f32(static_cast<float>(v));
  return pack_vocabulary_file(VocabularyKind::kHash, w.str());
}

HashVocabulary HashVocabulary::from_file_bytes(std::string_view bytes, const std::string& file) {
  ByteReader r(unpack_vocabulary_file(bytes, VocabularyKind::kHash, file), file);
  const auto bits = static_cast<int>(r.u32("bits"));
  const auto tables = static_cast<int>(r.u32("tables"));
  const auto descriptor_bytes = static_cast<int>(r.u32("descriptor size"));
  if (bits < 1 || bits > 20) r.fail("bits " + std::to_string(bits) + " out of 1..20");
  if (tables < 1 || tables > 64) r.fail("tables " + std::to_string(tables) + " out of 1..64");
  if (descriptor_bytes < 1 || descriptor_bytes > 1024 || 8 * descriptor_bytes < bits)
    r.fail("descriptor size " + std::to_string(descriptor_bytes));
  // Check the size before allocating: a few bytes must not be able to ask for gigabytes.
  const std::size_t needed = 12 + 4 * static_cast<std::size_t>(bits) * static_cast<std::size_t>(tables) +
                             4 * (static_cast<std::size_t>(tables) << bits);
  if (r.remaining() < needed)
    r.fail("truncated payload: " + std::to_string(tables) + " tables of " + std::to_string(bits) + " bits need " +
           std::to_string(needed) + " more bytes, " + std::to_string(r.remaining()) + " present");
  HashVocabulary v(bits, tables, descriptor_bytes);
  v.seed_ = r.u64("seed");
  v.training_images_ = static_cast<int>(r.u32("training image count"));
  for (int t = 0; t < tables; ++t) {
    std::vector<bool> seen(static_cast<std::size_t>(8 * descriptor_bytes), false);
    for (int k = 0; k < bits; ++k) {
      const std::uint32_t p = r.u32("bit positions");
      if (p >= seen.size() || seen[p]) r.fail("bit position " + std::to_string(p) + " of table " + std::to_string(t));
      seen[p] = true;
      v.positions_.push_back(static_cast<int>(p));
    }
  }
  for (std::size_t w = 0; w < v.idf_.size(); ++w) {
    const float x = r.f32("idf weights");
    if (!std::isfinite(x) || x < 0) r.fail("idf weight of word " + std::to_string(w) + " is not a finite value >= 0");
    v.idf_[w] = x;
  }
  r.expect_end();
  return v;
}

HashVocabulary HashVocabulary::load(const std::filesystem::path& path) {
  return from_file_bytes(read_file(path), path.string());
}

std::string HashVocabulary::description() const {
  return "hash words: " + std::to_string(tables_) + " tables of " + std::to_string(bits_) + " bits, " +
         std::to_string(size()) + " words, " +
         (training_images_ > 0 ? "idf from " + std::to_string(training_images_) + " images" : "no idf (all 1)");
}

}  // namespace df
