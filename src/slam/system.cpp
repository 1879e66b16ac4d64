#include "slam/system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "core/pyramid.h"
#include "features/keypoints.h"
#include "net/depth_net.h"
#include "slam/appearance_relocaliser.h"
#include "slam/graph_builder.h"
#include "slam/keyframe_cloud.h"
#include "slam/map_file.h"
#include "slam/map_state.h"
#include "slam/keyframe_places.h"
#include "slam/pose_distance.h"
#include "slam/sfm_experiment.h"
#include "slam/stopwatch.h"
#include "track/relocaliser.h"

namespace df {

const char* to_string(Relocalisation r) {
  switch (r) {
    case Relocalisation::kNone: return "none";
    case Relocalisation::kAppearance: return "appearance";
    case Relocalisation::kAlignment: return "alignment";
  }
  return "?";
}

namespace {


/// Pixels whose gradient magnitude exceeds this count as texture [intensity per pixel].
constexpr float kTextureGradient = 0.02f;
/// A frame with fewer such pixels than this share cannot be tracked (black, saturated, blank).
constexpr double kMinTextureShare = 0.01;

}  // namespace

struct System::Detector {
  explicit Detector(const KeypointOptions& o) : brisk(o) {}
  BriskDetector brisk;
};

System::System(const SystemConfig& config, const net::DepthNet& net, RunMode mode)
    : config_(config),
      net_(net),
      mode_(mode),
      camera_(net.config().camera(0)),
      frame_levels_(std::max(config.tracker.levels, net.config().levels)),
      factor_set_(parse_factor_set(config.slam.mapping.factors)),
      init_mode_(parse_init_mode(config.slam.init.mode)),
      tracker_(config.tracker),
      retracker_(config.tracker),
      detector_(std::make_unique<Detector>(config.features.keypoints)),
      places_(config.slam.loops.enabled || config.slam.loops.relocalise_by_appearance
                  ? std::make_shared<KeyframePlaces>(config.place)
                  : nullptr),
      appearance_(places_ && config.slam.loops.relocalise_by_appearance
                      ? std::make_unique<AppearanceRelocaliser>(config.slam.loops, config.features, config.tracker, places_)
                      : nullptr),
      mapper_(config.slam, config.factors, config.features, config.graph, config.tracker, net.config().levels,
              places_) {
  if (config.tracker.levels < 1) throw UsageError("track.tracker.levels must be >= 1");
  if (config.slam.mapping.connections < 1) throw UsageError("slam.mapping.connections must be >= 1");
  // Offline, tracking and mapping share this thread: a keyframe's depth is rebuilt when tracking
  // uses it. Realtime, the mapping thread rebuilds every moved keyframe, so tracking never waits.
  mapper_.defer_depth_rebuilds(mode_ == RunMode::kOffline);
  if (mode_ == RunMode::kRealtime) mapping_thread_ = std::thread([this] { mapping_loop(); });
  if (mode_ == RunMode::kRealtime && config.slam.mapping.network_thread)
    network_thread_ = std::thread([this] { network_loop(); });
}

System::InitMode System::parse_init_mode(const std::string& mode) {
  if (mode == "single") return InitMode::kSingle;
  if (mode == "multi") return InitMode::kMulti;
  if (mode == "auto") return InitMode::kAuto;
  throw UsageError("slam.init.mode: '" + mode + "' is not one of single, multi, auto");
}

System::~System() {
  stop_network_thread();
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  queue_cv_.notify_all();
  if (mapping_thread_.joinable()) mapping_thread_.join();
}

std::vector<std::shared_ptr<MapKeyframe>> System::keyframes() const {
  std::lock_guard<std::mutex> lock(keyframes_mutex_);
  return keyframes_;
}

bool System::textureless(const SlamFrame& frame) const {
  const ImageF& img = frame.pyramid.size() > 1 ? frame.pyramid[1] : frame.pyramid[0];
  const ImageGradients g = compute_gradients(img);
  int textured = 0;
  for (int y = 1; y + 1 < img.height(); ++y)  // inside the image: central differences only
    for (int x = 1; x + 1 < img.width(); ++x)
      textured += g.dx(x, y) * g.dx(x, y) + g.dy(x, y) * g.dy(x, y) > kTextureGradient * kTextureGradient;
  return textured < kMinTextureShare * img.width() * img.height();
}

std::shared_ptr<MapKeyframe> System::make_keyframe(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc) {
  auto t0 = StageClock::now();
  net::PredictTiming split;
  net::Prediction p = net_.predict(frame->gray(), &split);
  std::vector<ProximityLevel> levels;  // moved, not copied: J is 8 MB at 256x192, in fresh pages
  for (net::LevelPrediction& L : p.levels) levels.push_back({std::move(L.p0), std::move(L.J), std::move(L.log_b)});
  const net::NetConfig& c = net_.config();
  auto network = std::make_shared<const Keyframe>(
      df::make_keyframe(frame->pyramid, camera_, std::move(levels), c.avg_depth, c.code_size));
  const double network_ms = ms_since(t0);
  spdlog::debug("network pass for frame {}: {:.1f} ms (features {:.1f}, code {:.1f}, p0 {:.1f}, jacobian {:.1f}, "
                "upsample {:.1f}, copy {:.1f}; keyframe levels {:.1f})",
                frame->id, network_ms, split.features, split.code, split.p0, split.jacobian, split.upsample, split.copy,
                network_ms - split.total());
  t0 = StageClock::now();
  FrameFeatures features;
  if ((factor_set_ & kSfmReprojection) || places_) features = detector_->brisk.detect(frame->gray());
  const double features_ms = ms_since(t0);
  int id;
  {
    std::lock_guard<std::mutex> lock(keyframes_mutex_);
    id = int(keyframes_.size());
  }
  auto kf = std::make_shared<MapKeyframe>(id, frame, network, p.code.cast<double>(), std::move(features));
  t0 = StageClock::now();
  kf->publish(T_wc, kf->predicted_code(), config_.tracker.levels);
  const double snapshot_ms = ms_since(t0);
  {
    std::lock_guard<std::mutex> lock(keyframes_mutex_);
    keyframes_.push_back(kf);
  }
  std::lock_guard<std::mutex> lock(timing_mutex_);
  timings_.network.push_back(network_ms);
  timings_.features.push_back(features_ms);
  timings_.snapshot.push_back(snapshot_ms);
  return kf;
}

void System::start_map(const std::shared_ptr<const SlamFrame>& frame, FrameRecord& r) {
  auto kf = make_keyframe(frame, SE3d());
  r.keyframe = kf->id();
  r.new_keyframe = true;
  r.inlier_ratio = 1;
  frames_since_keyframe_ = 0;
  initialisation_ = "single";
  initial_keyframes_ = 1;
  if (init_mode_ == InitMode::kMulti) {
    initialisation_ = "multi";
    r.initial = true;
    initial_keyframes_left_ = config_.slam.init.frames - 1;
  }
  push({kf, nullptr, SE3d(), -1});
}

void System::add_initial_keyframe(const std::shared_ptr<const SlamFrame>& frame, const SE3d& T_wc, FrameRecord& r) {
  auto kf = make_keyframe(frame, T_wc);
  r.keyframe = kf->id();
  r.T_kc = SE3d();
  r.lost = false;
  r.new_keyframe = true;
  r.initial = true;
  r.inlier_ratio = 1;
  ++initial_keyframes_;
  --initial_keyframes_left_;
  frames_since_keyframe_ = 0;
  tracked_since_one_way_ = 0;
  velocity_.reset();  // the initial keyframes' poses are only starting points until optimised
  Job job{kf, nullptr, T_wc, -1};
  // The last one: the initial graph is optimised before tracking goes on (the paper's "before
  // starting the system"), so that the next frames track against the optimised keyframes.
  if (initial_keyframes_left_ == 0) job.converge_steps = config_.slam.init.max_steps;
  push(job);
  if (initial_keyframes_left_ == 0) wait_for_mapping();
}

void System::wait_for_mapping() {
  if (!mapping_thread_.joinable()) return;  // offline: the caller's thread maps after add_frame
  std::unique_lock<std::mutex> lock(queue_mutex_);
  queue_cv_.wait(lock, [&] { return stop_ || (queue_.empty() && !job_running_); });
}

int System::closest_keyframe(const SE3d& T_wc, int also) const {
  std::lock_guard<std::mutex> lock(keyframes_mutex_);
  const int n = int(keyframes_.size());
  const int first = std::max(0, n - config_.slam.mapping.active_window);
  int best = n - 1;
  double best_d = 1e300;
  // `also` (the previous frame's keyframe) first: after a relocalisation or a loop it may lie
  // outside the active window, and the frames that follow keep tracking against it.
  std::vector<int> ks;
  if (also >= 0 && also < first) ks.push_back(also);
  for (int k = first; k < n; ++k) ks.push_back(k);
  for (int k : ks) {
    const auto s = keyframes_[k]->snapshot();
    const SE3d rel = s->T_wk.inverse() * T_wc;
    const double d = rel.translation().norm() / std::max(1e-3, s->median_depth) + rel.so3().log().norm();
    // Ties (and near ties) go to the newest keyframe: its depth is the freshest.
    if (d < best_d - 1e-9 || (std::abs(d - best_d) <= 1e-9 && k > best)) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

SE3d System::world_pose(const FrameRecord& r) const {
  std::lock_guard<std::mutex> lock(keyframes_mutex_);
  return keyframes_[r.keyframe]->snapshot()->T_wk * r.T_kc;
}

void System::track(const SlamFrame& frame, FrameRecord& r) {
  const FrontEndOptions& fe = config_.slam.front_end;
  const FrameRecord& prev = records_[*last_tracked_];
  const SE3d T_prev = world_pose(prev);
  const SE3d T_pred = fe.motion_model && velocity_ ? T_prev * *velocity_ : T_prev;
  const int k = closest_keyframe(T_pred, prev.keyframe);
  std::shared_ptr<MapKeyframe> keyframe;
  {
    std::lock_guard<std::mutex> lock(keyframes_mutex_);
    keyframe = keyframes_[k];
  }
  std::shared_ptr<const TrackingSnapshot> snap = keyframe->current_snapshot();
  TrackResult best = tracker_.track(*snap->problem, frame.pyramid, T_pred);
  // A wrong convergence shows as an implausible step (rotation, translation against the scene's
  // depth) or a sudden drop of the inlier ratio against the previous frame's: then the other
  // starts, and relocalisation, are tried too.
  const double depth = std::max(1e-3, snap->median_depth);
  auto implausible = [&](const TrackResult& t) {
    const SE3d step = T_prev.inverse() * t.T_wc;
    return !t.lost && (rotation_deg(step) > fe.max_rotation_step_deg ||
                       step.translation().norm() / depth > fe.max_translation_step_ratio ||
                       t.inlier_ratio < prev.inlier_ratio - fe.max_inlier_drop);
  };
  const bool suspicious = implausible(best);
  if (best.lost || suspicious) {
    std::vector<SE3d> starts = {T_prev};
    if (fe.rotation_hypothesis_deg > 0) {
      const double a = fe.rotation_hypothesis_deg * M_PI / 180.0;
      for (int axis = 0; axis < 2; ++axis)
        for (double s : {-1.0, 1.0}) {
          SE3d::Tangent xi = SE3d::Tangent::Zero();
          xi[3 + axis] = s * a;
          starts.push_back(T_pred * SE3d::exp(xi));
        }
    }
    const int coarsest = std::min(config_.tracker.levels, snap->problem->num_levels()) - 1;
    double best_coarse = 1e300;
    std::optional<SE3d> start;
    for (const SE3d& s : starts) {
      const TrackResult c = tracker_.track(*snap->problem, frame.pyramid, s, coarsest);
      if (!c.lost && c.error < best_coarse) {
        best_coarse = c.error;
        start = c.T_wc;
      }
    }
    if (start) {
      const TrackResult refined = tracker_.track(*snap->problem, frame.pyramid, *start);
      if (!refined.lost && (best.lost || refined.error < best.error)) best = refined;
    }
  }
  r.keyframe = k;  // unless relocalisation finds a better keyframe below
  // Relocalisation by appearance first (appearance_relocaliser.h), then by alignment below.
  if (appearance_ && (best.lost || implausible(best))) {
    const std::optional<PlaceMatch> m = appearance_->relocalise(frame, keyframes());
    if (m && m->track.inlier_ratio >= fe.relocalisation_min_inlier_ratio && (best.lost || m->track.error < best.error)) {
      best = m->track;
      snap = m->snapshot;
      r.relocalised = true;
      r.relocalised_by = Relocalisation::kAppearance;
      r.keyframe = m->keyframe;
    }
  }
  if (!r.relocalised && (best.lost || implausible(best))) {
    const int kf = relocalise_by_alignment(frame, best, snap);
    if (kf >= 0) {
      r.relocalised = true;
      r.relocalised_by = Relocalisation::kAlignment;
      r.keyframe = kf;
    }
  }
  r.lost = best.lost;
  r.inlier_ratio = best.inlier_ratio;
  r.error = best.error;
  if (!r.lost) r.T_kc = snap->T_wk.inverse() * best.T_wc;
}

const FrameRecord& System::add_frame(const std::shared_ptr<const SlamFrame>& frame) {
  if (int(frame->pyramid.size()) < frame_levels_)
    throw std::invalid_argument("System::add_frame: the frame has fewer pyramid levels than the system needs");
  FrameRecord r;
  r.id = frame->id;
  r.timestamp = frame->timestamp;
  const auto t0 = StageClock::now();
  adopt_pending_keyframe();
  if (textureless(*frame)) {
    r.lost = true;
    r.textureless = true;
  } else if (!last_tracked_ && keyframes().empty()) {
    start_map(frame, r);
  } else if (!last_tracked_) {  // after load_map
    relocalise_in_map(*frame, r);
    if (r.relocalised) ++relocalised_;
  } else if (initial_keyframes_left_ > 0) {
    // Multi-frame initialisation: tracked against the newest keyframe for a starting pose where
    // that works, else at the newest keyframe's pose (the optimisation of the initial graph
    // finds the motion).
    FrameRecord t = r;
    track(*frame, t);
    add_initial_keyframe(frame, t.lost ? keyframes().back()->snapshot()->T_wk : world_pose(t), r);
  } else {
    track(*frame, r);
    if (r.relocalised) ++relocalised_;
    // Auto: a first keyframe that the next frames cannot be tracked against (a prediction too far
    // from the scene, a first frame unlike the rest) starts the multi-frame initialisation.
    const bool one_keyframe = keyframes().size() == 1 && loaded_records_.empty() && !localize_;
    lost_with_one_keyframe_ = r.lost && one_keyframe ? lost_with_one_keyframe_ + 1 : 0;
    // (Not while the network thread makes a second keyframe: the initial keyframes are made here.)
    if (init_mode_ == InitMode::kAuto && one_keyframe && pending_keyframe_id_ < 0 &&
        lost_with_one_keyframe_ >= config_.slam.init.lost_frames) {
      initialisation_ = "multi";
      for (FrameRecord& first : records_)  // the first keyframe is part of the initial graph
        if (first.new_keyframe && first.keyframe == 0) first.initial = true;
      initial_keyframes_left_ = config_.slam.init.frames - 1;
      add_initial_keyframe(frame, keyframes().back()->snapshot()->T_wk, r);
    }
  }
  const double track_ms = ms_since(t0);
  if (r.lost) {
    ++lost_;
    velocity_.reset();  // the motion is unknown after a gap
    records_.push_back(r);
  } else {
    if (last_tracked_ && !r.new_keyframe) {
      const SE3d T_prev = world_pose(records_[*last_tracked_]);
      velocity_ = T_prev.inverse() * world_pose(r);
      if (r.relocalised) velocity_.reset();  // a jump, not a motion to extrapolate
      ++frames_since_keyframe_;
      // Keyframe selection: the tracked frame has drifted from its keyframe's view.
      const auto s = keyframes()[r.keyframe]->snapshot();
      const KeyframeSelectionOptions& ks = config_.slam.keyframes;
      const double ratio = r.T_kc.translation().norm() / std::max(1e-3, s->median_depth);
      const double angle = rotation_deg(r.T_kc);
      const bool moved = ratio > ks.max_frames_min_motion * ks.max_translation_ratio ||
                         angle > ks.max_frames_min_motion * ks.max_rotation_deg;
      const bool need = r.inlier_ratio < ks.min_inlier_ratio || ratio > ks.max_translation_ratio ||
                        angle > ks.max_rotation_deg ||
                        (ks.max_frames_between > 0 && frames_since_keyframe_ >= ks.max_frames_between && moved);
      if (need && frames_since_keyframe_ >= ks.min_frames_between && !localize_ && pending_keyframe_id_ < 0) {
        const SE3d T_wc = s->T_wk * r.T_kc;
        if (network_thread_.joinable()) {
          // The frame stays tracked against its keyframe until the network thread has made it one
          // (adopt_pending_keyframe); nothing else makes keyframes meanwhile, so its id is known.
          pending_keyframe_id_ = int(keyframes().size());
          pending_keyframe_record_ = int(records_.size());
          {
            std::lock_guard<std::mutex> lock(network_mutex_);
            network_request_ = KeyframeRequest{frame, T_wc};
          }
          network_cv_.notify_all();
        } else {
          auto kf = make_keyframe(frame, T_wc);
          r.keyframe = kf->id();
          r.T_kc = SE3d();
          r.new_keyframe = true;
          push({kf, nullptr, T_wc, -1});
        }
        frames_since_keyframe_ = 0;
        tracked_since_one_way_ = 0;
      } else if (!localize_ && config_.slam.mapping.one_way_every > 0 && pending_keyframe_id_ < 0 &&
                 ++tracked_since_one_way_ >= config_.slam.mapping.one_way_every) {
        tracked_since_one_way_ = 0;
        bool room;
        {
          std::lock_guard<std::mutex> lock(queue_mutex_);
          room = int(queue_.size()) * 2 < std::max(1, config_.slam.mapping.queue_capacity);
        }
        if (room) {
          const int newest = int(keyframes().size()) - 1;
          r.one_way = true;
          push({nullptr, frame, s->T_wk * r.T_kc, newest});
        }
      }
    }
    records_.push_back(r);
    last_tracked_ = int(records_.size()) - 1;
    if (config_.slam.front_end.retrack && !localize_ && !r.new_keyframe)
      retrack_pending_.push_back({int(records_.size()) - 1, frame});
  }
  {
    std::lock_guard<std::mutex> lock(timing_mutex_);
    timings_.track.push_back(track_ms);
  }
  // The re-trackings run on the worker while this thread maps (offline) and tracks the next frame.
  retrack_due(config_.slam.front_end.retrack_per_frame);
  if (mode_ == RunMode::kOffline) offline_mapping();
  return records_.back();
}

void System::push(Job job) {
  {
    std::unique_lock<std::mutex> lock(queue_mutex_);
    // Only keyframes wait for room (one-way frames are skipped above when the queue fills).
    queue_cv_.wait(lock, [&] { return stop_ || int(queue_.size()) < std::max(1, config_.slam.mapping.queue_capacity); });
    queue_.push_back(std::move(job));
  }
  queue_cv_.notify_all();
}

void System::run_job(Job& job, int keyframe_iterations) {
  const auto t0 = StageClock::now();
  if (job.keyframe)
    mapper_.add_keyframe(job.keyframe, job.T_wc, keyframe_iterations);
  else
    mapper_.add_one_way_frame(job.frame, job.T_wc, job.keyframe_id);
  for (int s = 0; s < job.converge_steps && mapper_.busy(); ++s) mapper_.step(config_.slam.mapping.iterations_per_step);
  std::lock_guard<std::mutex> lock(timing_mutex_);
  timings_.mapping.push_back(ms_since(t0));
}

void System::offline_mapping() {
  std::deque<Job> jobs;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    jobs.swap(queue_);
  }
  queue_cv_.notify_all();
  for (Job& j : jobs) run_job(j, config_.slam.mapping.iterations_new_keyframe);
  // A step when there is something new or the map has not converged yet: the schedule moves on
  // and one-way frames age, as in realtime mode; a converged map with nothing new is left alone.
  if (mapper_.keyframes().empty() || (jobs.empty() && !mapper_.busy())) return;
  const auto t0 = StageClock::now();
  mapper_.step(config_.slam.mapping.iterations_per_step);
  std::lock_guard<std::mutex> lock(timing_mutex_);
  timings_.mapping.push_back(ms_since(t0));
}

void System::mapping_loop() {
  for (;;) {
    std::optional<Job> job;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      if (queue_.empty() && !stop_ && !mapper_.busy()) queue_cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (!queue_.empty()) {
        job = std::move(queue_.front());
        queue_.pop_front();
        job_running_ = true;
      } else if (stop_) {
        return;
      }
    }
    queue_cv_.notify_all();
    if (job) {
      run_job(*job, config_.slam.mapping.iterations_per_step);
      {
        std::lock_guard<std::mutex> lock(queue_mutex_);
        job_running_ = false;
      }
      queue_cv_.notify_all();
    } else if (!mapper_.keyframes().empty()) {
      const auto t0 = StageClock::now();
      mapper_.step(config_.slam.mapping.iterations_per_step);
      std::lock_guard<std::mutex> lock(timing_mutex_);
      timings_.mapping.push_back(ms_since(t0));
    }
  }
}

void System::finish() {
  stop_network_thread();  // its last keyframe is queued for mapping first
  adopt_pending_keyframe();
  if (mapping_thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      stop_ = true;  // the loop drains the queue before it returns
    }
    queue_cv_.notify_all();
    mapping_thread_.join();
  } else {
    offline_mapping();
  }
  if (!mapper_.keyframes().empty() && !localize_) mapper_.finish(config_.slam.mapping.iterations_new_keyframe * 3);
  retrack_due(0, /*all=*/true);
  finish_retracks();
}

