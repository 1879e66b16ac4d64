// Hash words: fixed random bits per table, idf from training images, file round trip, corrupt
// files refused.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../io/io_test_util.h"
#include "place/hash_vocabulary.h"
#include "place/vocabulary_tree.h"
#include "vocabulary_test_util.h"

namespace df {
namespace {

HashVocabularyOptions options(int bits, int tables, int seed = 1) {
  HashVocabularyOptions o;
  o.bits = bits;
  o.tables = tables;
  o.seed = seed;
  return o;
}

TEST(HashVocabulary, ReadsDistinctFixedBitsPerTable) {
  const HashVocabulary v(options(10, 3));
  EXPECT_EQ(v.size(), 3 * 1024);
  for (int t = 0; t < 3; ++t) {
    std::set<int> s(v.positions(t), v.positions(t) + 10);
    EXPECT_EQ(s.size(), 10u);
    for (int p : s) EXPECT_LT(p, 512);
  }
  // A descriptor with only the first-read bit of table 0 set hashes to 2^(bits-1) there.
  std::vector<std::uint8_t> d(64, 0);
  const int p = v.positions(0)[0];
  d[static_cast<std::size_t>(p / 8)] = static_cast<std::uint8_t>(1u << (p % 8));
  Descriptors rows(64);
  rows.push_back(d.data());
  EXPECT_EQ(v.hash(rows.words(0), 0), 512);
  std::vector<std::uint8_t> ones(64, 0xff);
  rows.push_back(ones.data());
  EXPECT_EQ(v.hash(rows.words(1), 2), 1023);
  // One word per table, in the table's range; the node is the leading bits of table 0.
  std::vector<int> words, nodes;
  v.quantise(rows, 3, words, nodes);
  EXPECT_EQ(words, (std::vector<int>{512, 1024 + v.hash(rows.words(0), 1), 2048 + v.hash(rows.words(0), 2), 1023,
                                     2047, 3071}));
  EXPECT_EQ(nodes, (std::vector<int>{4, 7}));
}

TEST(HashVocabulary, DeterministicForASeed) {
  EXPECT_EQ(HashVocabulary(options(12, 4, 5)).to_file_bytes(), HashVocabulary(options(12, 4, 5)).to_file_bytes());
  EXPECT_NE(HashVocabulary(options(12, 4, 5)).to_file_bytes(), HashVocabulary(options(12, 4, 6)).to_file_bytes());
}

TEST(HashVocabulary, UntrainedIdfIsOneTrainedCountsImages) {
  const HashVocabulary u(options(8, 2));
  for (double x : u.idf()) EXPECT_EQ(x, 1.0);
  std::vector<Descriptors> images;
  std::vector<std::uint8_t> zero(64, 0);
  std::mt19937 rng(3);
  for (int i = 0; i < 8; ++i) {
    Descriptors d(64);
    d.push_back(zero.data());  // hash 0 in every table, in every image: idf 0
    d.push_back(test::random_descriptor(rng).data());
    images.push_back(std::move(d));
  }
  const HashVocabulary t = HashVocabulary::train(images, options(8, 2));
  EXPECT_EQ(t.training_images(), 8);
  EXPECT_NEAR(t.idf()[0], 0.0, 1e-7);
  EXPECT_NEAR(t.idf()[256], 0.0, 1e-7);
  EXPECT_NEAR(t.idf()[77], static_cast<float>(std::log(8.0)), 1e-6) << "a word in no image weighs log N";
}

TEST(HashVocabulary, RejectsBadOptions) {
  EXPECT_THROW(HashVocabulary(options(0, 1)), UsageError);
  EXPECT_THROW(HashVocabulary(options(21, 1)), UsageError);
  EXPECT_THROW(HashVocabulary(options(8, 0)), UsageError);
}

TEST(HashVocabulary, SaveLoadRoundTrip) {
  test::TempDir dir;
  const std::string path = dir / "hash.bin";
  const HashVocabulary v = HashVocabulary::train(test::landmark_images(5, 30, 20, 4), options(10, 4, 3));
  save_vocabulary(v, path, false);
  const HashVocabulary back = HashVocabulary::load(path);
  EXPECT_EQ(back.to_file_bytes(), v.to_file_bytes());
  EXPECT_EQ(back.idf(), v.idf());
  const auto generic = load_vocabulary(path);
  EXPECT_EQ(generic->kind(), VocabularyKind::kHash);
  EXPECT_EQ(generic->size(), v.size());
}

TEST(HashVocabulary, CorruptFilesAreRefusedWithTheirReason) {
  const std::string file = "hash.bin";
  const std::string good = HashVocabulary(options(6, 2)).to_file_bytes();
  const auto load = [&](const std::string& bytes) { return [bytes, file] { HashVocabulary::from_file_bytes(bytes, file); }; };
  test::expect_refused(load("GIF89a..."), file, "not a dfslam vocabulary file");
  test::expect_refused(load(good.substr(0, 31)), file, "truncated");
  test::expect_refused(load(good.substr(0, good.size() - 2)), file, "truncated");
  std::string v = good;
  v[9] = 1;  // version 257
  test::expect_refused(load(v), file, "version 257");
  std::string c = good;
  c[40] ^= 4;
  test::expect_refused(load(c), file, "checksum");
  const VocabularyTree tree = VocabularyTree::train(test::landmark_images(4, 20, 10, 1), VocabularyTreeOptions());
  test::expect_refused(load(tree.to_file_bytes()), file, "holds a tree vocabulary, a hash one is needed");
  const std::string payload = good.substr(kVocabularyHeaderBytes);
  const auto repack = [&](const std::string& p) { return pack_vocabulary_file(VocabularyKind::kHash, p); };
  std::string bits = payload;
  bits[0] = 30;
  test::expect_refused(load(repack(bits)), file, "bits 30 out of 1..20");
  std::string pos = payload;
  pos[24] = pos[28];  // table 0's first two positions equal
  pos[25] = pos[29];
  test::expect_refused(load(repack(pos)), file, "bit position");
  std::string big = payload;
  big[24] = 0;
  big[25] = 2;  // position 512: outside the descriptor
  test::expect_refused(load(repack(big)), file, "bit position 512");
  test::expect_refused(load(repack(payload.substr(0, 30))), file, "truncated payload: 2 tables of 6 bits need");
  std::string huge = payload.substr(0, 40);
  huge[0] = 20;  // 20 bits × 64 tables would be 256 MB of idf: refused before allocating
  huge[4] = 64;
  test::expect_refused(load(repack(huge)), file, "64 tables of 20 bits need");
  test::expect_refused(load(repack(payload + "x")), file, "unread bytes");
  std::string neg = payload;
  neg[neg.size() - 1] = static_cast<char>(0xbf);  // last idf: a negative float
  test::expect_refused(load(repack(neg)), file, "idf weight of word 127");
}

}  // namespace
}  // namespace df
