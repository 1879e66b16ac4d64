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

std::shared_ptr<TrackingSnapshot> MapKeyframe::build(const SE3d& T_wk, const Eigen::VectorXd& code, int levels) const {
  auto s = std::make_shared<TrackingSnapshot>();
  s->T_wk = T_wk;
  s->code = code;
  const ImageF depth = network_->depth_image(0, code);
  s->median_depth = median_depth(depth);
  const int n = std::min<int>(levels, int(frame_->pyramid.size()));
  s->problem = std::make_shared<const TrackingProblem>(
      make_tracking_problem(make_keyframe_pyramid(frame_->gray(), depth, network_->level(0).camera, n, T_wk)));
  return s;
}

void MapKeyframe::publish(const SE3d& T_wk, const Eigen::VectorXd& code, int levels) {
  auto s = build(T_wk, code, levels);
  std::lock_guard<std::mutex> lock(mutex_);
  s->version = ++version_;
  snapshot_ = std::move(s);
  deferred_.reset();  // the newest code is built
}

void MapKeyframe::defer_rebuild(const Eigen::VectorXd& code, int levels) {
  std::lock_guard<std::mutex> lock(mutex_);
  deferred_ = Deferred{code, levels, ++deferred_serial_};
}

bool MapKeyframe::rebuild_deferred() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return deferred_.has_value();
}

std::shared_ptr<const TrackingSnapshot> MapKeyframe::current_snapshot() {
  std::optional<Deferred> todo;
  std::shared_ptr<const TrackingSnapshot> base;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!deferred_ || !snapshot_) return snapshot_;
    todo = deferred_;
    base = snapshot_;
  }
  auto s = build(base->T_wk, todo->code, todo->levels);
  std::lock_guard<std::mutex> lock(mutex_);
  // Meanwhile the mapper may have published a snapshot or deferred a newer code: then this build
  // is not the newest, and the caller gets the current snapshot instead.
  if (snapshot_ == base && deferred_ && deferred_->serial == todo->serial) {
    s->version = ++version_;
    snapshot_ = std::move(s);
    deferred_.reset();
  }
  return snapshot_;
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