int System::retracked() const {
  return int(std::count_if(records_.begin(), records_.end(), [](const FrameRecord& r) { return r.retracked; }));
}

void System::retrack_due(int budget, bool all) {
  finish_retracks();  // one batch at a time
  const FrontEndOptions& fe = config_.slam.front_end;
  int first_active;
  {
    std::lock_guard<std::mutex> lock(keyframes_mutex_);
    first_active = int(keyframes_.size()) - config_.slam.mapping.active_window;
  }
  std::vector<TrackingJob> jobs;
  for (int done = 0; !retrack_pending_.empty() && (all || done < budget); ++done) {
    const PendingRetrack p = retrack_pending_.front();
    const FrameRecord& r = records_[std::size_t(p.record)];
    if (!all && r.keyframe >= first_active && int(retrack_pending_.size()) <= fe.retrack_max_pending) break;
    // The last tracked frame waits: the next frame's tracking starts from its pose.
    if (!all && last_tracked_ && p.record >= *last_tracked_) break;
    retrack_pending_.pop_front();
    if (r.new_keyframe) continue;  // made a keyframe by the network thread after it was tracked
    // From the pose at the current map (T_kc kept), against a keyframe's current depth: the later
    // keyframe when it is nearer in time, else its own (finish_retracks()).
    const int next = fe.retrack_nearest_in_time ? later_keyframe_nearer_in_time(r) : -1;
    const int k = next >= 0 ? next : r.keyframe;
    std::shared_ptr<MapKeyframe> keyframe;
    std::shared_ptr<const TrackingSnapshot> own;
    {
      std::lock_guard<std::mutex> lock(keyframes_mutex_);
      keyframe = keyframes_[std::size_t(k)];
      own = keyframes_[std::size_t(r.keyframe)]->snapshot();
    }
    retracks_running_.push_back({p.record, k, {p.frame, keyframe->current_snapshot(), own->T_wk * r.T_kc}});
    jobs.push_back(retracks_running_.back().job);
  }
  if (!jobs.empty()) retracker_.start(std::move(jobs));
}

