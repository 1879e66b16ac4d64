#pragma once
// A compact, owning array of binary descriptors (BRISK: 64 bytes = 512 bits each), one row per
// keypoint. Rows are stored as 64-bit words, zero-padded to a whole word, so that Hamming distances
// are popcounts over words (the padding adds nothing to a distance).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace df {

class Descriptors {
 public:
  Descriptors() = default;
  /// An empty array of descriptors of `bytes` bytes each (BRISK: 64).
  explicit Descriptors(int bytes) : bytes_(bytes), words_per_row_((bytes + 7) / 8) {
    if (bytes <= 0)
      throw std::invalid_argument("Descriptors: descriptor size must be positive, got " + std::to_string(bytes));
  }

  int bytes() const { return bytes_; }  ///< bytes per descriptor (0 for a default-constructed array)
  int bits() const { return 8 * bytes_; }
  int size() const { return words_per_row_ == 0 ? 0 : static_cast<int>(words_.size() / words_per_row_); }
  bool empty() const { return words_.empty(); }
  int words_per_row() const { return words_per_row_; }

  /// Row `i` as 64-bit words (words_per_row() of them).
  const std::uint64_t* words(int i) const { return words_.data() + static_cast<std::size_t>(i) * words_per_row_; }
  std::uint64_t* words(int i) { return words_.data() + static_cast<std::size_t>(i) * words_per_row_; }
  /// Row `i` as bytes (bytes() of them, OpenCV's bit order).
  const std::uint8_t* row(int i) const { return reinterpret_cast<const std::uint8_t*>(words(i)); }
  std::uint8_t* row(int i) { return reinterpret_cast<std::uint8_t*>(words(i)); }

  /// Appends one descriptor of bytes() bytes.
  void push_back(const std::uint8_t* descriptor) {
    if (bytes_ == 0) throw std::logic_error("Descriptors::push_back: the descriptor size is not set");
    words_.resize(words_.size() + words_per_row_, 0);
    std::memcpy(row(size() - 1), descriptor, static_cast<std::size_t>(bytes_));
  }
  /// `n` rows, new ones zero.
  void resize(int n) { words_.resize(static_cast<std::size_t>(n) * words_per_row_, 0); }
  void reserve(int n) { words_.reserve(static_cast<std::size_t>(n) * words_per_row_); }

 private:
  int bytes_ = 0;
  int words_per_row_ = 0;
  std::vector<std::uint64_t> words_;
};

/// Hamming distance between two descriptors of `words` 64-bit words.
inline int hamming_distance(const std::uint64_t* a, const std::uint64_t* b, int words) {
  int d = 0;
  for (int k = 0; k < words; ++k) d += __builtin_popcountll(a[k] ^ b[k]);
  return d;
}

}  // namespace df
