// The whole pair: rendered views with a known relative pose (epipolar error of the inliers under
// the true pose, recovered rotation), the real TUM clip, per-stage counts, options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "feature_test_data.h"
#include "features/pair_matching.h"

namespace df {
namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void expect_consistent(const PairMatches& m, const FrameFeatures& fi, const FrameFeatures& fj) {
  EXPECT_EQ(m.stats.keypoints_i, fi.size());
  EXPECT_EQ(m.stats.keypoints_j, fj.size());
  EXPECT_LE(m.stats.matches, std::min(fi.size(), fj.size()));
  EXPECT_LE(m.stats.inliers, m.stats.matches);
  EXPECT_LE(m.stats.cheirality_inliers, m.stats.inliers);
  EXPECT_EQ(static_cast<int>(m.pairs.size()), m.stats.inliers);
  std::set<int> used_j;
  for (const PixelPair& p : m.pairs) {
    EXPECT_EQ(p.x_i, fi.keypoints[static_cast<std::size_t>(p.keypoint_i)].pixel);
    EXPECT_EQ(p.x_j, fj.keypoints[static_cast<std::size_t>(p.keypoint_j)].pixel);
    EXPECT_TRUE(used_j.insert(p.keypoint_j).second) << "cross-check: one match per keypoint of j";
  }
}

TEST(PairMatching, RenderedPairInliersAgreeWithTheTruePose) {
  // 20 cm sideways with 5.7° of yaw, the office's desk and wall 1–3 m away.
  const test::ViewPair p = test::rendered_pair((Eigen::Matrix<double, 6, 1>() << 0.20, 0, 0, 0, 0.1, 0).finished());
  BriskDetector detector;
  const FrameFeatures fi = detector.detect(p.image_i), fj = detector.detect(p.image_j);
  const PairMatches m = match_pair(fi, fj, p.camera, FeatureOptions());
  expect_consistent(m, fi, fj);
  ASSERT_TRUE(m.geometry.valid);
  const SE3d T = p.T_ji();
  std::vector<double> err;
  for (const PixelPair& q : m.pairs)
    err.push_back(test::epipolar_distance(p.camera, T.rotation(), T.translation().normalized(), q.x_i, q.x_j));
  const double rot_err = test::rotation_angle_deg(T.rotation().transpose() * m.geometry.R_ji);
  const double dir_err = test::angle_between_deg(T.translation(), m.geometry.t_ji);
  std::printf(
      "rendered pair: %d/%d keypoints, %d matches, %d inliers; true-pose epipolar error median %.2f px, "
      "p90 %.2f px; rotation error %.2f deg (of %.2f), translation direction error %.1f deg\n",
      m.stats.keypoints_i, m.stats.keypoints_j, m.stats.matches, m.stats.inliers, percentile(err, 0.5),
      percentile(err, 0.9), rot_err, test::rotation_angle_deg(T.rotation()), dir_err);
  EXPECT_GE(m.stats.inliers, 30);
  EXPECT_LT(percentile(err, 0.5), 0.6);
  EXPECT_LT(percentile(err, 0.9), 1.5);
  // At 256×192 sideways motion and yaw are hard to tell apart (a few degrees; docs/features.md).
  EXPECT_LT(rot_err, 3.0);
  EXPECT_LT(dir_err, 15.0);
}

TEST(PairMatching, RealClipPairs) {
  if (!test::have_real_clip()) GTEST_SKIP() << "real clip not found at " << test::real_clip_path();
  BriskDetector detector;
  for (const auto& [a, b] : {std::pair{10, 14}, std::pair{0, 20}, std::pair{0, 36}}) {
    const test::ViewPair p = test::real_pair(a, b);
    const FrameFeatures fi = detector.detect(p.image_i), fj = detector.detect(p.image_j);
    const PairMatches m = match_pair(fi, fj, p.camera, FeatureOptions());
    expect_consistent(m, fi, fj);
    ASSERT_TRUE(m.geometry.valid) << a << "-" << b;
    const SE3d T = p.T_ji();
    std::vector<double> err;
    for (const PixelPair& q : m.pairs)
      err.push_back(test::epipolar_distance(p.camera, T.rotation(), T.translation().normalized(), q.x_i, q.x_j));
    const double rot_err = test::rotation_angle_deg(T.rotation().transpose() * m.geometry.R_ji);
    std::printf(
        "fr1_xyz %d-%d: %d/%d keypoints, %d matches, %d inliers (%d in front); ground-truth epipolar error "
        "median %.2f px; rotation %.2f deg, error %.2f deg; parallax %.2f deg\n",
        a, b, m.stats.keypoints_i, m.stats.keypoints_j, m.stats.matches, m.stats.inliers, m.stats.cheirality_inliers,
        percentile(err, 0.5), test::rotation_angle_deg(T.rotation()), rot_err, m.geometry.median_parallax_deg);
    EXPECT_GE(m.stats.inliers, 25);
    // Against the motion-capture ground truth (and the calibration the frames were rectified with)
    // the median grows with the baseline: 0.4 px 4 frames apart, 1.3 at 20, 1.7 at 36. The
    // rendered test above is the exact check.
    EXPECT_LT(percentile(err, 0.5), 3.0);
    EXPECT_LT(rot_err, 3.0);
  }
}

TEST(PairMatching, ImageOverloadDetectsBoth) {
  const test::ViewPair& p = test::rendered_pair();
  BriskDetector detector;
  const PairMatches a = match_pair(p.image_i, p.image_j, p.camera, detector, FeatureOptions());
  const FrameFeatures fi = detector.detect(p.image_i), fj = detector.detect(p.image_j);
  const PairMatches b = match_pair(fi, fj, p.camera, FeatureOptions());
  EXPECT_EQ(a.stats.keypoints_i, b.stats.keypoints_i);
  EXPECT_EQ(a.stats.inliers, b.stats.inliers);
  EXPECT_GT(a.stats.inliers, 0);
}

TEST(PairMatching, TexturelessPairIsRejectedWithoutError) {
  const ImageF flat(256, 192, 0.4f);
  BriskDetector detector;
  const PairMatches m = match_pair(flat, flat, test::rendered_pair().camera, detector, FeatureOptions());
  EXPECT_FALSE(m.geometry.valid);
  EXPECT_EQ(m.stats.keypoints_i, 0);
  EXPECT_TRUE(m.pairs.empty());
}

/// Records every field an options struct visits.
class CollectingVisitor : public OptionsVisitor {
 public:
  std::vector<std::string> names;
  void field(const char* n, bool&, const char*) override { names.push_back(prefix_ + n); }
  void field(const char* n, int&, const char*) override { names.push_back(prefix_ + n); }
  void field(const char* n, double&, const char*) override { names.push_back(prefix_ + n); }
  void field(const char* n, std::string&, const char*) override { names.push_back(prefix_ + n); }

 protected:
  void begin_section(const char* n, const char*) override { prefix_ = std::string(n) + "."; }
  void end_section() override { prefix_.clear(); }

 private:
  std::string prefix_;
};

TEST(FeatureOptions, VisitListsEveryField) {
  FeatureOptions o;
  CollectingVisitor v;
  o.visit(v);
  const std::set<std::string> names(v.names.begin(), v.names.end());
  EXPECT_EQ(names.size(), v.names.size()) << "no field twice";
  for (const char* n : {"keypoints.threshold", "keypoints.octaves", "keypoints.max_keypoints", "keypoints.grid_cols",
                        "matching.cross_check", "matching.ratio", "matching.max_distance", "verification.method",
                        "verification.threshold", "verification.confidence", "verification.min_inliers"})
    EXPECT_TRUE(names.count(n)) << n;
}

}  // namespace
}  // namespace df
