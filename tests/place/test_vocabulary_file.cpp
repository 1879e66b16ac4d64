// The vocabulary file container: every damaged header or payload is refused with its reason.
#include <gtest/gtest.h>

#include "core/checksum.h"
#include "place/vocabulary_file.h"
#include "vocabulary_test_util.h"

namespace df {
namespace {

const std::string kFile = "voc.bin";

std::string_view unpack(const std::string& bytes, VocabularyKind kind = VocabularyKind::kTree) {
  return unpack_vocabulary_file(bytes, kind, kFile);
}

TEST(VocabularyFile, PackedPayloadComesBack) {
  const std::string f = pack_vocabulary_file(VocabularyKind::kTree, "payload bytes");
  EXPECT_EQ(f.size(), kVocabularyHeaderBytes + 13);
  EXPECT_EQ(unpack(f), "payload bytes");
  EXPECT_EQ(peek_vocabulary_kind(f, kFile), VocabularyKind::kTree);
}

TEST(VocabularyFile, Fnv1aOfKnownInputs) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
}

TEST(VocabularyFile, EveryDamageIsRefusedWithItsReason) {
  const std::string good = pack_vocabulary_file(VocabularyKind::kTree, std::string(100, 'x'));
  test::expect_refused([&] { unpack("\x89PNG\r\n\x1a\n and more bytes than a header has....."); }, kFile,
                       "not a dfslam vocabulary file");
  test::expect_refused([&] { unpack(""); }, kFile, "truncated");
  test::expect_refused([&] { unpack(good.substr(0, 5)); }, kFile, "truncated");
  test::expect_refused([&] { unpack(good.substr(0, 20)); }, kFile, "truncated");
  test::expect_refused([&] { unpack(good.substr(0, good.size() - 1)); }, kFile, "truncated");
  test::expect_refused([&] { unpack(good + "extra"); }, kFile, "after the payload");
  std::string version = good;
  version[8] = 7;
  test::expect_refused([&] { unpack(version); }, kFile, "version 7");
  std::string kind = good;
  kind[12] = 9;
  test::expect_refused([&] { unpack(kind); }, kFile, "unknown vocabulary kind 9");
  test::expect_refused([&] { unpack(good, VocabularyKind::kHash); }, kFile, "holds a tree vocabulary, a hash one");
  std::string flipped = good;
  flipped[60] ^= 1;
  test::expect_refused([&] { unpack(flipped); }, kFile, "checksum");
}

TEST(VocabularyFile, ReadingPastThePayloadIsRefused) {
  ByteWriter w;
  w.u32(5);
  ByteReader r(w.str(), kFile);
  EXPECT_EQ(r.u32("a"), 5u);
  test::expect_refused([&] { r.u64("the node count"); }, kFile, "truncated payload reading the node count");
}

}  // namespace
}  // namespace df