void System::finish_retracks() {
  if (!retracker_.busy()) return;
  std::vector<RunningRetrack> running;
  running.swap(retracks_running_);  // first: a batch that threw leaves nothing behind
  const std::vector<TrackingOutcome> outcomes = retracker_.wait();
  const double max_drop = config_.slam.front_end.max_inlier_drop;
  for (std::size_t j = 0; j < running.size(); ++j) {
    const RunningRetrack& run = running[j];
    FrameRecord& r = records_[std::size_t(run.record)];
    if (r.new_keyframe) continue;  // made a keyframe by the network thread meanwhile
    TrackResult t = outcomes[j].result;
    double ms = outcomes[j].ms;
    std::shared_ptr<const TrackingSnapshot> snap = run.job.snapshot;
    int k = run.keyframe;
    // A second tracking that fails or fits clearly worse leaves the first.
    auto fits = [&](const TrackResult& x) { return !x.lost && x.inlier_ratio >= r.inlier_ratio - max_drop; };
    if (!fits(t) && k != r.keyframe) {
      const auto t0 = StageClock::now();
      k = r.keyframe;
      std::shared_ptr<MapKeyframe> own;
      {
        std::lock_guard<std::mutex> lock(keyframes_mutex_);
        own = keyframes_[std::size_t(k)];
      }
      snap = own->current_snapshot();
      t = tracker_.track(*snap->problem, run.job.frame->pyramid, run.job.T_wc_init);
      ms += ms_since(t0);
    }
    if (fits(t)) {
      r.keyframe = k;
      r.T_kc = snap->T_wk.inverse() * t.T_wc;
      r.retracked = true;
    }
    std::lock_guard<std::mutex> lock(timing_mutex_);
    timings_.retrack.push_back(ms);
  }
}

