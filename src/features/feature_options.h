#pragma once
// Every tunable of the sparse feature front end (DESIGN.md section 3): BRISK detection with grid
// bucketing, Hamming matching, essential-matrix RANSAC. Defaults are chosen for the network
// resolution (256×192 grayscale) and measured on TUM fr1/xyz and rendered scenes (docs/features.md).
#include <string>

#include "core/options.h"

namespace df {

struct KeypointOptions {
  /// AGAST (OAST 9-16) corner threshold on 8-bit intensities, as cv::BRISK's. 30 (OpenCV's default)
  /// still leaves 600–900 candidates on a TUM fr1/xyz frame at 256×192, more than the cap keeps;
  /// lower thresholds only add weak corners (fewer inliers per keypoint, docs/features.md).
  int threshold = 30;
  /// Low-contrast images: when fewer than min_candidates corners pass `threshold`, detection runs
  /// again at half the threshold, and so on down to min_threshold (min_threshold ≥ threshold: off).
  /// Rendered rooms at 256×192 gave keyframes 3–22 keypoints at 30, too few to match a loop that
  /// had come back to within 0.1 m and 6° of its start. 8, with loop edges that widen with the
  /// views' distance (LoopClosureOptions::sigma_per_baseline), since 2026-12-22: the two 600-frame
  /// office loops 33.1 → 24.4 and 36.8 → 25.8 mm, and on six loops generated afterwards with new
  /// seeds 89.2 → 78.4 mm summed (one of them worse, 37.9 → 43.8 mm; docs/slam.md, "Low-contrast
  /// keyframes and widening loop edges by default"). Textured frames (TUM fr1/xyz: 600–900
  /// candidates) are detected once.
  int min_candidates = 150;
  int min_threshold = 8;
  /// With a lowered threshold, the keyframe pairs' reprojection factors match only the keypoints
  /// whose corner score passes `threshold` (the repeatable corners those factors were tuned on);
  /// the weaker ones serve place recognition and loop verification. Matching all of them made
  /// little difference on the generated loops (docs/features.md).
  bool pairs_at_threshold = true;
  /// BRISK scale-space octaves: layers at scales 1, 1.5, 2, 3, … (2 octaves: 4 layers, down to
  /// 85×64). 0: the single full-resolution layer, with which the widest fr1/xyz pair (frames
  /// 0–36) failed; a third octave (scales 4, 6) has almost no room inside BRISK's border (56
  /// pixels already at scale 3).
  int octaves = 2;
  /// Scale of BRISK's sampling pattern (1: OpenCV's). cv::BRISK describes only keypoints whose
  /// pattern fits: at 1 that is 20 pixels from the border at scale 1 and 39 at scale 2. 0.75 (a
  /// 15-pixel border) matched worse on fr1/xyz.
  double pattern_scale = 1.0;
  /// [pixels × layer scale] Keypoints closer than this to a stronger one (on any layer, radius
  /// scaled by the larger layer scale) are dropped: the same corner found on two layers. Off: at 2
  /// it cost a third of the inliers on wide baselines, where the coarse duplicate is the one that
  /// matches.
  double min_separation = 0.0;
  /// Bucketing grid: keypoints are kept per cell so that matches cover the whole image rather than
  /// the most textured corner (RANSAC and the reprojection factor are better conditioned that way).
  int grid_cols = 8;  ///< 32-pixel cells at 256 wide
  int grid_rows = 6;  ///< 32-pixel cells at 192 high
  /// Cap on the keypoints kept per frame. Describing costs ~6 µs a keypoint and matching is
  /// quadratic, so 300 is what fits the 10 ms pair budget on this machine (500 gives ~1.7× the
  /// inliers at ~1.5× the time). Each cell keeps its strongest ceil(max_keypoints / cells) first.
  int max_keypoints = 300;
  /// Give the budget that sparse cells leave unused to the strongest remaining keypoints anywhere.
  bool redistribute = true;

