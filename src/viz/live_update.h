#pragma once
// What a running system hands the live viewer at one moment (plain data, no slam types: src/viz
// does not depend on src/slam; apps/live_view.cpp fills it from the System). The publisher
// (live_publisher.h) turns it into resources of the viewer's store.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/se3.h"

namespace df {

enum class LiveFrameState { kTracked, kLost, kRelocalised, kKeyframe, kOneWay };
/// "tracked", "lost", "relocalised", "keyframe", "one_way" (as the page shows them).
const char* to_string(LiveFrameState state);

/// A keyframe's pose now, and the version of its depth (the snapshot version it was decoded at).
struct LiveKeyframe {
  int id = 0;
  std::uint64_t version = 0;
  SE3d T_wk;
};

/// A keyframe's points in its own camera frame [m] (so that a pose change moves them without
/// resending them), with their colours.
struct LiveCloud {
  std::vector<float> xyz;         ///< x, y, z per point
  std::vector<std::uint8_t> rgb;  ///< r, g, b per point
  std::size_t size() const { return xyz.size() / 3; }
};

/// A processed frame. Its world pose is T_wk(keyframe) · T_kc: the page follows every later move
/// of the keyframe, so a frame is sent once. Lost frames have keyframe −1 and no position.
struct LiveFrame {
  int id = 0;
  double timestamp = 0;
  int keyframe = -1;
  Eigen::Vector3d t_kc = Eigen::Vector3d::Zero();
  LiveFrameState state = LiveFrameState::kTracked;
};

struct LiveEdge {
  int i = 0, j = 0;  ///< keyframe ids
  std::string kind;  ///< "photometric", "reprojection", "geometric", "loop"
};

struct LiveUpdate {
  PinholeCamera camera;                  ///< the system's (network) camera: the frustums' field of view
  nlohmann::json numbers;                ///< counts and rates, shown as a table (key → number or null)
  nlohmann::json stages;                 ///< {stage: {median, p95, count}} [ms]
  std::vector<LiveKeyframe> keyframes;   ///< every keyframe, by id
  std::map<int, LiveCloud> clouds;       ///< only the keyframes whose depth changed since they were last sent
  std::vector<LiveFrame> new_frames;     ///< frames processed since the last update
  std::optional<std::vector<LiveEdge>> edges;  ///< nullopt: not readable now (a mapping thread owns them)
  std::optional<ImageRgb8> current_frame;      ///< the frame just processed (input colour)
  int current_frame_id = -1;
  LiveFrameState current_state = LiveFrameState::kTracked;
  int depth_keyframe = -1;               ///< the keyframe `depth` and `sigma` belong to
  std::optional<ImageF> depth;           ///< [m], 0 = none: the newest keyframe's decoded depth
  std::optional<ImageF> sigma;           ///< [m], its σ, when known (see apps/live_view.h)
  /// [m] the ground truth's positions up to the newest frame, mapped into the estimate's world
  /// frame by the ATE's Sim(3) alignment of this moment (empty without ground truth, or before
  /// enough frames pair up to align). Sent whole each update: the alignment moves all of it.
  std::vector<Eigen::Vector3d> groundtruth;
  std::string phase = "running";         ///< "running", "finished"
};

}  // namespace df
