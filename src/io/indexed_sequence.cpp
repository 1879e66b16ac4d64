#include "io/indexed_sequence.h"

#include <stdexcept>

#include "core/error.h"
#include "io/depth_png.h"
#include "io/image_file.h"

namespace df {

IndexedSequence::IndexedSequence(DatasetKind kind, std::string source, Calibration calibration,
                                 std::vector<FrameInfo> frames, double depth_units_per_metre)
    : kind_(kind),
      source_(std::move(source)),
      calibration_(std::move(calibration)),
      frames_(std::move(frames)),
      depth_units_per_metre_(depth_units_per_metre) {
  for (std::size_t i = 0; i < frames_.size(); ++i) frames_[i].index = static_cast<int>(i);
}

const FrameInfo& IndexedSequence::info(std::size_t i) const {
  if (i >= frames_.size())
    throw std::out_of_range("frame " + std::to_string(i) + " of a sequence of " + std::to_string(frames_.size()));
  return frames_[i];
}

Frame IndexedSequence::load_colour(std::size_t i) const {
  const FrameInfo& fi = info(i);
  Frame f;
  f.index = fi.index;
  f.timestamp = fi.timestamp;
  f.T_wc = fi.T_wc;
  f.colour = read_colour_image(fi.colour_path);
  check_image_size(f.colour.width(), f.colour.height(), calibration_.colour, fi.colour_path, "colour image");
  return f;
}

Frame IndexedSequence::load(std::size_t i) const {
  Frame f = load_colour(i);
  const FrameInfo& fi = info(i);
  if (fi.has_depth()) {
    f.depth = read_depth_png(fi.depth_path, depth_units_per_metre_);
    check_image_size(f.depth->width(), f.depth->height(), calibration_.depth_camera(), fi.depth_path, "depth image");
  }
  return f;
}

std::optional<Frame> IndexedSequence::next() {
  if (cursor_ >= frames_.size()) return std::nullopt;
  return load(cursor_++);
}

void check_image_size(int width, int height, const CameraModel& camera, const std::string& file,
                      const std::string& what) {
  if (width != camera.pinhole.width || height != camera.pinhole.height)
    throw InputError(file, what + " is " + std::to_string(width) + "x" + std::to_string(height) +
                               " but the calibration is for " + std::to_string(camera.pinhole.width) + "x" +
                               std::to_string(camera.pinhole.height));
}

}  // namespace df
