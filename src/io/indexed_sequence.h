#pragma once
// A Sequence over image files listed up front (every dataset on disk). The readers build the
// frame list and calibration; this class loads frames on demand and checks each image against the
// calibration, so that a frame of the wrong size is an error rather than a silently wrong camera.
#include <vector>

#include "io/sequence.h"

namespace df {

class IndexedSequence : public Sequence {
 public:
  /// `frames` in time order with index = position; `depth_units_per_metre` converts the 16-bit
  /// depth images (TUM 5000, ScanNet 1000).
  IndexedSequence(DatasetKind kind, std::string source, Calibration calibration, std::vector<FrameInfo> frames,
                  double depth_units_per_metre);

  DatasetKind kind() const override { return kind_; }
  const std::string& source() const override { return source_; }
  const Calibration& calibration() const override { return calibration_; }
  bool is_live() const override { return false; }
  bool is_indexed() const override { return true; }
  std::size_t size() const override { return frames_.size(); }
  const FrameInfo& info(std::size_t i) const override;
  Frame load(std::size_t i) const override;
  Frame load_colour(std::size_t i) const override;
  std::optional<Frame> next() override;

 private:
  DatasetKind kind_;
  std::string source_;
  Calibration calibration_;
  std::vector<FrameInfo> frames_;
  double depth_units_per_metre_;
  std::size_t cursor_ = 0;  ///< next() position
};

/// Throws InputError naming `file` unless the image is width × height of `camera`.
void check_image_size(int width, int height, const CameraModel& camera, const std::string& file,
                      const std::string& what);

}  // namespace df