int System::later_keyframe_nearer_in_time(const FrameRecord& r) const {
  std::lock_guard<std::mutex> lock(keyframes_mutex_);
  int before = -1, after = -1;  // frame ids of the keyframes made last at or before r and first after it
  int after_id = -1;
  for (const auto& kf : keyframes_) {
    const int f = kf->frame().id;
    if (f <= r.id) before = std::max(before, f);
    if (f > r.id && (after < 0 || f < after)) {
      after = f;
      after_id = kf->id();
    }
  }
  const bool tracked_against_before = before >= 0 && keyframes_[std::size_t(r.keyframe)]->frame().id == before;
  return tracked_against_before && after_id >= 0 && after - r.id < r.id - before ? after_id : -1;
}

void System::network_loop() {
  for (;;) {
    KeyframeRequest request;
    {
      std::unique_lock<std::mutex> lock(network_mutex_);
      network_cv_.wait(lock, [&] { return network_stop_ || network_request_.has_value(); });
      if (!network_request_) return;  // stopped, nothing left to make
      request = std::move(*network_request_);
      network_request_.reset();
    }
    auto kf = make_keyframe(request.frame, request.T_wc);  // tracking may use it from here on
    const int id = kf->id();
    push({std::move(kf), nullptr, request.T_wc, -1});
    {
      // Only now may the tracking thread adopt it: a one-way frame it queues after adopting
      // refers to this keyframe, so the keyframe's own job must be in the queue first.
      std::lock_guard<std::mutex> lock(network_mutex_);
      network_done_id_ = id;
    }
  }
}

