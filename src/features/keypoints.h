#pragma once
// BRISK keypoints and descriptors (Leutenegger et al., ICCV 2011) on the system's grayscale float
// images: BRISK's corner test (OpenCV's AGAST, OAST 9-16) on each layer of BRISK's scale space,
// spread over the image by grid bucketing, then oriented and described by cv::BRISK. (cv::BRISK's
// own detector also orients every candidate, which costs as much as describing it; most are then
// dropped by bucketing.) It does not refine positions below the pixel or across scales as
// cv::BRISK's detector does. OpenCV stays in the .cpp file.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/image.h"
#include "features/descriptors.h"
#include "features/feature_options.h"

namespace df {

struct Keypoint {
  /// [pixels] position at level 0 of the image it was detected in; (0, 0) is the centre of the
  /// top-left pixel (DESIGN.md section 3), as OpenCV's keypoints.
  Eigen::Vector2f pixel = Eigen::Vector2f::Zero();
  float response = 0;  ///< detector score (AGAST, refined over scale); larger is stronger
  int octave = 0;      ///< scale-space layer it was found in: 0, 1, 2, 3 … at scales 1, 1.5, 2, 3 …
};

/// Keypoints and their descriptors, row k of `descriptors` describing keypoints[k].
struct FrameFeatures {
  std::vector<Keypoint> keypoints;
  Descriptors descriptors{kBriskDescriptorBytes};

  static constexpr int kBriskDescriptorBytes = 64;
  int size() const { return static_cast<int>(keypoints.size()); }
};

/// Detects and describes BRISK keypoints. Keeps its cv::BRISK (whose sampling pattern is costly to
/// build) between frames; not thread-safe: use one detector per thread.
class BriskDetector {
 public:
  /// Throws UsageError for options out of range.
  explicit BriskDetector(const KeypointOptions& options = KeypointOptions());
  ~BriskDetector();
  BriskDetector(BriskDetector&&) noexcept;
  BriskDetector& operator=(BriskDetector&&) noexcept;

  /// Keypoints of a grayscale image in [0, 1] (values outside are clamped when converted to 8 bits),
  /// bucketed (KeypointOptions), strongest first, with their descriptors. None lies closer to the
  /// border than BRISK's pattern allows (20 pixels at scale 1). An image without texture
  /// gives no keypoints, and so does an image too small for the pattern (under ~41 pixels a side).
  FrameFeatures detect(const ImageF& gray);

  const KeypointOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What keyframe pairs match (KeypointOptions::pairs_at_threshold): with a lowered threshold, the
/// keypoints whose corner score passes the detection threshold, written to `subset` and returned;
/// otherwise `features` itself (no copy).
const FrameFeatures& features_for_pairs(const FrameFeatures& features, const KeypointOptions& options,
                                        FrameFeatures& subset);

/// Sets OpenCV's thread pool, which is process-wide: the program calls it once at start
/// (apps/thread_budget.cpp), never a constructor.
void set_opencv_threads(int threads);

/// Indices into `candidates` of those that grid bucketing keeps: each of the
/// grid_cols × grid_rows cells of a width × height image keeps its strongest
/// ceil(max_keypoints / cells), then (with `redistribute`) the strongest of the rest fill what is
/// left of max_keypoints. Returned strongest first; ties broken by index, so it is deterministic.
std::vector<int> bucket_keypoints(const std::vector<Keypoint>& candidates, int width, int height,
                                  const KeypointOptions& options);

}  // namespace df
