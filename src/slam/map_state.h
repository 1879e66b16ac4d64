#pragma once
// Everything a saved map holds (what `dfslam run --save-map` writes and `--load-map` starts from;
// the byte format is slam/map_file.h). A map is taken from a finished System (System::export_map)
// and given to a new one before its first frame (System::load_map).
//
// Frames and units: poses are T_wc / T_wk (camera or keyframe to world) [m]; T_kc is a frame's
// pose relative to the keyframe it was tracked against; images are at the network camera's
// resolution (pixels; (0, 0) the centre of the top-left pixel). Codes are in code units, the
// code covariance in code units².
//
// What is saved is what is needed to rebuild the map *exactly*, not an approximation: the
// network's outputs (P0, J, log b per level) as floats, the frame's grayscale pyramid, the
// rectified colour image, the BRISK features, and the estimate as doubles. Factors are not
// serialised one by one: each keyframe pair's factors are rebuilt by the GraphBuilder from the
// pair's edge (at level 0, as the map is converged when it is saved), while the linear priors of
// marginalised one-way frames, which no builder can rebuild, are saved verbatim.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/se3.h"
#include "factors/keyframe.h"
#include "features/keypoints.h"
#include "graph/linear_factor.h"
#include "graph/values.h"
#include "io/point_cloud.h"
#include "slam/slam_options.h"
#include "slam/system.h"

namespace df {

/// One keyframe of a saved map.
struct SavedKeyframe {
  int id = 0;            ///< its index in the map (0, 1, 2, … in order)
  int frame_id = 0;      ///< the input frame it was made from
  double timestamp = 0;  ///< [s]
  ImageRgb8 colour;                  ///< rectified colour image at the network camera's size
  std::vector<ImageF> pyramid;       ///< grayscale [0, 1], the frame's pyramid (System::frame_levels levels)
  std::vector<ProximityLevel> network;  ///< the network's P0, J, log b per network level
  Eigen::VectorXd predicted_code;    ///< c0 of the network
  SE3d T_wk;                         ///< the keyframe's pose [m] at the saved estimate
  Eigen::VectorXd code;              ///< its code at the saved estimate
  Eigen::MatrixXd code_covariance;   ///< marginal covariance of the code at the saved estimate
  FrameFeatures features;            ///< BRISK keypoints and descriptors (empty without reprojection factors)
};

/// A keyframe pair of the graph and the factors between them (both directions each).
struct SavedPair {
  int i = 0, j = 0;  ///< keyframe ids, i < j
  bool reprojection = false, geometric = false;  ///< photometric factors connect every pair
  bool loop = false;  ///< added by loop closure
};

/// A linear prior left by marginalising one-way frames (graph/linear_prior_factor.h).
struct SavedPrior {
  LinearFactor linear;        ///< over keyframe poses and codes
  Values linearization_points;  ///< x̄ of each of its keys
};

struct MapState {
  // Identity: a map is only used with the network and camera it was made with.
  std::uint64_t model_hash = 0;  ///< FNV-1a of the model folder's files (map_file.h model_folder_hash); 0: unknown
  PinholeCamera camera;          ///< the network camera (level 0), i.e. the system's camera
  double avg_depth = 0;          ///< the network's `a` [m]
  int code_size = 0;
  int network_levels = 0;        ///< levels of P0 / J / log b
  std::string factors;           ///< slam.mapping.factors the map was made with (pho, pho+rep, …)
  SE3d gauge_pose;               ///< mean of the pose prior on keyframe 0 (fixes the gauge)

  std::vector<SavedKeyframe> keyframes;
  std::vector<FrameRecord> records;  ///< every frame's record in input order (keyframe + T_kc)
  std::vector<SavedPair> pairs;
  std::vector<SavedPrior> priors;
};

/// The pose of every tracked frame of the map: T_wk of its keyframe · T_kc, in record order.
Trajectory map_trajectory(const MapState& map);
/// The keyframe poses of the map, with their keyframes' timestamps.
Trajectory map_keyframe_trajectory(const MapState& map);
/// The factors' view of a saved keyframe (the images' gradients computed, as System does).
Keyframe saved_keyframe_network(const MapState& map, const SavedKeyframe& keyframe);
/// The fused cloud of the map's keyframes, as `dfslam run` writes it into map.ply (slam/keyframe_cloud.h).
PointCloud map_point_cloud(const MapState& map, const OutputOptions& options);

}  // namespace df
