#include "place/vocabulary_file.h"

#include <algorithm>
#include <cstring>

#include "core/checksum.h"
#include "core/error.h"

namespace df {
namespace {

constexpr char kMagic[8] = {'D', 'F', 'V', 'O', 'C', 'A', 'B', '\x1a'};

std::uint64_t read_le(std::string_view b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
  return v;
}

void append_le(std::string& out, std::uint64_t v, int n) {
  for (int k = 0; k < n; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void check_magic_and_version(std::string_view b, const std::string& file) {
  const std::size_t n = std::min(b.size(), sizeof(kMagic));
  if (n < sizeof(kMagic) && std::memcmp(b.data(), kMagic, n) == 0)
    throw InputError(file, "truncated vocabulary file: " + std::to_string(b.size()) + " bytes, shorter than the " +
                               std::to_string(kVocabularyHeaderBytes) + "-byte header");
  if (n < sizeof(kMagic) || std::memcmp(b.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(file, "not a dfslam vocabulary file (no DFVOCAB magic at its start)");
  if (b.size() < kVocabularyHeaderBytes)
    throw InputError(file, "truncated vocabulary file: " + std::to_string(b.size()) + " bytes, shorter than the " +
                               std::to_string(kVocabularyHeaderBytes) + "-byte header");
  const std::uint64_t version = read_le(b, 8, 4);
  if (version != kVocabularyFileVersion)
    throw InputError(file, "vocabulary file version " + std::to_string(version) + ", this program reads version " +
                               std::to_string(kVocabularyFileVersion));
}

}  // namespace

std::string to_string(VocabularyKind kind) { return kind == VocabularyKind::kTree ? "tree" : "hash"; }

std::string pack_vocabulary_file(VocabularyKind kind, std::string_view payload) {
  std::string out(kMagic, sizeof(kMagic));
  append_le(out, kVocabularyFileVersion, 4);
  append_le(out, static_cast<std::uint32_t>(kind), 4);
  append_le(out, payload.size(), 8);
  append_le(out, fnv1a64(payload), 8);
  out.append(payload);
  return out;
}

VocabularyKind peek_vocabulary_kind(std::string_view b, const std::string& file) {
  check_magic_and_version(b, file);
  const std::uint64_t kind = read_le(b, 12, 4);
  if (kind != 1 && kind != 2) throw InputError(file, "unknown vocabulary kind " + std::to_string(kind));
  return static_cast<VocabularyKind>(kind);
}

std::string_view unpack_vocabulary_file(std::string_view b, VocabularyKind expected, const std::string& file) {
  const VocabularyKind kind = peek_vocabulary_kind(b, file);
  if (kind != expected)
    throw InputError(file, "holds a " + to_string(kind) + " vocabulary, a " + to_string(expected) + " one is needed");
  const std::uint64_t size = read_le(b, 16, 8);
  const std::size_t have = b.size() - kVocabularyHeaderBytes;
  if (size > have)
    throw InputError(file, "truncated vocabulary file: payload of " + std::to_string(size) + " bytes, " +
                               std::to_string(have) + " present");
  if (size < have)
    throw InputError(file, "corrupted vocabulary file: " + std::to_string(have - size) +
                               " bytes after the payload's declared end");
  const std::string_view payload = b.substr(kVocabularyHeaderBytes);
  if (fnv1a64(payload) != read_le(b, 24, 8))
    throw InputError(file, "corrupted vocabulary file: checksum mismatch");
  return payload;
}

void ByteWriter::u32(std::uint32_t v) { append_le(out_, v, 4); }
void ByteWriter::u64(std::uint64_t v) { append_le(out_, v, 8); }
void ByteWriter::f32(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  append_le(out_, u, 4);
}
void ByteWriter::bytes(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }

void ByteReader::need(std::size_t n, const char* what) const {
  if (remaining() < n) fail(std::string("truncated payload reading ") + what);
}
std::uint32_t ByteReader::u32(const char* what) {
  need(4, what);
  const auto v = static_cast<std::uint32_t>(read_le(in_, pos_, 4));
  pos_ += 4;
  return v;
}
std::uint64_t ByteReader::u64(const char* what) {
  need(8, what);
  const std::uint64_t v = read_le(in_, pos_, 8);
  pos_ += 8;
  return v;
}
float ByteReader::f32(const char* what) {
  const std::uint32_t u = u32(what);
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}
void ByteReader::bytes(void* data, std::size_t n, const char* what) {
  need(n, what);
  std::memcpy(data, in_.data() + pos_, n);
  pos_ += n;
}
void ByteReader::expect_end() const {
  if (remaining() != 0) fail(std::to_string(remaining()) + " unread bytes at the end of the payload");
}
void ByteReader::fail(const std::string& message) const {
  throw InputError(file_, "corrupted vocabulary: " + message);
}

}  // namespace df
