#pragma once
// A frame as the system sees it (DESIGN.md section 6): the input image rectified onto the network
// camera, as grayscale [0, 1] and its pyramid, built once by the FramePipeline and then shared
// read-only between the tracker and the mapper (hold it by shared_ptr<const Frame>).
//
// The network camera is the one the network was trained at (NetConfig::camera), the single source
// of the system's intrinsics and image size; the pyramid has the tracker's levels.
#include <memory>
#include <vector>

#include "core/camera_model.h"
#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/rectifier.h"

namespace df {

struct SlamFrame {
  int id = 0;              ///< position in the input stream (0-based, skipped frames included)
  double timestamp = 0;    ///< [s]
  ImageRgb8 colour;        ///< rectified colour (outputs and the point cloud's colours)
  std::vector<ImageF> pyramid;  ///< grayscale [0, 1]; level 0 = network resolution
  const ImageF& gray() const { return pyramid.front(); }
};

class FramePipeline {
 public:
  /// `input`: the source camera; `network_camera`: level 0 of the system (NetConfig::camera(0)).
  /// Throws InputError naming `source` when the input camera cannot cover the network camera's
  /// field of view well enough (under half of the network image would come from the input).
  FramePipeline(const CameraModel& input, const PinholeCamera& network_camera, int levels,
                const std::string& source = "the input");

  const PinholeCamera& camera() const { return rectifier_.target(); }
  int levels() const { return levels_; }
  /// Rectified frame; `colour` must be of the input camera's size (InputError naming `what` if not).
  std::shared_ptr<const SlamFrame> process(int id, double timestamp, const ImageRgb8& colour,
                                           const std::string& what) const;
  /// Sensor depth [m] rectified onto the network camera (nearest neighbour), for evaluation only.
  ImageF depth(const ImageF& sensor_depth, const CameraModel& depth_camera) const;

 private:
  Rectifier rectifier_;
  int levels_;
};

}  // namespace df
