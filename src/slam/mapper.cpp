#include "slam/mapper.h"

#include <spdlog/spdlog.h>

#include "core/parallel_over.h"
#include "graph/linear_prior_factor.h"
#include "slam/map_state.h"
#include "slam/pose_distance.h"
#include "slam/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>


namespace df {
namespace {



void add_timing(UpdateTiming& sum, const UpdateTiming& t) {
  sum.structure += t.structure;
  sum.linearize += t.linearize;
  sum.assemble += t.assemble;
  sum.factorize += t.factorize;
  sum.solve += t.solve;
  sum.evaluate += t.evaluate;
}

}  // namespace

Mapper::Mapper(const SlamOptions& slam, const FactorOptions& factors, const FeatureOptions& features,
               const GraphOptions& graph, const TrackerOptions& tracker, int network_levels,
               std::shared_ptr<KeyframePlaces> places)
    : options_(slam),
      tracker_options_(tracker),
      loop_tracker_(tracker),
      builder_(slam.mapping, factors, features, parse_factor_set(slam.mapping.factors), network_levels) {
  if (places)
    global_loops_ = std::make_unique<LoopCloser>(slam.loops, slam.mapping.active_window, features, tracker, std::move(places));
  GraphOptions g = graph;
  g.max_iterations_per_update = 1;  // each call says how many it wants (update + optimize)
  g.validate();
  solver_ = std::make_unique<IncrementalSolver>(g);
}

void Mapper::apply(GraphBuilder::Change& change, int iterations) {
  if (!change.empty() || iterations > 0) {
    UpdateStats s = solver_->update(change.factors, change.values, change.remove);
    builder_.commit(change, s);
    UpdateTiming step_timing;
    int step_relinearized = 0, step_moved = 0;
    auto count = [&](const UpdateStats& u) {
      add_timing(stats_.solver, u.timing);
      add_timing(step_timing, u.timing);
      step_relinearized += u.factors_relinearized;
      step_moved += u.variables_relinearized;
      stats_.rejected_steps += u.rejected_steps;
      stats_.factors_relinearized += u.factors_relinearized;
    };
    count(s);
    int its = s.iterations;
    bool converged = s.converged, failed = s.failed;
    double after = s.error_after;
    if (iterations > 1 && !s.converged && !s.failed) {
      const UpdateStats more = solver_->optimize(iterations - 1);
      count(more);
      its += more.iterations;
      converged = more.converged;
      failed = more.failed;
      after = more.error_after;
    }
    // The map has settled when a whole step gains less than this share of the error.
    const double before = s.error_before;
    converged = converged || (before > 0 && (before - after) < options_.mapping.converged_relative_decrease * before);
    stats_.iterations += its;
    stats_.failed = stats_.failed || failed;
    converged_ = converged;
    // Where the mapping time goes (--log-level debug): a map that never counts as converged steps on every frame.
    spdlog::debug("map step {}: {} iterations, error {:.6g} -> {:.6g}{}; {} factors linearised, {} variables moved "
                  "(of {} factors, {} variables); ms: linearise {:.1f} assemble {:.1f} factorise {:.1f} evaluate {:.1f} "
                  "structure {:.1f}",
                  stats_.steps, its, before, after, converged ? " (converged)" : "", step_relinearized, step_moved,
                  solver_->num_factors(), solver_->num_variables(),
                  step_timing.linearize, step_timing.assemble, step_timing.factorize, step_timing.evaluate,
                  step_timing.structure);
  }
  ++stats_.steps;
  const auto t0 = StageClock::now();
  publish_moved();
  stats_.publish_ms += ms_since(t0);
}

void Mapper::local_loops(const std::shared_ptr<MapKeyframe>& kf, const SE3d& T_wk, GraphBuilder::Change& change) {
  const MappingOptions& m = options_.mapping;
  const int n = int(keyframes_.size());
  const int first = std::max(0, n - m.active_window);
  const double depth = std::max(1e-3, kf->snapshot()->median_depth);
  for (int c = first; c < n; ++c) {
    const auto& cand = keyframes_[c];
    if (builder_.connected(cand->id(), kf->id())) continue;
    const SE3d T_wc = solver_->pose(cand->pose_key());
    const SE3d rel = T_wc.inverse() * T_wk;
    if (rel.translation().norm() / depth > m.loop_max_translation_ratio || rotation_deg(rel) > m.loop_max_rotation_deg)
      continue;
    ++stats_.loop_attempts;
    const auto t0 = StageClock::now();
    const auto snap = cand->current_snapshot();
    const TrackResult r = loop_tracker_.track(*snap->problem, kf->frame().pyramid, T_wk);
    stats_.loops_ms += ms_since(t0);
    if (r.lost || r.inlier_ratio < m.loop_min_inlier_ratio) continue;
    const auto t1 = StageClock::now();
    stats_.matches += builder_.connect(cand, kf, /*loop=*/true, change);
    stats_.matching_ms += ms_since(t1);
    ++stats_.loops_local;
  }
}

void Mapper::add_keyframe(std::shared_ptr<MapKeyframe> kf, const SE3d& T_wk, int iterations) {
  GraphBuilder::Change change;
  builder_.add_keyframe(*kf, T_wk, change);
  const int n = int(keyframes_.size());
  const auto t0 = StageClock::now();
  for (int k = std::max(0, n - options_.mapping.connections); k < n; ++k)
    stats_.matches += builder_.connect(keyframes_[k], kf, /*loop=*/false, change);
  stats_.matching_ms += ms_since(t0);
  local_loops(kf, T_wk, change);
  // Global loops (loop_closer.h): a closed one moves the whole chain, so it gets more iterations.
  if (global_loops_ &&
      !global_loops_->add_keyframe(kf, T_wk, keyframes_, [&](int id) { return solver_->pose(keyframes_[id]->pose_key()); },
                                   builder_, change, stats_.global_loops).empty())
    iterations = std::max(iterations, options_.loops.iterations);
  keyframes_.push_back(kf);
  apply(change, iterations);
}

void Mapper::add_one_way_frame(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc, int keyframe_id) {
  const auto& kf = keyframes_.at(keyframe_id);
  const Keyframe& net = *kf->network();
  auto images = std::make_shared<const Keyframe>(
      make_keyframe(frame->pyramid, net.level(0).camera, {}, net.avg_depth(), net.code_size(), net.num_levels()));
  GraphBuilder::Change change;
  builder_.add_one_way_frame(frame->id, images, T_wc, kf, change);
  const UpdateStats s = solver_->update(change.factors, change.values, change.remove);
  builder_.commit(change, s);
  one_way_.push_back({frame->id, 0});
  ++stats_.one_way_frames;
}

void Mapper::step(int iterations) {
  GraphBuilder::Change change;
  if (builder_.masks_occlusions() && builder_.pairs_in_schedule() > 0) {
    const Values estimate = solver_->estimate();
    builder_.advance_schedule(change, &estimate);
  } else {
    builder_.advance_schedule(change);
  }
  // Marginalise one-way frames past their lifetime first: their information stays as a prior on
  // the keyframe they looked at.
  for (auto it = one_way_.begin(); it != one_way_.end();) {
    if (++it->steps > options_.mapping.one_way_lifetime) {
      marginalise_one_way_frame(it->frame_id);
      it = one_way_.erase(it);
    } else {
      ++it;
    }
  }
  apply(change, iterations);
}

void Mapper::marginalise_one_way_frame(int frame_id) {
  const auto t0 = StageClock::now();
  solver_->marginalize({Key::frame_pose(std::uint32_t(frame_id))});
  stats_.marginalise_ms += ms_since(t0);
  builder_.forget_one_way_frame(frame_id);
  ++stats_.marginalised;
}

void Mapper::finish(int iterations) {
  while (builder_.pairs_in_schedule() > 0) step(options_.mapping.iterations_per_step);
  for (const OneWay& o : one_way_) marginalise_one_way_frame(o.frame_id);
  one_way_.clear();
  GraphBuilder::Change none;
  apply(none, iterations);
  publish_moved(/*all=*/true);
}

void Mapper::publish_moved(bool all) {
  MapEstimate e;
  e.steps = stats_.steps;
  e.edges = builder_.edges();
  e.loops_local = stats_.loops_local;
  // Tracking uses the keyframes of the active window; older ones only serve relocalisation, for
  // which a slightly stale snapshot does, and are brought up to date at the end.
  const int first_tracked = all ? 0 : std::max(0, int(keyframes_.size()) - options_.mapping.active_window);
  // What moved is decided here; the rebuilds (a depth decode and a tracking problem each) run side
  // by side, each keyframe publishing its own snapshot. Deferred (offline mode): a moved code is
  // only noted, the tracking problem rebuilt when tracking asks for it; a moved pose is published
  // at once (a copy, not a rebuild).
  const bool defer = defer_rebuilds_ && !all;
  std::vector<std::pair<std::size_t, bool>> moved;  // (index in keyframes_, full rebuild)
  for (std::size_t k = 0; k < keyframes_.size(); ++k) {
    MapKeyframe& kf = *keyframes_[k];
    const SE3d T = solver_->pose(kf.pose_key());
    const Eigen::VectorXd c = solver_->vector(kf.code_key());
    e.T_wk.push_back(T);
    e.codes.push_back(c);
    if (kf.id() < first_tracked) continue;
    const auto snap = kf.snapshot();
    const bool code_moved = !snap || (c - snap->code).norm() > options_.mapping.snapshot_code_change;
    if (code_moved && (!defer || !snap)) {
      moved.emplace_back(k, true);
      continue;
    }
    if (code_moved) kf.defer_rebuild(c, tracker_options_.levels);
    if ((snap->T_wk.inverse() * T).log().norm() > options_.mapping.snapshot_pose_change) moved.emplace_back(k, false);
  }
  parallel_over(int(moved.size()), options_.mapping.threads, [&](int m) {
    const auto [k, full] = moved[std::size_t(m)];
    if (full)
      keyframes_[k]->publish(e.T_wk[k], e.codes[k], tracker_options_.levels);
    else
      keyframes_[k]->publish_pose(e.T_wk[k]);
  });
  for (const auto& [k, full] : moved) stats_.snapshots += full;
  std::lock_guard<std::mutex> lock(estimate_mutex_);
  estimate_ = std::move(e);
}

MapEstimate Mapper::estimate() const {
  std::lock_guard<std::mutex> lock(estimate_mutex_);
  return estimate_;
}

Eigen::MatrixXd Mapper::code_covariance(int keyframe_id) {
  return solver_->marginal_covariance(keyframes_.at(keyframe_id)->code_key());
}

void Mapper::export_graph(MapState& map) const {
  if (!one_way_.empty()) throw std::logic_error("Mapper::export_graph: one-way frames are left (call finish() first)");
  std::map<std::pair<int, int>, SavedPair> pairs;
  for (const GraphEdge& e : builder_.edges()) {
    if (e.kind == EdgeKind::kOneWay) continue;
    SavedPair& p = pairs[{e.i, e.j}];
    p.i = e.i, p.j = e.j;
    p.loop = p.loop || e.loop;
    if (e.kind == EdgeKind::kReprojection) p.reprojection = true;
    if (e.kind == EdgeKind::kGeometric) p.geometric = true;
    // The map format has no relative-pose edge yet: such a global loop is reloaded as an ordinary
    // pair (photometric and reprojection factors), so the reloaded graph is not the saved one.
    if (e.kind == EdgeKind::kRelativePose)
      spdlog::warn("map: the global loop between keyframes {} and {} is saved as an ordinary pair (the format has "
                   "no relative-pose edge yet): the reloaded map's graph differs from this run's there",
                   e.i, e.j);
  }
  map.pairs.clear();
  for (const auto& kv : pairs) map.pairs.push_back(kv.second);
  map.priors.clear();
  for (FactorId id : solver_->factor_ids())
    if (const auto* prior = dynamic_cast<const LinearPriorFactor*>(&solver_->factor(id)))
      map.priors.push_back({prior->linear(), prior->linearization_points()});
  map.gauge_pose = builder_.gauge_pose();
}

void Mapper::restore(const std::vector<std::shared_ptr<MapKeyframe>>& keyframes, const MapState& map) {
  if (!keyframes_.empty() || solver_->num_variables() != 0)
    throw std::logic_error("Mapper::restore: the mapper already holds a map");
  if (keyframes.size() != map.keyframes.size()) throw std::invalid_argument("Mapper::restore: keyframes and map differ");
  GraphBuilder::Change change;
  MapEstimate e;
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const SavedKeyframe& s = map.keyframes[k];
    builder_.restore_keyframe(*keyframes[k], s.T_wk, s.code, map.gauge_pose, change);
    e.T_wk.push_back(s.T_wk);
    e.codes.push_back(s.code);
  }
  for (const SavedPair& p : map.pairs)
    stats_.matches += builder_.restore_pair(keyframes.at(p.i), keyframes.at(p.j), p.reprojection, p.geometric, p.loop,
                                            change);
  for (const SavedPrior& p : map.priors)
    change.factors.push_back(std::make_shared<LinearPriorFactor>(p.linear, p.linearization_points));
  const UpdateStats s = solver_->insert(change.factors, change.values);
  builder_.commit(change, s);
  keyframes_ = keyframes;
  converged_ = true;
  // The estimate is the saved one as it was written (the solver's θ ⊕ 0 may differ from it in the
  // last bit of a quaternion, which is renormalised by the product).
  std::lock_guard<std::mutex> lock(estimate_mutex_);
  estimate_ = std::move(e);
}

}  // namespace df