void System::stop_network_thread() {
  if (!network_thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(network_mutex_);
    network_stop_ = true;
  }
  network_cv_.notify_all();
  network_thread_.join();
}

void System::adopt_pending_keyframe() {
  if (pending_keyframe_id_ < 0) return;
  {
    std::lock_guard<std::mutex> lock(network_mutex_);
    if (network_done_id_ < pending_keyframe_id_) return;
  }
  const std::shared_ptr<MapKeyframe> kf = keyframes().at(std::size_t(pending_keyframe_id_));
  FrameRecord& r = records_[std::size_t(pending_keyframe_record_)];
  if (kf->frame().id != r.id)
    throw std::logic_error("System: keyframe " + std::to_string(kf->id()) + " is not the frame it was asked for");
  r.keyframe = kf->id();
  r.T_kc = SE3d();
  r.new_keyframe = true;
  pending_keyframe_id_ = pending_keyframe_record_ = -1;
}

Trajectory System::trajectory() const {
  const MapEstimate e = mapper_.estimate();
  Trajectory t;
  for (const FrameRecord& r : records_) {
    if (r.lost || r.keyframe < 0) continue;
    const SE3d T_wk = r.keyframe < int(e.T_wk.size()) ? e.T_wk[r.keyframe] : keyframes()[r.keyframe]->snapshot()->T_wk;
    t.push_back({r.timestamp, T_wk * r.T_kc});
  }
  return t;
}

