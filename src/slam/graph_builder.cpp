#include "slam/graph_builder.h"

#include <algorithm>
#include <stdexcept>

#include "core/error.h"
#include "factors/geometric_factor.h"
#include "factors/photometric_factor.h"
#include "factors/priors.h"
#include "factors/reprojection_factor.h"
#include "graph/between_factor.h"
#include "graph/noise_model.h"
#include "features/keypoints.h"
#include "features/pair_matching.h"
#include "slam/sfm_experiment.h"

namespace df {

unsigned parse_factor_set(const std::string& text) {
  const unsigned set = parse_sfm_factor_set(text);
  if (!(set & kSfmPhotometric))
    throw UsageError("factor set '" + text + "': the system needs the photometric factor (pho, pho+rep, pho+geo, all)");
  return set;
}

GraphBuilder::GraphBuilder(const MappingOptions& mapping, const FactorOptions& factors, const FeatureOptions& features,
                           unsigned factor_set, int network_levels)
    : mapping_(mapping),
      factors_(factors),
      features_(features),
      factor_set_(factor_set),
      network_levels_(network_levels) {
  if (mapping_.coarsest_level < 0 || mapping_.coarsest_level >= network_levels)
    throw UsageError("slam.mapping.coarsest_level " + std::to_string(mapping_.coarsest_level) +
                     " must be in [0, " + std::to_string(network_levels - 1) + "] (the network's levels)");
  if (mapping_.finest_level < 0 || mapping_.finest_level > mapping_.coarsest_level)
    throw UsageError("slam.mapping.finest_level " + std::to_string(mapping_.finest_level) + " must be in [0, " +
                     std::to_string(mapping_.coarsest_level) + "] (slam.mapping.coarsest_level)");
  if (mapping_.one_way_level < 0 || mapping_.one_way_level >= network_levels)
    throw UsageError("slam.mapping.one_way_level " + std::to_string(mapping_.one_way_level) + " must be in [0, " +
                     std::to_string(network_levels - 1) + "] (the network's levels)");
}

void GraphBuilder::add_keyframe(const MapKeyframe& kf, const SE3d& T_wk, Change& change) {
  restore_keyframe(kf, T_wk, kf.predicted_code(), T_wk, change);
}

void GraphBuilder::restore_keyframe(const MapKeyframe& kf, const SE3d& T_wk, const Eigen::VectorXd& code,
                                    const SE3d& gauge_pose, Change& change) {
  change.values.insert(kf.pose_key(), T_wk);
  change.values.insert(kf.code_key(), code);
  change.factors.push_back(mapping_.prior_on_prediction
                               ? make_code_prior(kf.code_key(), kf.predicted_code(), factors_.code_prior)
                               : make_code_prior(kf.code_key(), int(kf.predicted_code().size()), factors_.code_prior));
  if (first_keyframe_) {
    change.factors.push_back(make_pose_prior(kf.pose_key(), gauge_pose, factors_.pose_prior));
    if (factors_.code_prior.scale_sigma > 0)
      change.factors.push_back(
          make_scale_prior(kf.code_key(), *kf.network(), kf.predicted_code(), factors_.code_prior.scale_sigma));
    first_keyframe_ = false;
    gauge_pose_ = gauge_pose;
  }
}

int GraphBuilder::restore_pair(const std::shared_ptr<const MapKeyframe>& x, const std::shared_ptr<const MapKeyframe>& y,
                               bool reprojection, bool geometric, bool loop, Change& change) {
  if (x->id() == y->id()) throw std::invalid_argument("GraphBuilder::restore_pair: a keyframe with itself");
  const auto key = ordered(x->id(), y->id());
  if (pairs_.count(key)) throw std::invalid_argument("GraphBuilder::restore_pair: the pair exists");
  Pair& p = pairs_[key];
  p.a = x->id() < y->id() ? x : y;
  p.b = x->id() < y->id() ? y : x;
  p.level = mapping_.finest_level;  // a saved map is converged: every pair is at the finest level
  p.loop = loop;
  add_photometric(p, change);
  int matches = 0;
  if (reprojection && (factor_set_ & kSfmReprojection)) matches = add_reprojection(p, change);
  if (geometric && (factor_set_ & kSfmGeometric)) add_geometric(p, change);
  return matches;
}

int GraphBuilder::add_reprojection(Pair& p, Change& change) {
  FrameFeatures subset_a, subset_b;
  const PairMatches pm = match_pair(features_for_pairs(p.a->features(), features_.keypoints, subset_a),
                                    features_for_pairs(p.b->features(), features_.keypoints, subset_b),
                                    p.a->network()->level(0).camera, features_);
  add_reprojection(p, pm.pairs, change);
  return int(pm.pairs.size());
}

void GraphBuilder::add_geometric(Pair& p, Change& change) {
  add_geometric(p,
                std::make_shared<GeometricFactor>(p.a->pose_key(), p.a->code_key(), p.b->pose_key(), p.b->code_key(),
                                                  p.a->network(), p.b->network(), 0, factors_.geometric),
                std::make_shared<GeometricFactor>(p.b->pose_key(), p.b->code_key(), p.a->pose_key(), p.a->code_key(),
                                                  p.b->network(), p.a->network(), 0, factors_.geometric),
                change);
}

void GraphBuilder::add_photometric(Pair& p, Change& change, const Values* estimate) {
  const bool mask = estimate != nullptr && factors_.photometric.mask_occlusions;
  auto make = [&](const MapKeyframe& i, const MapKeyframe& j) -> std::shared_ptr<const Factor> {
    auto f = std::make_shared<PhotometricFactor>(i.pose_key(), i.code_key(), j.pose_key(), i.network(), j.network(),
                                                 p.level, factors_.photometric);
    if (!mask) return f;
    return f->without_occluded(*estimate, estimate->vector(j.code_key()));
  };
  change.factors.push_back(make(*p.a, *p.b));
  want(change, &p.pho_ab);
  change.factors.push_back(make(*p.b, *p.a));
  want(change, &p.pho_ba);
}

void GraphBuilder::add_geometric(Pair& p, std::shared_ptr<const GeometricFactor> ab,
                                 std::shared_ptr<const GeometricFactor> ba, Change& change) {
  change.factors.push_back(ab);
  change.factors.push_back(ba);
  p.geometric = true;
  if (!factors_.geometric.resample) return;  // fixed samples: nothing to replace later
  p.geo_ab = std::move(ab);
  p.geo_ba = std::move(ba);
  change.wanted.emplace_back(change.factors.size() - 2, &p.geo_ab_id);
  want(change, &p.geo_ba_id);
}

int GraphBuilder::connect(const std::shared_ptr<const MapKeyframe>& x, const std::shared_ptr<const MapKeyframe>& y,
                          bool loop, Change& change) {
  if (x->id() == y->id()) throw std::invalid_argument("GraphBuilder::connect: a keyframe with itself");
  const auto key = ordered(x->id(), y->id());
  if (pairs_.count(key)) return 0;
  Pair& p = pairs_[key];
  p.a = x->id() < y->id() ? x : y;
  p.b = x->id() < y->id() ? y : x;
  p.level = mapping_.coarsest_level;
  p.loop = loop;
  add_photometric(p, change);
  int matches = 0;
  if (factor_set_ & kSfmReprojection) matches = add_reprojection(p, change);
  if (factor_set_ & kSfmGeometric) add_geometric(p, change);
  return matches;
}

void GraphBuilder::add_reprojection(Pair& p, const std::vector<PixelPair>& pairs, Change& change) {
  if (pairs.empty()) return;
  std::vector<Correspondence> ab, ba;
  for (const PixelPair& m : pairs) {
    ab.push_back({m.x_i.cast<double>(), m.x_j.cast<double>(), 1.0});
    ba.push_back({m.x_j.cast<double>(), m.x_i.cast<double>(), 1.0});
  }
  change.factors.push_back(std::make_shared<ReprojectionFactor>(p.a->pose_key(), p.a->code_key(), p.b->pose_key(),
                                                                p.a->network(), p.b->network()->level(0).camera, ab,
                                                                factors_.reprojection));
  change.factors.push_back(std::make_shared<ReprojectionFactor>(p.b->pose_key(), p.b->code_key(), p.a->pose_key(),
                                                                p.b->network(), p.a->network()->level(0).camera, ba,
                                                                factors_.reprojection));
  p.reprojection = true;
}

void GraphBuilder::connect_loop(const std::shared_ptr<const MapKeyframe>& x, const std::shared_ptr<const MapKeyframe>& y,
                                const SE3d& T_xy, double sigma_translation, double sigma_rotation,
                                const std::vector<PixelPair>& matches, Change& change) {
  if (x->id() == y->id()) throw std::invalid_argument("GraphBuilder::connect_loop: a keyframe with itself");
  const auto key = ordered(x->id(), y->id());
  if (pairs_.count(key)) throw std::invalid_argument("GraphBuilder::connect_loop: the keyframes are connected already");
  Pair& p = pairs_[key];
  const bool forward = x->id() < y->id();
  p.a = forward ? x : y;
  p.b = forward ? y : x;
  p.level = 0;
  p.loop = true;
  p.photometric = false;
  p.relative_pose = true;
  Eigen::VectorXd sigmas(6);
  sigmas << sigma_translation, sigma_translation, sigma_translation, sigma_rotation, sigma_rotation, sigma_rotation;
  const SE3d T_ab = forward ? T_xy : T_xy.inverse();
  change.factors.push_back(std::make_shared<BetweenFactor>(p.a->pose_key(), p.b->pose_key(), T_ab, NoiseModel::sigmas(sigmas)));
  if (forward) {
    add_reprojection(p, matches, change);
  } else {
    std::vector<PixelPair> swapped;
    for (const PixelPair& m : matches) {
      PixelPair s = m;
      std::swap(s.x_i, s.x_j);
      std::swap(s.keypoint_i, s.keypoint_j);
      swapped.push_back(s);
    }
    add_reprojection(p, swapped, change);
  }
}

void GraphBuilder::add_one_way_frame(int frame_id, const std::shared_ptr<const Keyframe>& images, const SE3d& T_wc,
                                     const std::shared_ptr<const MapKeyframe>& kf, Change& change) {
  const Key pose = Key::frame_pose(std::uint32_t(frame_id));
  change.values.insert(pose, T_wc);
  change.factors.push_back(std::make_shared<PhotometricFactor>(kf->pose_key(), kf->code_key(), pose, kf->network(),
                                                               images, mapping_.one_way_level, factors_.photometric));
  one_way_[frame_id] = kf->id();
}

void GraphBuilder::forget_one_way_frame(int frame_id) { one_way_.erase(frame_id); }

void GraphBuilder::advance_schedule(Change& change, const Values* estimate) {
  for (auto& [key, p] : pairs_) {
    if (p.geo_ab && p.geo_ab_id != 0 && p.geo_ba_id != 0) {
      change.remove.push_back(p.geo_ab_id);
      change.remove.push_back(p.geo_ba_id);
      p.geo_ab_id = p.geo_ba_id = 0;
      add_geometric(p, p.geo_ab->resampled(), p.geo_ba->resampled(), change);
    }
    if (p.level <= mapping_.finest_level || !p.photometric) continue;
    if (++p.steps < std::max(1, mapping_.steps_per_level)) continue;
    if (p.pho_ab == 0 || p.pho_ba == 0) continue;  // not committed yet
    if (factors_.photometric.mask_occlusions && estimate == nullptr)
      throw std::invalid_argument("GraphBuilder::advance_schedule: masking occlusions needs the estimate");
    change.remove.push_back(p.pho_ab);
    change.remove.push_back(p.pho_ba);
    p.pho_ab = p.pho_ba = 0;
    --p.level;
    p.steps = 0;
    add_photometric(p, change, estimate);
  }
}

void GraphBuilder::commit(Change& change, const UpdateStats& stats) {
  if (stats.new_factor_ids.size() != change.factors.size())
    throw std::logic_error("GraphBuilder::commit: the update added another number of factors than the change holds");
  for (auto [index, target] : change.wanted) *target = stats.new_factor_ids[index];
  change.wanted.clear();
}

int GraphBuilder::pairs_in_schedule() const {
  return int(std::count_if(pairs_.begin(), pairs_.end(), [this](const auto& kv) { return kv.second.level > mapping_.finest_level; }));
}

std::vector<GraphEdge> GraphBuilder::edges() const {
  std::vector<GraphEdge> out;
  for (const auto& [key, p] : pairs_) {
    if (p.photometric) out.push_back({key.first, key.second, EdgeKind::kPhotometric, p.loop});
    if (p.relative_pose) out.push_back({key.first, key.second, EdgeKind::kRelativePose, p.loop});
    if (p.reprojection) out.push_back({key.first, key.second, EdgeKind::kReprojection, p.loop});
    if (p.geometric) out.push_back({key.first, key.second, EdgeKind::kGeometric, p.loop});
  }
  for (const auto& [frame, kf] : one_way_) out.push_back({kf, frame, EdgeKind::kOneWay, false});
  return out;
}

}  // namespace df
