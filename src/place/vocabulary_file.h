#pragma once
// The container of a vocabulary file (binary, little-endian):
//
//   offset  size  field
//        0     8  magic "DFVOCAB\x1a"
//        8     4  format version (kVocabularyFileVersion)
//       12     4  kind: 1 vocabulary tree, 2 hash words
//       16     8  payload size [bytes]
//       24     8  FNV-1a 64-bit checksum of the payload
//       32     …  payload (vocabulary_tree.cpp, hash_vocabulary.cpp)
//
// Reading checks each field in turn and throws InputError naming the file and what is wrong:
// not a vocabulary file, another version, another kind, truncated, trailing bytes, corrupted.
// ByteWriter / ByteReader write and read the payload's fields; reading past the end is an
// InputError too (a payload whose counts do not match its size).
#include <cstdint>
#include <string>
#include <string_view>

namespace df {

inline constexpr std::uint32_t kVocabularyFileVersion = 1;
inline constexpr std::size_t kVocabularyHeaderBytes = 32;

enum class VocabularyKind : std::uint32_t { kTree = 1, kHash = 2 };

/// "tree" or "hash".
std::string to_string(VocabularyKind kind);

/// The file's bytes: header, then `payload`.
std::string pack_vocabulary_file(VocabularyKind kind, std::string_view payload);

/// The kind named by a file's header, after checking the magic and version only (InputError).
VocabularyKind peek_vocabulary_kind(std::string_view file_bytes, const std::string& file);

/// The payload of a file of kind `expected`, after every check of the header; `file` names it in
/// errors. The view points into `file_bytes`.
std::string_view unpack_vocabulary_file(std::string_view file_bytes, VocabularyKind expected, const std::string& file);

class ByteWriter {
 public:
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void f32(float v);
  void bytes(const void* data, std::size_t n);
  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string file) : in_(bytes), file_(std::move(file)) {}
  /// Each throws InputError "truncated payload reading WHAT" past the end.
  std::uint32_t u32(const char* what);
  std::uint64_t u64(const char* what);
  float f32(const char* what);
  void bytes(void* data, std::size_t n, const char* what);
  std::size_t remaining() const { return in_.size() - pos_; }
  /// InputError unless every byte was read.
  void expect_end() const;
  /// InputError "FILE: corrupted vocabulary: MESSAGE".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void need(std::size_t n, const char* what) const;
  std::string_view in_;
  std::size_t pos_ = 0;
  std::string file_;
};

}  // namespace df
