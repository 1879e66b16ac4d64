#pragma once
// A coloured point cloud, as the system fuses it from keyframe depth maps.
#include <Eigen/Core>
#include <vector>

#include "core/image.h"

namespace df {

struct PointCloud {
  std::vector<Eigen::Vector3f> positions;  ///< [m], in the world frame
  std::vector<Rgb8> colours;               ///< empty, or one per position
  std::vector<Eigen::Vector3f> normals;    ///< empty, or one unit normal per position
  /// Empty, or one per position: a confidence in [0, 1] (the system's: from the depth's σ),
  /// written as the PLY vertex property `quality` that MeshLab shows and filters by.
  std::vector<float> confidence;

  std::size_t size() const { return positions.size(); }
  bool has_colours() const { return !colours.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_confidence() const { return !confidence.empty(); }
};

}  // namespace df
