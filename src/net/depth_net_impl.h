#pragma once
// DepthNet's implementation and the weight-file I/O (internal, includes torch).
#include "net/depth_net.h"
#include "net/model.h"

namespace df::net {

struct DepthNet::Impl {
  NetConfig config;
  DepthCodeModel model{nullptr};
  int threads = 1;  ///< threads of the hand-written loops (the upsampling)
};

/// torch::save of the module into `path` (via a temporary file and rename).
void save_weights(DepthCodeModel& model, const std::string& path);
/// torch::load into `model`; InputError naming the file when it is missing, truncated or of
/// another architecture.
void load_weights(DepthCodeModel& model, const std::string& path);
/// Image → 1×1×H×W tensor; InputError when the size is not the network's.
torch::Tensor image_to_tensor(const ImageF& img, const NetConfig& c);
ImageF tensor_to_image(const torch::Tensor& t);  ///< 1×1×h×w (or h×w) float

}  // namespace df::net
