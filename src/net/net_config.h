#pragma once
// The network's configuration (DESIGN.md section 4): architecture sizes, the input size and the
// intrinsics the network was trained at, the average depth `a` of the proximity parameterisation
// p = a / (a + d), the code size and the number of output pyramid levels. Saved as JSON next to
// the weights; the only place `a` is defined.
#include <string>
#include <vector>

#include "core/options.h"
#include "core/pinhole_camera.h"
#include "core/proximity.h"

namespace df::net {

struct NetConfig {
  int width = 256;         ///< input width [pixels]
  int height = 192;        ///< input height [pixels]
  double fx = 0, fy = 0;   ///< intrinsics the network was trained at [pixels]; 0 = not set yet
  double cx = 0, cy = 0;   ///< principal point [pixels]
  double avg_depth = 2.0;  ///< `a` of p = a / (a + d) [m]
  int code_size = 32;      ///< length of the depth code
  int levels = 3;          ///< proximity outputs at 256×192, 128×96, 64×48
  /// Feature U-Net encoder widths, one per stride-2 stage (1/2 ... 1/32 resolution).
  std::vector<int> feature_channels = {16, 24, 32, 48, 64};
  /// Decoder (code path) widths at 1/32, 1/16, 1/8 resolution. The code path ends at 1/8; the
  /// output levels 1/4, 1/2 and 1 come from image-guided convex upsampling (linear in the code).
  std::vector<int> decoder_channels = {32, 32, 16};
  int encoder_channels = 32;  ///< widths of the depth encoder and code predictor convolutions

  /// The camera of level `level` (level 0 = width × height).
  PinholeCamera camera(int level = 0) const;
  double to_proximity(double depth_m) const { return depth_to_proximity(depth_m, avg_depth); }
  /// Depth [m] of a proximity; 0 (invalid) outside (0, 1).
  double to_depth(double p) const { return valid_proximity(p) ? proximity_to_depth(p, avg_depth) : 0.0; }

  /// Throws InputError naming `what` (usually the file) when a size is impossible.
  void validate(const std::string& what) const;
};

/// Reads / writes the JSON config; errors are InputErrors naming the file and the field.
NetConfig load_net_config(const std::string& path);
void save_net_config(const NetConfig& config, const std::string& path);

}  // namespace df::net
