#include "slam/map_state.h"

#include "slam/keyframe_cloud.h"

namespace df {

Trajectory map_trajectory(const MapState& map) {
  Trajectory t;
  for (const FrameRecord& r : map.records) {
    if (r.lost || r.keyframe < 0) continue;
    t.push_back({r.timestamp, map.keyframes.at(r.keyframe).T_wk * r.T_kc});
  }
  return t;
}

Trajectory map_keyframe_trajectory(const MapState& map) {
  Trajectory t;
  for (const SavedKeyframe& k : map.keyframes) t.push_back({k.timestamp, k.T_wk});
  return t;
}

Keyframe saved_keyframe_network(const MapState& map, const SavedKeyframe& k) {
  return make_keyframe(k.pyramid, map.camera, k.network, map.avg_depth, map.code_size);
}

PointCloud map_point_cloud(const MapState& map, const OutputOptions& options) {
  PointCloud cloud;
  for (const SavedKeyframe& k : map.keyframes) {
    const Keyframe net = saved_keyframe_network(map, k);
    const ImageF depth = net.depth_image(0, k.code);
    const ImageF sigma = depth_sigma_image(net, k.code, k.code_covariance);
    add_keyframe_points(cloud, net.level(0).camera, depth, sigma, k.colour, k.T_wk, options);
  }
  return cloud;
}

}  // namespace df
