#include "slam/map_keyframe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "track/keyframe_pyramid.h"

namespace df {

double median_depth(const ImageF& depth) {
  std::vector<float> v;
  v.reserve(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i)
    if (depth.data()[i] > 0 && std::isfinite(depth.data()[i])) v.push_back(depth.data()[i]);
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

MapKeyframe::MapKeyframe(int id, std::shared_ptr<const SlamFrame> frame, std::shared_ptr<const Keyframe> network,
                         Eigen::VectorXd predicted_code, FrameFeatures features)
    : id_(id),
      frame_(std::move(frame)),
      network_(std::move(network)),
      predicted_code_(std::move(predicted_code)),
      features_(std::move(features)) {}

std::shared_ptr<const TrackingSnapshot> MapKeyframe::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

void MapKeyframe::publish(const SE3d& T_wk, const Eigen::VectorXd& code, int levels) {
  auto s = std::make_shared<TrackingSnapshot>();
  s->T_wk = T_wk;
  s->code = code;
  const ImageF depth = network_->depth_image(0, code);
  s->median_depth = median_depth(depth);
  const int n = std::min<int>(levels, int(frame_->pyramid.size()));
  s->problem = std::make_shared<const TrackingProblem>(
      make_tracking_problem(make_keyframe_pyramid(frame_->gray(), depth, network_->level(0).camera, n, T_wk)));
  std::lock_guard<std::mutex> lock(mutex_);
  s->version = ++version_;
  snapshot_ = std::move(s);
}

void MapKeyframe::publish_pose(const SE3d& T_wk) {
  const std::shared_ptr<const TrackingSnapshot> current = snapshot();
  if (!current) throw std::logic_error("MapKeyframe::publish_pose: no snapshot to move (publish one first)");
  auto s = std::make_shared<TrackingSnapshot>(*current);
  s->T_wk = T_wk;
  auto problem = std::make_shared<TrackingProblem>(*current->problem);
  problem->T_wk = T_wk;
  s->problem = std::move(problem);
  std::lock_guard<std::mutex> lock(mutex_);
  s->version = ++version_;
  snapshot_ = std::move(s);
}

}  // namespace df