Trajectory System::keyframe_trajectory() const {
  const MapEstimate e = mapper_.estimate();
  const auto kfs = keyframes();
  Trajectory t;
  for (std::size_t k = 0; k < kfs.size() && k < e.T_wk.size(); ++k) t.push_back({kfs[k]->frame().timestamp, e.T_wk[k]});
  return t;
}

ImageF System::depth_sigma(int id) {
  const auto kf = keyframes().at(id);
  const Eigen::VectorXd code = mapper_.estimate().codes.at(id);
  if (localize_) return depth_sigma_image(*kf->network(), code, loaded_covariances_.at(id));
  return depth_sigma_image(*kf->network(), code, mapper_.code_covariance(id));
}

int System::relocalise_by_alignment(const SlamFrame& frame, TrackResult& best,
                                    std::shared_ptr<const TrackingSnapshot>& snap) {
  // The frame aligned at low resolution against every keyframe from that keyframe's pose; the few
  // best by error are refined at full resolution and the best refined alignment wins (the coarse
  // error alone picks wrong keyframes too often after a jump).
  const FrontEndOptions& fe = config_.slam.front_end;
  std::vector<std::shared_ptr<const TrackingSnapshot>> snaps;
  std::vector<const TrackingProblem*> problems;
  for (const auto& kf : keyframes()) {
    snaps.push_back(kf->current_snapshot());
    problems.push_back(snaps.back()->problem.get());
  }
  std::vector<RelocalisationResult> candidates = relocalisation_candidates(tracker_, problems, frame.pyramid);
  candidates.erase(std::find_if(candidates.begin(), candidates.end(), [](const auto& c) { return c.track.lost; }),
                   candidates.end());
  if (int(candidates.size()) > fe.relocalisation_candidates) candidates.resize(fe.relocalisation_candidates);
  int found = -1;
  for (const RelocalisationResult& c : candidates) {
    const TrackResult refined = tracker_.track(*problems[c.keyframe], frame.pyramid, c.track.T_wc);
    if (refined.lost || refined.inlier_ratio < fe.relocalisation_min_inlier_ratio) continue;
    if (!best.lost && refined.error >= best.error) continue;
    best = refined;
    snap = snaps[c.keyframe];
    found = c.keyframe;
  }
  return found;
}

