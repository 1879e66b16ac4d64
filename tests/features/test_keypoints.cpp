// BRISK detection: counts and spread on real and rendered frames, bucketing, textureless input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "feature_test_data.h"
#include "features/keypoints.h"

namespace df {
namespace {

/// Keypoints per image quadrant (top-left, top-right, bottom-left, bottom-right).
std::array<int, 4> quadrant_counts(const FrameFeatures& f, int width, int height) {
  std::array<int, 4> q{};
  for (const Keypoint& kp : f.keypoints) {
    const int right = kp.pixel.x() + 0.5f >= width / 2.0f, bottom = kp.pixel.y() + 0.5f >= height / 2.0f;
    ++q[static_cast<std::size_t>(2 * bottom + right)];
  }
  return q;
}

void expect_well_formed(const FrameFeatures& f, const ImageF& img) {
  ASSERT_EQ(f.descriptors.size(), f.size());
  EXPECT_EQ(f.descriptors.bytes(), 64);
  for (std::size_t k = 0; k < f.keypoints.size(); ++k) {
    const Keypoint& kp = f.keypoints[k];
    EXPECT_TRUE(kp.pixel.x() >= -0.5f && kp.pixel.y() >= -0.5f && kp.pixel.x() < img.width() - 0.5f &&
                kp.pixel.y() < img.height() - 0.5f);
    EXPECT_GE(kp.octave, 0);
    if (k > 0) {
      EXPECT_LE(kp.response, f.keypoints[k - 1].response) << "strongest first";
    }
  }
}

void expect_spread(const FrameFeatures& f, int width, int height) {
  const std::array<int, 4> q = quadrant_counts(f, width, height);
  for (int k = 0; k < 4; ++k) EXPECT_GE(q[static_cast<std::size_t>(k)], f.size() / 10) << "quadrant " << k;
}

TEST(Keypoints, RealFrameHasAFewHundredSpreadOverTheImage) {
  if (!test::have_real_clip()) GTEST_SKIP() << "real clip not found at " << test::real_clip_path();
  const test::ViewPair p = test::real_pair(0, 20);
  BriskDetector detector;
  const FrameFeatures f = detector.detect(p.image_i);
  const std::array<int, 4> q = quadrant_counts(f, 256, 192);
  std::printf("fr1_xyz frame 0 at 256x192: %d keypoints (quadrants %d %d %d %d)\n", f.size(), q[0], q[1], q[2], q[3]);
  EXPECT_GE(f.size(), 200);
  EXPECT_LE(f.size(), KeypointOptions().max_keypoints);
  expect_well_formed(f, p.image_i);
  expect_spread(f, 256, 192);
}

TEST(Keypoints, RenderedFrameSpreadOverTheImage) {
  const test::ViewPair& p = test::rendered_pair();
  BriskDetector detector;
  const FrameFeatures f = detector.detect(p.image_i);
  const std::array<int, 4> q = quadrant_counts(f, 256, 192);
  std::printf("rendered office at 256x192: %d keypoints (quadrants %d %d %d %d)\n", f.size(), q[0], q[1], q[2], q[3]);
  EXPECT_GE(f.size(), 100);
  expect_well_formed(f, p.image_i);
  for (int k = 0; k < 4; ++k) EXPECT_GT(q[static_cast<std::size_t>(k)], 0) << "quadrant " << k;
}

TEST(Keypoints, DetectionIsDeterministic) {
  const test::ViewPair& p = test::rendered_pair();
  BriskDetector d1, d2;
  const FrameFeatures a = d1.detect(p.image_i), b = d2.detect(p.image_i), c = d1.detect(p.image_i);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (int k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.keypoints[static_cast<std::size_t>(k)].pixel, b.keypoints[static_cast<std::size_t>(k)].pixel);
    EXPECT_EQ(0, std::memcmp(a.descriptors.row(k), c.descriptors.row(k), 64));
  }
}

TEST(Keypoints, ShiftedImageShiftsKeypoints) {
  // The same content 12 columns further right is detected 12 pixels right: a multiple of 6, so that
  // every BRISK layer (downsampled by 1.5, 2 and 3) shifts by whole pixels. Sub-pixel refinement at
  // the coarse octaves is not exactly shift-equivariant in OpenCV (up to ~0.2 pixel), hence the
  // tolerance.
  const ImageF& src = test::rendered_pair().image_i;
  constexpr int kShift = 12;
  ImageF shifted(src.width(), src.height(), 0.5f);
  for (int y = 0; y < src.height(); ++y)
    for (int x = kShift; x < src.width(); ++x) shifted(x, y) = src(x - kShift, y);
  KeypointOptions o;
  o.max_keypoints = 100000;  // no bucketing, whose cells move with the shift
  // At the threshold alone: whether it is halved depends on the corner count, which the content
  // shifted out of the image and the flat border changes.
  o.min_threshold = o.threshold;
  BriskDetector detector(o);
  const FrameFeatures a = detector.detect(src), b = detector.detect(shifted);
  int found = 0, checked = 0;
  for (const Keypoint& ka : a.keypoints) {
    if (ka.pixel.x() < 40 || ka.pixel.x() > src.width() - 40 - kShift) continue;  // away from both borders
    ++checked;
    for (const Keypoint& kb : b.keypoints)
      if ((kb.pixel - ka.pixel - Eigen::Vector2f(kShift, 0)).norm() < 0.25f) {
        ++found;
        break;
      }
  }
  ASSERT_GT(checked, 50);
  EXPECT_GT(found, checked * 9 / 10);
}

TEST(Keypoints, ALowContrastImageIsDetectedAtALowerThreshold) {
  // The rendered frame at a fifth of its contrast: at the fixed threshold only a few corners pass;
  // the halving threshold finds enough to match again.
  const ImageF& src = test::rendered_pair().image_i;
  ImageF faint(src.width(), src.height());
  for (int y = 0; y < src.height(); ++y)
    for (int x = 0; x < src.width(); ++x) faint(x, y) = 0.5f + 0.2f * (src(x, y) - 0.5f);
  KeypointOptions fixed, adaptive_options;
  fixed.min_threshold = fixed.threshold;  // off
  EXPECT_EQ(adaptive_options.min_threshold, 8);  // the default halves down to 8
  BriskDetector adaptive_detector(adaptive_options), fixed_detector(fixed);
  const FrameFeatures at_fixed = fixed_detector.detect(faint), adaptive = adaptive_detector.detect(faint);
  std::printf("faint rendered frame: %d keypoints at the fixed threshold, %d with the halving one\n", at_fixed.size(),
              adaptive.size());
  EXPECT_LT(at_fixed.size(), 20);
  EXPECT_GE(adaptive.size(), 80);
  expect_well_formed(adaptive, faint);
  // Keyframe pairs match only the keypoints that pass the detection threshold.
  FrameFeatures subset;
  const FrameFeatures& strong = features_for_pairs(adaptive, adaptive_options, subset);
  EXPECT_LT(strong.size(), adaptive.size());
  for (const Keypoint& k : strong.keypoints) EXPECT_GE(k.response, float(adaptive_options.threshold));
  expect_well_formed(strong, faint);
  EXPECT_EQ(features_for_pairs(adaptive, fixed, subset).size(), adaptive.size());  // no lowered threshold: all
}

TEST(Keypoints, ATexturedFrameIsDetectedAtTheThresholdAlone) {
  // A real frame has hundreds of corners at the threshold: the halving never starts.
  if (!test::have_real_clip()) GTEST_SKIP() << "real clip not found at " << test::real_clip_path();
  const ImageF img = test::real_pair(0, 20).image_i;
  KeypointOptions fixed, adaptive_options;
  fixed.min_threshold = fixed.threshold;  // off
  BriskDetector adaptive_detector(adaptive_options), fixed_detector(fixed);
  const FrameFeatures a = adaptive_detector.detect(img), b = fixed_detector.detect(img);
  ASSERT_EQ(a.size(), b.size());
  for (int k = 0; k < a.size(); ++k)
    EXPECT_EQ(a.keypoints[static_cast<std::size_t>(k)].pixel, b.keypoints[static_cast<std::size_t>(k)].pixel);
}

TEST(Keypoints, TexturelessImageGivesNone) {
  BriskDetector detector;
  const FrameFeatures flat = detector.detect(ImageF(256, 192, 0.5f));
  EXPECT_EQ(flat.size(), 0);
  EXPECT_EQ(flat.descriptors.size(), 0);
  EXPECT_EQ(detector.detect(ImageF(256, 192, 0.0f)).size(), 0);
  EXPECT_EQ(detector.detect(ImageF()).size(), 0);
  EXPECT_EQ(detector.detect(ImageF(3, 2, 1.0f)).size(), 0);  // smaller than any pattern
}

TEST(Keypoints, BucketingKeepsTheStrongestPerCell) {
  // 2×1 grid over 100×50: 8 strong candidates on the left, 2 weak ones on the right, cap 6.
  std::vector<Keypoint> c;
  for (int k = 0; k < 8; ++k) c.push_back({Eigen::Vector2f(5 + k, 10), 100.0f + k, 0});
  c.push_back({Eigen::Vector2f(70, 10), 1, 0});
  c.push_back({Eigen::Vector2f(80, 10), 2, 0});
  KeypointOptions o;
  o.grid_cols = 2;
  o.grid_rows = 1;
  o.max_keypoints = 6;
  o.redistribute = false;
  // Per cell 3: the three strongest on the left (7, 6, 5), both on the right (9 then 8).
  EXPECT_EQ(bucket_keypoints(c, 100, 50, o), (std::vector<int>{7, 6, 5, 9, 8}));
  o.redistribute = true;  // the right cell's unused slot goes to the next strongest on the left
  EXPECT_EQ(bucket_keypoints(c, 100, 50, o), (std::vector<int>{7, 6, 5, 4, 9, 8}));
  o.max_keypoints = 20;  // under the cap: everything, strongest first
  EXPECT_EQ(bucket_keypoints(c, 100, 50, o).size(), 10u);
}

TEST(Keypoints, CapIsRespectedOnRealImages) {
  KeypointOptions o;
  o.max_keypoints = 50;
  BriskDetector detector(o);
  const FrameFeatures f = detector.detect(test::rendered_pair().image_i);
  EXPECT_LE(f.size(), 50);
  EXPECT_GE(f.size(), 40);  // a few may be dropped by the descriptor's border check
  expect_spread(f, 256, 192);
}

TEST(Keypoints, BadOptionsAreUsageErrors) {
  KeypointOptions o;
  o.max_keypoints = 0;
  EXPECT_THROW(BriskDetector{o}, UsageError);
  o = KeypointOptions();
  o.grid_cols = 0;
  EXPECT_THROW(BriskDetector{o}, UsageError);
  o = KeypointOptions();
  o.min_threshold = 0;
  EXPECT_THROW(BriskDetector{o}, UsageError);
}

}  // namespace
}  // namespace df
