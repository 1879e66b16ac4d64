#include "apps/live_view.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "core/error.h"
#include "eval/ate.h"
#include "factors/keyframe.h"
#include "io/interrupt_cleanup.h"
#include "slam/map_keyframe.h"
#include "slam/run_outputs.h"
#include "viz/live_page.h"
#include "viz/live_publisher.h"
#include "viz/resource_store.h"
#include "viz/three_sources.h"
#include "viz/viewer_server.h"

namespace df::app {
namespace {

bool is_loopback(const std::string& address) {
  return address == "127.0.0.1" || address == "::1" || address == "localhost";
}

const char* edge_kind(const GraphEdge& e) {
  if (e.loop) return "loop";
  switch (e.kind) {
    case EdgeKind::kPhotometric: return "photometric";
    case EdgeKind::kReprojection: return "reprojection";
    case EdgeKind::kGeometric: return "geometric";
    case EdgeKind::kOneWay: return "one_way";
    case EdgeKind::kRelativePose: return "loop";  // only global loops add relative-pose edges
  }
  return "?";
}

LiveFrameState frame_state(const FrameRecord& r) {
  if (r.lost) return LiveFrameState::kLost;
  if (r.relocalised) return LiveFrameState::kRelocalised;
  if (r.new_keyframe) return LiveFrameState::kKeyframe;
  if (r.one_way) return LiveFrameState::kOneWay;
  return LiveFrameState::kTracked;
}

nlohmann::json stage(const std::vector<double>& samples) {
  const StageSummary s = summarize_stage(samples);
  return {{"median", s.median}, {"p95", s.p95}, {"count", s.count}};
}

/// The keyframe's decoded depth at `code` as points in its own camera frame, every stride-th pixel.
LiveCloud keyframe_cloud(const MapKeyframe& kf, const ImageF& depth, int stride) {
  LiveCloud cloud;
  const PinholeCamera& cam = kf.network()->level(0).camera;
  const ImageRgb8& colour = kf.frame().colour;
  for (int y = 0; y < depth.height(); y += stride)
    for (int x = 0; x < depth.width(); x += stride) {
      const float d = depth(x, y);
      if (!(d > 0)) continue;
      const Eigen::Vector3d p = cam.unproject(Eigen::Vector2d(x, y), double(d));
      for (int k = 0; k < 3; ++k) cloud.xyz.push_back(float(p[k]));
      const Rgb8 c = colour.contains(x, y) ? colour(x, y) : Rgb8{180, 180, 180};
      cloud.rgb.insert(cloud.rgb.end(), {c.r, c.g, c.b});
    }
  return cloud;
}

}  // namespace

LiveView::LiveView(const LiveViewSettings& settings, const std::string& title)
    : settings_(settings), store_(std::make_unique<ResourceStore>()) {
  publisher_ = std::make_unique<LivePublisher>(*store_, settings_.viz);
  const ThreeSources three = read_three_sources();
  if (!three.available()) std::cerr << "dfslam run --view: warning: the 3-D view is unavailable: " << three.missing << "\n";
  put_live_page(*store_, title, three);
  if (!is_loopback(settings_.bind))
    std::cerr << "\n*** WARNING: dfslam run --view listens on " << settings_.bind
              << ", not on localhost: anyone who can reach this machine can watch this run. ***\n\n";
  server_ = std::make_unique<ViewerServer>(*store_);
  server_->start(settings_.bind, settings_.port);
  std::cout << "dfslam run: live viewer at " << url() << std::endl;
}

LiveView::~LiveView() = default;

int LiveView::port() const { return server_->port(); }

std::string LiveView::url() const {
  const std::string host = settings_.bind.find(':') != std::string::npos ? "[" + settings_.bind + "]" : settings_.bind;
  return "http://" + host + ":" + std::to_string(port()) + "/";
}

bool LiveView::wait_for_client(const std::atomic<bool>& stop) {
  std::cout << "dfslam run: waiting for a browser at " << url() << " before the first frame (--view-wait)" << std::endl;
  while (!stop.load() && server_->version_requests() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return !stop.load();
}

void LiveView::serve_until_interrupted(double max_s, const std::atomic<bool>& stop) {
  if (max_s < 0)
    std::cout << "dfslam run: the live viewer keeps serving the final map at " << url() << " (Ctrl-C stops)" << std::endl;
  const auto t0 = std::chrono::steady_clock::now();
  while (!stop.load() &&
         (max_s < 0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < max_s))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

void LiveView::on_progress(System& system, const RunProgress& progress, const ImageRgb8& current_frame,
                           bool mapping_on_this_thread) {
  publish(system, progress, current_frame, mapping_on_this_thread, false);
}

void LiveView::on_finished(System& system, const RunReport& report, const ImageRgb8& current_frame) {
  RunProgress p;
  p.frame = report.read;
  p.fps = report.processed / std::max(1e-9, report.wall_s);
  p.keyframes = int(system.keyframes().size());
  p.lost = system.lost();
  p.dropped = report.dropped;
  publish(system, p, current_frame, true, true);
}

void LiveView::publish(System& system, const RunProgress& progress, const ImageRgb8& current_frame,
                       bool mapping_safe, bool finished) {
  const auto t0 = std::chrono::steady_clock::now();
  LiveUpdate u;
  u.camera = system.camera();
  u.phase = finished ? "finished" : "running";
  const std::vector<FrameRecord>& records = system.records();
  const auto keyframes = system.keyframes();
  const MapEstimate estimate = system.estimate();

  for (std::size_t i = frames_sent_; i < records.size(); ++i) {
    const FrameRecord& r = records[i];
    LiveFrame f;
    f.id = r.id;
    f.timestamp = r.timestamp;
    f.keyframe = r.lost ? -1 : r.keyframe;
    f.t_kc = r.T_kc.translation();
    f.state = frame_state(r);
    u.new_frames.push_back(f);
  }
  frames_sent_ = records.size();
  if (!records.empty()) {
    u.current_frame_id = records.back().id;
    u.current_state = frame_state(records.back());
  }
  if (!current_frame.empty()) u.current_frame = current_frame;

  // Poses and codes from the mapper's estimate (as the trajectory; offline, a keyframe's snapshot
  // is rebuilt only when tracking uses it, so its code can lag the map's): the cloud is sent again
  // only if the code moved.
  sent_codes_.resize(keyframes.size());
  for (const auto& kf : keyframes) {
    const int id = kf->id();
    const auto snapshot = kf->snapshot();
    LiveKeyframe k;
    k.id = id;
    k.version = snapshot->version;
    k.T_wk = id < int(estimate.T_wk.size()) ? estimate.T_wk[id] : snapshot->T_wk;
    u.keyframes.push_back(k);
    const Eigen::VectorXd& code = id < int(estimate.codes.size()) ? estimate.codes[id] : snapshot->code;
    const double tolerance = finished ? 0.0 : settings_.viz.cloud_code_tolerance;
    const bool moved =
        sent_codes_[id].size() != code.size() || (sent_codes_[id] - code).cwiseAbs().maxCoeff() > tolerance;
    const bool newest = id + 1 == int(keyframes.size());
    if (!moved && !(newest && finished)) continue;
    const ImageF depth = kf->network()->depth_image(0, code);
    if (moved) {
      u.clouds[id] = keyframe_cloud(*kf, depth, std::max(1, settings_.viz.cloud_stride));
      sent_codes_[id] = code;
    }
    if (newest) {
      u.depth_keyframe = id;
      u.depth = depth;
      // σ from the code's marginal covariance: the mapper's solver is this thread's in offline mode
      // (a covariance query factorises H but moves no estimate, so the run is the same with or
      // without a viewer); in --realtime it belongs to the mapping thread until the end.
      if (mapping_safe) try {
          u.sigma = system.depth_sigma(id);
        } catch (const std::exception& e) {
          std::cerr << "dfslam run --view: no depth sigma for keyframe " << id << ": " << e.what() << "\n";
        }
    }
  }

  // The edges as of the last mapping step: the mapper's own copy (its estimate), safe to read in
  // --realtime too, where the mapping thread owns the graph.
  std::vector<LiveEdge> edges;
  for (const GraphEdge& e : estimate.edges)
    if (e.kind != EdgeKind::kOneWay) edges.push_back({e.i, e.j, edge_kind(e)});
  u.edges = std::move(edges);

  int one_way = 0, relocalised = 0;
  for (const FrameRecord& r : records) one_way += r.one_way, relocalised += r.relocalised;
  nlohmann::json& n = u.numbers;
  n["frames"] = progress.frame;
  if (progress.total > 0) n["of_frames"] = progress.total;
  n["processed"] = records.size();
  n["fps"] = progress.fps;
  n["keyframes"] = keyframes.size();
  n["one_way_frames"] = one_way;
  n["lost"] = system.lost();
  n["relocalised"] = system.relocalised();
  n["dropped"] = progress.dropped;
  n["loops_local"] = estimate.loops_local;
  n["mapping_steps"] = estimate.steps;
  if (groundtruth_) {
    n["ate_sim3_rmse_m"] = nullptr;
    EvalOptions ate_options;
    ate_options.alignment = "sim3";
    try {
      const Trajectory estimate = system.trajectory();
      const AteResult ate = evaluate_ate(*groundtruth_, estimate, ate_options);
      n["ate_sim3_rmse_m"] = ate.error.rmse;
      n["ate_pairs"] = ate.error.count;
      // The ground truth so far, drawn where the alignment puts it in the estimate's frame.
      double newest = estimate.front().timestamp;
      for (const StampedPose& p : estimate) newest = std::max(newest, p.timestamp);
      const Sim3d to_estimate = ate.transform.inverse();
      for (const StampedPose& p : *groundtruth_)
        if (p.timestamp <= newest) u.groundtruth.push_back(to_estimate * p.T_wc.translation());
    } catch (const InputError&) {
      // too few frames yet to align
    }
  }
  n["sent_bytes_previous_update"] = publisher_->last().total();

  // Stages written on this thread are always readable; the mapping stage only where it runs here.
  const StageTimings& t = system.timings();
  u.stages = {{"track", stage(t.track)}, {"network", stage(t.network)}, {"features", stage(t.features)},
              {"snapshot", stage(t.snapshot)}};
  if (mapping_safe) u.stages["mapping"] = stage(t.mapping);

  publisher_->publish(u);
  bytes_max_ = std::max(bytes_max_, publisher_->last().total());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!finished) publish_ms_.push_back(ms);  // the end's σ is not part of the run's time
}

void LiveView::set_groundtruth(Trajectory groundtruth) {
  // In time order, so that the line drawn from it follows the camera. std::sort, not stable_sort:
  // stable_sort's temporary buffer is not aligned for Eigen's vectorised members of SE3d (it
  // crashed with AVX-512 moves).
  std::sort(groundtruth.begin(), groundtruth.end(),
            [](const StampedPose& a, const StampedPose& b) { return a.timestamp < b.timestamp; });
  groundtruth_ = std::move(groundtruth);
}

std::string LiveView::traffic_summary() const {
  char text[600];
  const int n = std::max(1, publisher_->updates());
  const LivePublishStats& t = publisher_->total();
  const StageSummary s = summarize_stage(publish_ms_);
  std::snprintf(text, sizeof text,
                "live viewer: %d updates put %.1f kB each on average (largest %.1f kB): state %.1f, frames %.2f, "
                "clouds %.1f (%d sent), images %.1f kB per update; publishing on the run's thread %.1f ms median, "
                "%.1f ms at most per update",
                publisher_->updates(), publisher_->bytes_total() / 1e3 / n, bytes_max_ / 1e3, t.state / 1e3 / n,
                t.frames / 1e3 / n, t.clouds / 1e3 / n, t.clouds_sent, t.images / 1e3 / n, s.median,
                publish_ms_.empty() ? 0.0 : *std::max_element(publish_ms_.begin(), publish_ms_.end()));
  return text;
}

}  // namespace df::app