void System::relocalise_in_map(const SlamFrame& frame, FrameRecord& r) {
  // As track()'s relocalisation (appearance first, then alignment), without a tracked pose.
  TrackResult best;
  best.lost = true;
  std::shared_ptr<const TrackingSnapshot> snap;
  int kf = -1;
  Relocalisation by = Relocalisation::kAppearance;
  if (appearance_) {
    const std::optional<PlaceMatch> m = appearance_->relocalise(frame, keyframes());
    if (m && m->track.inlier_ratio >= config_.slam.front_end.relocalisation_min_inlier_ratio) {
      best = m->track;
      snap = m->snapshot;
      kf = m->keyframe;
    }
  }
  if (kf < 0) {
    kf = relocalise_by_alignment(frame, best, snap);
    by = Relocalisation::kAlignment;
  }
  r.lost = kf < 0;
  if (r.lost) return;
  r.relocalised = true;
  r.relocalised_by = by;
  r.keyframe = kf;
  r.inlier_ratio = best.inlier_ratio;
  r.error = best.error;
  r.T_kc = snap->T_wk.inverse() * best.T_wc;
}

void System::load_map(const MapState& map, bool localize) {
  if (!records_.empty() || !keyframes().empty()) throw std::logic_error("System::load_map: only before the first frame");
  const net::NetConfig& c = net_.config();
  check_map_identity(map, {0, camera_, c.avg_depth, c.code_size, c.levels}, "the map");
  if (!localize && parse_factor_set(map.factors) != factor_set_)
    throw InputError("the map was made with factors " + map.factors + ", this run maps with " +
                     config_.slam.mapping.factors + " (use the same --factors, or --localize)");
  std::vector<std::shared_ptr<MapKeyframe>> kfs;
  for (const SavedKeyframe& s : map.keyframes) {
    if (int(s.pyramid.size()) < frame_levels_)
      throw InputError("the map's keyframes have " + std::to_string(s.pyramid.size()) + " pyramid levels, this run needs " +
                       std::to_string(frame_levels_) + " (track.tracker.levels)");
    auto frame = std::make_shared<SlamFrame>();
    frame->id = s.frame_id;
    frame->timestamp = s.timestamp;
    frame->colour = s.colour;
    frame->pyramid = s.pyramid;
    auto network = std::make_shared<const Keyframe>(
        df::make_keyframe(frame->pyramid, camera_, s.network, c.avg_depth, c.code_size));
    auto kf = std::make_shared<MapKeyframe>(s.id, frame, network, s.predicted_code, s.features);
    kf->publish(s.T_wk, s.code, config_.tracker.levels);
    kfs.push_back(kf);
    loaded_covariances_.push_back(s.code_covariance);
  }
  {
    // The mapping thread (realtime mode) reads the mapper's state under this lock before it sleeps.
    std::lock_guard<std::mutex> lock(queue_mutex_);
    mapper_.restore(kfs, map);
  }
  {
    std::lock_guard<std::mutex> lock(keyframes_mutex_);
    keyframes_ = kfs;
  }
  loaded_records_ = map.records;
  localize_ = localize;
}

