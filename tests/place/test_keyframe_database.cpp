// The keyframe database on rendered views: a moved view of a place finds that place's keyframe
// among the views of other places (of its own and of another scene), with the vocabulary tree and
// with hash words; exclusion, ranking and the direct-index matching.
#include <gtest/gtest.h>

#include <memory>

#include "features/keypoints.h"
#include "features/matcher.h"
#include "place/hash_vocabulary.h"
#include "place/keyframe_database.h"
#include "place/vocabulary_tree.h"
#include "place_test_data.h"

namespace df {
namespace {

struct Places {
  std::vector<FrameFeatures> keyframes, queries;  ///< queries[k] sees the place of keyframes[k]
  std::vector<Descriptors> training;              ///< of a third scene, for the vocabulary
};

const Places& places() {
  static const Places p = [] {
    // 8 cm sideways, 3 cm up, ~3 degrees of rotation.
    const Eigen::Matrix<double, 6, 1> motion = (Eigen::Matrix<double, 6, 1>() << 0.08, -0.03, 0.02, 0.02, -0.04, 0.01).finished();
    Places out;
    BriskDetector detector;
    for (const auto& [family, seed] : {std::pair{synth::SceneFamily::kOffice, 5}, std::pair{synth::SceneFamily::kLivingRoom, 3}}) {
      const test::SceneViews v = test::render_scene_views(family, seed, 6, motion);
      for (std::size_t k = 0; k < v.views.size(); ++k) {
        out.keyframes.push_back(detector.detect(v.views[k]));
        out.queries.push_back(detector.detect(v.moved[k]));
      }
    }
    const test::SceneViews t = test::render_scene_views(synth::SceneFamily::kTabletop, 8, 8, motion);
    for (const ImageF& img : t.views) out.training.push_back(detector.detect(img).descriptors);
    for (const ImageF& img : t.moved) out.training.push_back(detector.detect(img).descriptors);
    return out;
  }();
  return p;
}

std::shared_ptr<const Vocabulary> tree() {
  VocabularyTreeOptions o;
  o.branching = 8;
  o.depth = 3;
  return std::make_shared<VocabularyTree>(VocabularyTree::train(places().training, o));
}

KeyframeDatabase filled(std::shared_ptr<const Vocabulary> vocabulary) {
  KeyframeDatabase db(std::move(vocabulary));
  for (std::size_t k = 0; k < places().keyframes.size(); ++k) db.add(static_cast<int>(k), places().keyframes[k]);
  return db;
}

void expect_finds_each_place(const KeyframeDatabase& db, int min_found) {
  const Places& p = places();
  ASSERT_GE(p.keyframes.size(), 8u);
  int found = 0;
  for (std::size_t k = 0; k < p.queries.size(); ++k) {
    const auto c = db.query(p.queries[k], 3);
    ASSERT_FALSE(c.empty());
    found += c[0].keyframe_id == static_cast<int>(k);
    for (std::size_t r = 1; r < c.size(); ++r) EXPECT_GE(c[r - 1].score, c[r].score);
    for (const PlaceCandidate& x : c) EXPECT_TRUE(x.score > 0 && x.score <= 1);
  }
  std::printf("%s: %d of %zu queries find their place first\n", db.vocabulary().description().c_str(), found,
              p.queries.size());
  EXPECT_GE(found, min_found);
}

TEST(KeyframeDatabase, TreeFindsTheRightPlaceAmongDistractors) {
  // Allow one miss: a view of a bare wall can look like another.
  expect_finds_each_place(filled(tree()), static_cast<int>(places().queries.size()) - 1);
}

TEST(KeyframeDatabase, HashWordsFindTheRightPlaceAmongDistractors) {
  auto hash = std::make_shared<HashVocabulary>(HashVocabulary::train(places().training, HashVocabularyOptions()));
  expect_finds_each_place(filled(hash), static_cast<int>(places().queries.size()) - 1);
}

TEST(KeyframeDatabase, AKeyframeQueriedWithItselfScoresOne) {
  const KeyframeDatabase db = filled(tree());
  const auto c = db.query(places().keyframes[2], 1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].keyframe_id, 2);
  EXPECT_NEAR(c[0].score, 1.0, 1e-6);
}

TEST(KeyframeDatabase, ExcludedAndEmptyKeyframesAreNotReturned) {
  KeyframeDatabase db = filled(tree());
  db.add(100, FrameFeatures{});
  EXPECT_THROW(db.add(100, FrameFeatures{}), std::invalid_argument);
  const auto all = db.query(places().keyframes[3], 100);
  for (const PlaceCandidate& c : all) EXPECT_NE(c.keyframe_id, 100);
  const auto c = db.query(places().keyframes[3], 100, KeyframeDatabase::exclude_near(3, 2));
  for (const PlaceCandidate& x : c) EXPECT_LT(x.keyframe_id, 2) << "ids 2..4 within the gap, later ones after 3";
  const auto both_sides = KeyframeDatabase::exclude_near(5, 2, false);
  EXPECT_TRUE(both_sides(4));
  EXPECT_TRUE(both_sides(6));
  EXPECT_FALSE(both_sides(7));
  EXPECT_FALSE(both_sides(3));
  EXPECT_EQ(db.query(places().keyframes[3], 0).size(), 0u);
}

TEST(KeyframeDatabase, DirectIndexMatchingAgreesWithBruteForce) {
  const KeyframeDatabase db = filled(tree());
  const FrameFeatures& q = places().queries[1];
  const ImageWords w = db.transform(q.descriptors);
  const std::vector<Match> m = db.match(q.descriptors, w, 1, 90);
  MatcherOptions brute;
  brute.max_distance = 90;
  const std::vector<Match> all = match_descriptors(q.descriptors, db.descriptors(1), brute);
  std::printf("direct index: %zu matches, brute force %zu\n", m.size(), all.size());
  EXPECT_GT(m.size(), all.size() / 3);  // most true matches share a node at level 2
  int agree = 0;
  for (const Match& a : m) {
    EXPECT_LE(a.distance, 90);
    for (const Match& b : all) agree += a.i == b.i && a.j == b.j;
  }
  EXPECT_GT(agree, static_cast<int>(m.size()) * 8 / 10);
  EXPECT_THROW(db.match(q.descriptors, w, 999, 90), std::out_of_range);
}

}  // namespace
}  // namespace df
