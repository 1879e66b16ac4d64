#include "net/model.h"

namespace df::net {

DepthCodeModelImpl::DepthCodeModelImpl(const NetConfig& c) : config(c) {
  features = register_module("features", FeatureNet(c));
  encoder = register_module("encoder", DepthEncoder(c));
  decoder = register_module("decoder", DepthDecoder(c));
  predictor = register_module("predictor", CodePredictor(c));
}

}  // namespace df::net
