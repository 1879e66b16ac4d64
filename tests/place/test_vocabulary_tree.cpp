// The vocabulary tree: shape, words of the training descriptors, idf weights, determinism, the
// file round trip and every corrupted file refused.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../io/io_test_util.h"
#include "io/atomic_file.h"
#include "place/hash_vocabulary.h"
#include "place/vocabulary_tree.h"
#include "vocabulary_test_util.h"

namespace df {
namespace {

VocabularyTreeOptions small_tree() {
  VocabularyTreeOptions o;
  o.branching = 4;
  o.depth = 3;
  return o;
}

const VocabularyTree& trained() {
  static const VocabularyTree t = VocabularyTree::train(test::landmark_images(30, 100, 80, 1), small_tree());
  return t;
}

TEST(VocabularyTree, ShapeWithinBranchingAndDepth) {
  const VocabularyTree& t = trained();
  EXPECT_EQ(t.branching(), 4);
  EXPECT_EQ(t.depth(), 3);
  EXPECT_EQ(t.training_images(), 30);
  EXPECT_GT(t.size(), 16);  // 3000 descriptors of 80 landmarks fill most of the 64 leaves
  EXPECT_LE(t.size(), 64);
  EXPECT_EQ(t.descriptor_bytes(), 64);
  EXPECT_EQ(static_cast<int>(t.idf().size()), t.size());
}

TEST(VocabularyTree, NoisyCopiesOfALandmarkMostlyShareItsWord) {
  std::mt19937 rng(11);
  const VocabularyTree& t = trained();
  // Landmarks of the training set regenerated (same seed), then new noisy copies of each.
  std::mt19937 gen(1);
  int same = 0, total = 0;
  for (int m = 0; m < 80; ++m) {
    const auto mark = test::random_descriptor(gen);
    Descriptors d(64);
    d.push_back(mark.data());
    const int w = t.word(d.words(0));
    for (int k = 0; k < 5; ++k) {
      Descriptors c(64);
      c.push_back(test::flipped(mark, 20, rng).data());
      same += t.word(c.words(0)) == w;
      ++total;
    }
  }
  EXPECT_GT(same, total * 8 / 10) << same << " of " << total;
}

TEST(VocabularyTree, IdfOfAWordInEveryImageIsZero) {
  // Every image holds descriptor A (and random others): A's word has idf log(N/N) = 0; a word
  // of a single image has idf log(N).
  std::mt19937 rng(5);
  const auto a = test::random_descriptor(rng);
  std::vector<Descriptors> images;
  for (int i = 0; i < 10; ++i) {
    Descriptors d(64);
    d.push_back(a.data());
    for (int k = 0; k < 30; ++k) d.push_back(test::random_descriptor(rng).data());
    images.push_back(std::move(d));
  }
  VocabularyTreeOptions o;
  o.branching = 8;
  o.depth = 3;
  const VocabularyTree t = VocabularyTree::train(images, o);
  const int wa = t.word(images[0].words(0));
  EXPECT_NEAR(t.idf()[static_cast<std::size_t>(wa)], 0.0, 1e-6);
  int single = 0;
  for (double x : t.idf()) single += std::abs(x - std::log(10.0)) < 1e-6;
  EXPECT_GT(single, 0);
  for (double x : t.idf()) EXPECT_LE(x, std::log(10.0) + 1e-6);
}

TEST(VocabularyTree, DeterministicForASeed) {
  const auto images = test::landmark_images(10, 50, 40, 2);
  VocabularyTreeOptions o = small_tree();
  const std::string a = VocabularyTree::train(images, o).to_file_bytes();
  EXPECT_EQ(a, VocabularyTree::train(images, o).to_file_bytes());
  o.seed = 2;
  EXPECT_NE(a, VocabularyTree::train(images, o).to_file_bytes());
}

TEST(VocabularyTree, RejectsBadOptionsAndNoData) {
  VocabularyTreeOptions o;
  o.branching = 1;
  EXPECT_THROW(VocabularyTree::train(test::landmark_images(2, 5, 4, 1), o), UsageError);
  EXPECT_THROW(VocabularyTree::train({}, VocabularyTreeOptions()), std::invalid_argument);
}

TEST(VocabularyTree, SaveLoadRoundTrip) {
  test::TempDir dir;
  const std::string path = dir / "voc.bin";
  save_vocabulary(trained(), path, false);
  const VocabularyTree back = VocabularyTree::load(path);
  EXPECT_EQ(back.to_file_bytes(), trained().to_file_bytes());
  EXPECT_EQ(back.size(), trained().size());
  EXPECT_EQ(back.idf(), trained().idf());
  const auto images = test::landmark_images(3, 40, 80, 9);
  for (const Descriptors& d : images) {
    const ImageWords a = trained().transform(d, 2), b = back.transform(d, 2);
    ASSERT_EQ(a.bow.size(), b.bow.size());
    for (std::size_t k = 0; k < a.bow.size(); ++k) {
      EXPECT_EQ(a.bow[k].word, b.bow[k].word);
      EXPECT_DOUBLE_EQ(a.bow[k].weight, b.bow[k].weight);
    }
  }
  // Either kind through the generic loader; no silent overwrite.
  EXPECT_EQ(load_vocabulary(path)->kind(), VocabularyKind::kTree);
  EXPECT_THROW(save_vocabulary(trained(), path, false), InputError);
  save_vocabulary(trained(), path, true);
}

TEST(VocabularyTree, CorruptFilesAreRefusedWithTheirReason) {
  const std::string file = "tree.bin";
  const std::string good = trained().to_file_bytes();
  const auto load = [&](const std::string& bytes) { return [bytes, file] { VocabularyTree::from_file_bytes(bytes, file); }; };
  test::expect_refused(load("hello"), file, "not a dfslam vocabulary file");
  test::expect_refused(load(good.substr(0, 10)), file, "truncated");
  test::expect_refused(load(good.substr(0, good.size() / 2)), file, "truncated");
  test::expect_refused(load(good + std::string(3, '\0')), file, "after the payload");
  std::string v = good;
  v[8] = 2;
  test::expect_refused(load(v), file, "version 2");
  std::string c = good;
  c[good.size() - 7] ^= 0x10;
  test::expect_refused(load(c), file, "checksum");
  test::expect_refused(load(HashVocabulary().to_file_bytes()), file, "holds a hash vocabulary");
  // A payload with a valid checksum but impossible content.
  const std::string payload = good.substr(kVocabularyHeaderBytes);
  const auto repack = [&](std::string p) { return pack_vocabulary_file(VocabularyKind::kTree, p); };
  std::string branching = payload;
  branching[0] = 1;  // branching 1
  test::expect_refused(load(repack(branching)), file, "branching 1 out of 2..256");
  std::string depth = payload;
  depth[4] = 20;
  test::expect_refused(load(repack(depth)), file, "depth 20");
  std::string words = payload;
  words[20] = static_cast<char>(words[20] + 1);  // word count off by one
  test::expect_refused(load(repack(words)), file, "word count");
  std::string child = payload;
  child[24] = 0;  // the root's first child: itself
  child[25] = child[26] = child[27] = 0;
  test::expect_refused(load(repack(child)), file, "node 0 has invalid children");
  test::expect_refused(load(repack(payload.substr(0, payload.size() - 4))), file, "truncated payload reading idf");
  test::expect_refused(load(repack(payload + "abcd")), file, "unread bytes");
  // And from disk the message names the path.
  test::TempDir dir;
  const std::string path = dir / "cut.bin";
  write_file_atomic(path, good.substr(0, 100));
  test::expect_refused([&] { load_vocabulary(path); }, path, "truncated");
}

}  // namespace
}  // namespace df

namespace df {
namespace {

TEST(VocabularyTree, ShippedVocabularyLoads) {
  const auto v = load_vocabulary(default_vocabulary_path());
  EXPECT_EQ(v->kind(), VocabularyKind::kTree);
  EXPECT_EQ(v->size(), 1000) << v->description();
  EXPECT_EQ(v->descriptor_bytes(), 64);
}

}  // namespace
}  // namespace df
