#include "apps/thread_budget.h"

#include "features/keypoints.h"
#include "net/depth_net.h"

namespace df::app {

void apply_thread_budget(const Config& config) {
  net::set_torch_threads(config.net.threads);
  set_opencv_threads(config.features.opencv_threads);
}

}  // namespace df::app