  void visit(OptionsVisitor& v) {
    v.field("threshold", threshold, "BRISK/AGAST detection threshold on 8-bit intensities", Range::between(1, 255));
    v.field("min_candidates", min_candidates, "fewer corners than this lower the threshold (halving)", Range::at_least(0));
    v.field("min_threshold", min_threshold, "lowest threshold the halving reaches (>= threshold: off)", Range::between(1, 255));
    v.field("pairs_at_threshold", pairs_at_threshold, "keyframe pairs match only keypoints passing threshold");
    v.field("octaves", octaves, "BRISK scale-space octaves (0: single scale)", Range::between(0, 8));
    v.field("pattern_scale", pattern_scale, "scale of the BRISK sampling pattern", Range::above(0));
    v.field("min_separation", min_separation, "suppression radius across layers [pixels x layer scale]", Range::at_least(0));
    v.field("grid_cols", grid_cols, "bucketing grid columns, >= 1", Range::between(1, 1024));
    v.field("grid_rows", grid_rows, "bucketing grid rows, >= 1", Range::between(1, 1024));
    v.field("max_keypoints", max_keypoints, "most keypoints kept per frame, >= 1", Range::between(1, 1000000));
    v.field("redistribute", redistribute, "give budget unused by sparse cells to the strongest other keypoints");
  }
};

struct MatcherOptions {
  /// Keep a match only when each descriptor is the other's nearest neighbour.
  bool cross_check = true;
  /// Lowe's ratio test: keep a match only when best < ratio × second best distance (1: off).
  /// Off by default: on top of cross-check, 0.8 cost up to a quarter of the RANSAC inliers on
  /// fr1/xyz and rendered pairs (repeated texture gives close second-best distances); RANSAC removes the rest.
  double ratio = 1.0;
  /// [bits of 512] Largest Hamming distance accepted; unrelated descriptors are ~256 apart. RANSAC
  /// inliers on fr1/xyz have median 40 (4 frames apart) to 70 (36 apart). 120 kept 4–18% more
  /// inliers but doubled the outlier share on the widest pair (45% of 71 matches against 21% of
  /// 42), and RANSAC's time grows steeply with it (9.3 ms against 1.8 there).
  int max_distance = 90;

  void visit(OptionsVisitor& v) {
    v.field("cross_check", cross_check, "mutual nearest neighbours only");
    v.field("ratio", ratio, "Lowe ratio test threshold, in (0, 1]; 1 disables it", Range::above_up_to(0, 1));
    v.field("max_distance", max_distance, "largest accepted Hamming distance [bits]", Range::between(0, 512));
  }
};

struct VerificationOptions {
  /// Robust estimator: "ransac" (OpenCV's classic RANSAC), "usac_default", "usac_accurate",
  /// "usac_magsac" (OpenCV's USAC framework), or "lmeds". USAC by default: deterministic (fixed
  /// seed, where classic RANSAC draws from OpenCV's global RNG), locally optimised, and as fast or
  /// faster on fr1/xyz pairs (bench_features and docs/features.md).
  std::string method = "usac_default";
  /// [pixels] Inlier threshold: the estimator's, and the Sampson distance to the model that decides
  /// the returned inliers.
  double threshold = 1.0;
  /// RANSAC confidence that the returned model is outlier-free.
  double confidence = 0.999;
  /// RANSAC iteration cap.
  int max_iterations = 1000;
  /// Fewer inliers than this: the pair is rejected (no inliers, no pose). At least 5 (five-point).
  int min_inliers = 15;
  /// recoverPose's cheirality test drops triangulated points further than this many baselines;
  /// OpenCV's default (50) discards most points at a 1 cm baseline and 1–2 m depth, so it is raised.
  double max_depth_in_baselines = 1e4;

  void visit(OptionsVisitor& v) {
    v.field("method", method, "robust estimator: ransac, usac_default, usac_accurate, usac_magsac or lmeds");
    v.field("threshold", threshold, "RANSAC inlier threshold [pixels]", Range::above(0));
    v.field("confidence", confidence, "RANSAC confidence, in (0, 1)", Range::open(0, 1));
    v.field("max_iterations", max_iterations, "RANSAC iteration cap", Range::between(1, 10000000));
    v.field("min_inliers", min_inliers, "fewest inliers for a verified pair, >= 5", Range::at_least(5));
    v.field("max_depth_in_baselines", max_depth_in_baselines,
            "cheirality test: triangulated points further than this (in baselines) are not counted", Range::above(0));
  }
};

/// The `features` section of the configuration.
struct FeatureOptions {
  KeypointOptions keypoints;
  MatcherOptions matching;
  VerificationOptions verification;
  /// OpenCV's own thread pool (process-wide; set once at start, set_opencv_threads). 1: the
  /// system's two threads (tracking, mapping) already fill two cores, and OpenCV's pool on top
  /// only adds contention.
  int opencv_threads = 1;

  void visit(OptionsVisitor& v) {
    v.field("opencv_threads", opencv_threads, "OpenCV's thread pool (process-wide, set at start)", Range::threads());
    v.section("keypoints", keypoints, "BRISK detection and grid bucketing");
    v.section("matching", matching, "Hamming descriptor matching");
    v.section("verification", verification, "essential-matrix RANSAC");
  }
};

}  // namespace df
