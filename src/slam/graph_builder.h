#pragma once
// Connects keyframes and one-way frames in the factor graph with the selected factors (DESIGN.md
// sections 5, 6) and keeps the bookkeeping the solver does not: which factor id belongs to which
// pair and level, and the coarse-to-fine photometric schedule. Each keyframe pair (i, j) gets a
// photometric factor in both directions that starts at MappingOptions::coarsest_level and moves one
// level finer every steps_per_level mapping steps until finest_level (0 by default); reprojection
// factors (BRISK matches, both directions) and sparse geometric factors (both directions) are
// added once.
//
// The builder only prepares changes; the caller hands each Change to IncrementalSolver::update and
// then to commit(), which learns the ids the solver gave. Used by the system's mapper; it holds no
// solver and no thread.
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "factors/factor_options.h"
#include "features/feature_options.h"
#include "features/pair_matching.h"
#include "graph/incremental_solver.h"
#include "slam/map_keyframe.h"
#include "slam/slam_options.h"

namespace df {

class GeometricFactor;

/// Which factors connect keyframes (the sfm experiment's bit set: kSfmPhotometric, …).
unsigned parse_factor_set(const std::string& text);

/// One edge of the graph, for outputs and viewers.
enum class EdgeKind { kPhotometric, kReprojection, kGeometric, kOneWay, kRelativePose };
struct GraphEdge {
  int i = 0, j = 0;  ///< keyframe ids (kOneWay: j is the frame id)
  EdgeKind kind = EdgeKind::kPhotometric;
  bool loop = false;  ///< added by loop closure
};

class GraphBuilder {
 public:
  GraphBuilder(const MappingOptions& mapping, const FactorOptions& factors, const FeatureOptions& features,
               unsigned factor_set, int network_levels);

  /// A change to the graph, for IncrementalSolver::update(factors, values, remove).
  struct Change {
    std::vector<std::shared_ptr<const Factor>> factors;
    Values values;
    std::vector<FactorId> remove;
    bool empty() const { return factors.empty() && values.empty() && remove.empty(); }

   private:
    friend class GraphBuilder;
    std::vector<std::pair<std::size_t, FactorId*>> wanted;  ///< factor index → where its id goes
  };

  /// The variables of a new keyframe (pose at T_wk, code at its predicted code), its code prior,
  /// and, for the first keyframe, the pose prior that fixes the gauge.
  void add_keyframe(const MapKeyframe& kf, const SE3d& T_wk, Change& change);
  /// Pairwise factors between keyframes a and b in both directions; returns the verified BRISK
  /// matches used (0 without reprojection factors). `loop`: marks the edges as a loop closure.
  int connect(const std::shared_ptr<const MapKeyframe>& a, const std::shared_ptr<const MapKeyframe>& b, bool loop,
              Change& change);
  /// A global loop between keyframes a and b (not yet connected; std::invalid_argument if they
  /// are): a relative-pose factor on the measured T_ab = T_a⁻¹ · T_b (pose of b in a's camera)
  /// with standard deviations sigma_translation [m] and sigma_rotation [rad], and, for non-empty
  /// `matches` (x_i [pixels] in a, x_j in b), reprojection factors in both directions. No
  /// photometric factor: its basin is too small for a far loop (paper section V).
  void connect_loop(const std::shared_ptr<const MapKeyframe>& a, const std::shared_ptr<const MapKeyframe>& b,
                    const SE3d& T_ab, double sigma_translation, double sigma_rotation,
                    const std::vector<PixelPair>& matches, Change& change);
  /// A one-way frame: pose variable at T_wc and the photometric factor from keyframe `kf` into it.
  void add_one_way_frame(int frame_id, const std::shared_ptr<const Keyframe>& images, const SE3d& T_wc,
                         const std::shared_ptr<const MapKeyframe>& kf, Change& change);
  /// A keyframe of a saved map: its variables at T_wk and `code` (not the prediction), its code
  /// prior, and for the first keyframe the gauge's pose prior at `gauge_pose`.
  void restore_keyframe(const MapKeyframe& kf, const SE3d& T_wk, const Eigen::VectorXd& code, const SE3d& gauge_pose,
                        Change& change);
  /// A pair of a saved map, converged: photometric factors at level 0, reprojection factors
  /// (matches recomputed from the saved features) and geometric factors where the saved pair had
  /// them and the factor set has them. Returns the matches used.
  int restore_pair(const std::shared_ptr<const MapKeyframe>& a, const std::shared_ptr<const MapKeyframe>& b,
                   bool reprojection, bool geometric, bool loop, Change& change);
  /// Removes a one-way frame's bookkeeping (the solver marginalises its variable).
  void forget_one_way_frame(int frame_id);
  /// One mapping step of the schedule: pairs due to move one level finer get their photometric
  /// factors replaced by the finer ones; with factors.geometric.resample, every geometric factor is
  /// replaced by its next sample. With factors.photometric.mask_occlusions, the finer factors leave
  /// out the pixels occluded at `estimate` (the solver's current one; needed then).
  void advance_schedule(Change& change, const Values* estimate = nullptr);
  /// After solver.update() of `change`: records the ids of the factors it asked for.
  void commit(Change& change, const UpdateStats& stats);

  bool connected(int a, int b) const { return pairs_.count(ordered(a, b)) != 0; }
  /// Pairs whose photometric factors are not yet at level 0.
  int pairs_in_schedule() const;
  std::vector<GraphEdge> edges() const;
  unsigned factor_set() const { return factor_set_; }
  /// Whether advance_schedule() needs the estimate (factors.photometric.mask_occlusions).
  bool masks_occlusions() const { return factors_.photometric.mask_occlusions; }
  /// The mean of the pose prior on the first keyframe (identity until one is added).
  const SE3d& gauge_pose() const { return gauge_pose_; }

 private:
  static std::pair<int, int> ordered(int a, int b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }
  struct Pair {
    std::shared_ptr<const MapKeyframe> a, b;  ///< a->id() < b->id()
    int level = 0;
    int steps = 0;  ///< mapping steps at this level
    FactorId pho_ab = 0, pho_ba = 0;
    bool reprojection = false, geometric = false, loop = false;
    bool photometric = true;  ///< false for a global loop's pair (relative pose + reprojection)
    bool relative_pose = false;
    /// The geometric factors (when resampled each step) and their ids.
    std::shared_ptr<const GeometricFactor> geo_ab, geo_ba;
    FactorId geo_ab_id = 0, geo_ba_id = 0;
  };
  /// The two photometric factors of p at p.level; masked for occlusions at `estimate` when given.
  void add_photometric(Pair& p, Change& change, const Values* estimate = nullptr);
  int add_reprojection(Pair& p, Change& change);  ///< matches p's features; returns the matches used
  void add_reprojection(Pair& p, const std::vector<PixelPair>& matches, Change& change);
  void add_geometric(Pair& p, Change& change);
  /// Adds the two geometric factors (ab, ba) of p; with resampling, keeps them to replace later.
  void add_geometric(Pair& p, std::shared_ptr<const GeometricFactor> ab, std::shared_ptr<const GeometricFactor> ba,
                     Change& change);
  void want(Change& change, FactorId* id) const { change.wanted.emplace_back(change.factors.size() - 1, id); }

  MappingOptions mapping_;
  FactorOptions factors_;
  FeatureOptions features_;
  unsigned factor_set_;
  int network_levels_;
  bool first_keyframe_ = true;
  SE3d gauge_pose_;
  std::map<std::pair<int, int>, Pair> pairs_;
  std::map<int, int> one_way_;  ///< frame id → keyframe id
};

}  // namespace df