MapState System::export_map() {
  if (localize_) throw std::logic_error("System::export_map: a localisation run does not change its map");
  MapState m;
  const net::NetConfig& c = net_.config();
  m.camera = camera_;
  m.avg_depth = c.avg_depth;
  m.code_size = c.code_size;
  m.network_levels = c.levels;
  m.factors = config_.slam.mapping.factors;
  const MapEstimate e = mapper_.estimate();
  for (const auto& kf : keyframes()) {
    if (kf->id() >= int(e.codes.size())) break;  // not mapped yet (finish() not called)
    SavedKeyframe s;
    s.id = kf->id();
    s.frame_id = kf->frame().id;
    s.timestamp = kf->frame().timestamp;
    s.colour = kf->frame().colour;
    s.pyramid = kf->frame().pyramid;
    const Keyframe& net = *kf->network();
    for (int l = 0; l < net.num_levels(); ++l) s.network.push_back({net.level(l).p0, net.level(l).J, net.level(l).log_b});
    s.predicted_code = kf->predicted_code();
    s.T_wk = e.T_wk[kf->id()];
    s.code = e.codes[kf->id()];
    s.code_covariance = mapper_.code_covariance(kf->id());
    s.features = kf->features();
    m.keyframes.push_back(std::move(s));
  }
  mapper_.export_graph(m);
  m.records = loaded_records_;
  m.records.insert(m.records.end(), records_.begin(), records_.end());
  return m;
}

}  // namespace df
