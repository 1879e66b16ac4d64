// On the real TUM fr1/xyz clip (skipped when ../shared/data is absent): a frame next to a keyframe
// finds that keyframe first among keyframes 12 frames apart, with both kinds of vocabulary.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "core/image_ops.h"
#include "core/rectifier.h"
#include "features/keypoints.h"
#include "io/open_sequence.h"
#include "place/hash_vocabulary.h"
#include "place/keyframe_database.h"
#include "place/vocabulary_tree.h"

namespace df {
namespace {

const std::string kClip = std::string(DFSLAM_SHARED_DATA) + "/tum_fr1_xyz_head";

std::vector<FrameFeatures> clip_features() {
  const auto seq = open_sequence(kClip, IoOptions{});
  const CameraModel& colour = seq->calibration().colour;
  const Rectifier rect(colour, fit_target_camera(colour, 256, 192));
  BriskDetector detector;
  std::vector<FrameFeatures> out;
  for (std::size_t i = 0; i < seq->size(); ++i)
    out.push_back(detector.detect(rect.rectify(to_gray_float(seq->load(i).colour))));
  return out;
}

void expect_neighbours_found(const std::shared_ptr<const Vocabulary>& v, const std::vector<FrameFeatures>& f) {
  KeyframeDatabase db(v);
  for (int k : {0, 12, 24, 36}) db.add(k, f[static_cast<std::size_t>(k)]);
  for (const auto& [query, expected] : {std::pair{1, 0}, std::pair{13, 12}, std::pair{25, 24}, std::pair{35, 36}}) {
    const auto c = db.query(f[static_cast<std::size_t>(query)], 4);
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].keyframe_id, expected) << v->description() << ", query " << query << " scores " << c[0].score;
  }
}

TEST(PlaceReal, NeighbouringFrameFindsItsKeyframe) {
  if (!std::filesystem::exists(kClip + "/rgb.txt")) GTEST_SKIP() << "real clip not found at " << kClip;
  const std::vector<FrameFeatures> f = clip_features();
  ASSERT_EQ(f.size(), 37u);
  std::vector<Descriptors> training;  // odd frames only: the keyframes are not trained on
  for (std::size_t k = 1; k < f.size(); k += 2) training.push_back(f[k].descriptors);
  VocabularyTreeOptions o;
  o.branching = 8;
  o.depth = 3;
  expect_neighbours_found(std::make_shared<VocabularyTree>(VocabularyTree::train(training, o)), f);
  expect_neighbours_found(std::make_shared<HashVocabulary>(), f);
}

}  // namespace
}  // namespace df
