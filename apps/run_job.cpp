#include "apps/run_job.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "io/atomic_folder.h"
#include "io/interrupt_cleanup.h"
#include "io/open_sequence.h"
#include "net/depth_net.h"
#include "slam/frame.h"
#include "slam/map_file.h"
#include "slam/map_state.h"
#include "slam/run_evaluation.h"
#include "slam/run_outputs.h"
#include "slam/sequence_runner.h"
#include "slam/system.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;

/// A folder that `dfslam run` wrote (it may be replaced with --force); anything else is the user's.
bool is_run_output(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p / "summary.json", ec) && fs::exists(p / "trajectory.txt", ec);
}

/// A map file --save-map may replace with --force: one that dfslam wrote (anything else is the user's).
bool is_map_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  std::ifstream in(p, std::ios::binary);
  char head[7] = {};
  return in.read(head, sizeof head) && std::string(head, sizeof head) == "DFSLMAP";
}

}  // namespace

RunResult run_slam(Context& ctx, const RunArgs& a) {
  if (a.out.empty()) throw UsageError("--out: an empty path");
  if (a.localize && a.load_map.empty()) throw UsageError("--localize needs --load-map FILE (the map to localise in)");
  if (a.localize && !a.save_map.empty())
    throw UsageError("--save-map with --localize: a localisation run does not change its map");
  if (!a.save_map.empty()) {
    std::error_code ec;
    if (a.force && fs::exists(a.save_map, ec) && !is_map_file(a.save_map))
      throw InputError(a.save_map, "exists and is not a dfslam map: not replaced, even with --force");
    check_output_file(a.save_map, a.force ? Overwrite::kYes : Overwrite::kNo);
  }
  AtomicFolder staged(a.out, a.force ? Overwrite::kYes : Overwrite::kNo, is_run_output);
  std::optional<DatasetKind> kind;
  if (!a.kind.empty()) kind = dataset_kind_from_string(a.kind);
  std::optional<std::string> calib;
  if (!a.calib.empty()) calib = a.calib;
  const auto seq = open_sequence(a.source, ctx.config.io, kind, calib);
  if (a.eval && !seq->is_indexed()) throw UsageError("--eval needs a dataset with ground truth, not a stream");
  // The viewer first: a port in use is refused before any work, and a browser can connect while
  // the network loads.
  std::unique_ptr<LiveView> live;
  if (a.view) {
    LiveViewSettings settings = a.view_settings;
    settings.viz = ctx.config.live;
    live = std::make_unique<LiveView>(settings, "dfslam run " + a.source + " (live)");
    if (a.eval) {
      Trajectory gt;
      for (std::size_t i = 0; i < seq->size(); ++i)
        if (seq->info(i).T_wc) gt.push_back({seq->info(i).timestamp, *seq->info(i).T_wc});
      live->set_groundtruth(std::move(gt));
    }
  }
  net::NetOptions no = ctx.config.net;
  if (!a.model.empty()) no.model = a.model;
  const std::string model = no.model.empty() ? net::default_model_path() : no.model;
  const net::DepthNet network = net::DepthNet::load(model, no);
  const std::uint64_t model_hash = model_folder_hash(model);
  std::optional<MapState> loaded;
  if (!a.load_map.empty()) {
    loaded = load_map_file(a.load_map);
    const net::NetConfig& nc = network.config();
    check_map_identity(*loaded, {model_hash, nc.camera(0), nc.avg_depth, nc.code_size, nc.levels}, a.load_map);
  }

  SystemConfig sc;
  sc.slam = ctx.config.slam;
  if (!a.factors.empty()) sc.slam.mapping.factors = a.factors;
  sc.tracker = ctx.config.track.tracker;
  sc.factors = ctx.config.factors;
  sc.features = ctx.config.features;
  sc.graph = ctx.config.graph;
  sc.place = ctx.config.place;
  System system(sc, network, a.realtime ? RunMode::kRealtime : RunMode::kOffline);
  if (loaded) {
    try {
      system.load_map(*loaded, a.localize);
    } catch (const InputError& e) {
      throw InputError(a.load_map, e.what());
    }
    loaded.reset();  // the system holds what it needs
  }
  const FramePipeline pipeline(seq->calibration().colour, system.camera(), system.frame_levels(),
                               seq->calibration().source.empty() ? a.source : seq->calibration().source);

  RunSettings rs;
  rs.realtime = a.realtime || seq->is_live();
  const bool mapping_on_this_thread = !a.realtime;  // System's RunMode (the runner may still pace frames)
  rs.first_frame = a.first;
  rs.max_frames = a.max_frames;
  std::atomic<bool> stop{false};
  rs.stop = &stop;
  const GracefulStop graceful(stop);  // SIGINT / SIGTERM: stop, then write the outputs so far
  const bool tty = ::isatty(STDERR_FILENO);
  auto progress = [&](const RunProgress& p) {
    if (live) live->on_progress(system, p, p.colour ? *p.colour : ImageRgb8(), mapping_on_this_thread);
    if (a.quiet) return;
    if (p.total > 0)
      std::fprintf(stderr, "%sframe %d/%d  %.1f fps  keyframes %d  lost %d  dropped %d%s", tty ? "\r" : "", p.frame,
                   p.total, p.fps, p.keyframes, p.lost, p.dropped, tty ? "   " : "\n");
    else
      std::fprintf(stderr, "%sframe %d  %.1f fps  keyframes %d  lost %d  dropped %d%s", tty ? "\r" : "", p.frame,
                   p.fps, p.keyframes, p.lost, p.dropped, tty ? "   " : "\n");
    std::fflush(stderr);
  };
  if (live && a.view_wait) live->wait_for_client(stop);  // a stop here ends the run at its first frame
  const RunReport report = run_sequence(*seq, pipeline, system, rs, progress);
  if (!a.quiet && tty) std::fprintf(stderr, "\n");
  if (live) live->on_finished(system, report, report.last_colour);
  if (report.interrupted) spdlog::warn("interrupted after {} frames: writing the outputs of those", report.read);

  int tracked = 0;
  for (const FrameRecord& r : system.records()) tracked += !r.lost;
  if (tracked == 0) throw InputError(a.source, "no frame could be tracked (" + std::to_string(system.lost()) +
                                                   " lost: blank images, or nothing to see?)");
  std::optional<RunEvaluation> ev;
  if (a.eval) ev = evaluate_run(*seq, pipeline, system, ctx.config.eval);
  RunResult result;
  result.summary = run_summary(system, report, ev);
  result.summary["source"] = a.source;
  result.summary["factors"] = sc.slam.mapping.factors;
  result.summary["mode"] = a.realtime ? "realtime" : "offline";
  if (!a.load_map.empty()) result.summary["map_loaded"] = a.load_map;
  if (a.localize) result.summary["localize"] = true;
  if (!a.save_map.empty()) result.summary["map_saved"] = a.save_map;
  const PinholeCamera& cam = system.camera();  // the network camera: the report's frustums
  result.summary["camera"] = {{"fx", cam.fx}, {"fy", cam.fy}, {"cx", cam.cx}, {"cy", cam.cy},
                              {"width", cam.width}, {"height", cam.height}};
  write_run_outputs(staged.path().string(), system, result.summary, ctx.config.slam.output);
  if (!a.save_map.empty()) {
    MapState map = system.export_map();
    map.model_hash = model_hash;
    save_map_file(a.save_map, map, a.force ? Overwrite::kYes : Overwrite::kNo);
  }
  if (live) {
    result.stop_serving = std::make_shared<std::atomic<bool>>(false);
    result.serving = std::make_shared<GracefulStop>(*result.stop_serving);
  }
  staged.commit();
  result.out = a.out;
  result.live = std::move(live);
  return result;
}

void print_run_result(const RunResult& r, std::FILE* out) {
  const nlohmann::json& s = r.summary;
  std::fprintf(out, "frames %d (tracked %d), keyframes %d, one-way frames %d, lost %d, relocalised %d, dropped %d, "
               "skipped %d, local loops %d, global loops %d (%d candidates, %d rejected)\n",
               s["frames"].get<int>(), s["tracked"].get<int>(), s["keyframes"].get<int>(),
               s["one_way_frames"].get<int>(), s["lost"].get<int>(), s["relocalised"].get<int>(),
               s["dropped"].get<int>(), s["skipped"].get<int>(), s["loops_local"].get<int>(),
               s["loops_global"].get<int>(), s["loop_candidates"].get<int>(), s["loops_rejected"].get<int>());
  if (s["initialisation"] == "multi")
    std::fprintf(out, "started by a multi-frame initialisation (%d keyframes optimised together)\n",
                 s["initial_keyframes"].get<int>());
  std::fprintf(out, "wall %.2f s, %.1f frames/s; median / p95 [ms]:", s["wall_s"].get<double>(), s["fps"].get<double>());
  for (const char* stage : {"rectify", "track", "network", "features", "mapping", "retrack"}) {
    const auto& t = s["timing_ms"][stage];
    std::fprintf(out, " %s %.2f / %.2f", stage, t["median"].get<double>(), t["p95"].get<double>());
  }
  std::fprintf(out, "\n");
  if (s.contains("eval")) {
    const auto& e = s["eval"];
    std::fprintf(out, "eval: ATE (Sim3) RMSE %.4f m over %d poses (scale %.3f, path %.2f m); RPE %.4f m, %.3f deg",
                 e["ate_sim3_rmse_m"].get<double>(), e["ate_pairs"].get<int>(), e["ate_scale"].get<double>(),
                 e["path_length_m"].get<double>(), e["rpe_trans_rmse_m"].get<double>(),
                 e["rpe_rot_rmse_deg"].get<double>());
    if (e.contains("depth_absrel"))
      std::fprintf(out, "; keyframe depth absrel %.3f, pc110 %.3f (%d keyframes)", e["depth_absrel"].get<double>(),
                   e["depth_pc110"].get<double>(), e["depth_keyframes"].get<int>());
    if (e.contains("depth_scale"))
      std::fprintf(out, " (the keyframes' own depth scale %.3f)", e["depth_scale"].get<double>());
    std::fprintf(out, "\n");
  }
  if (s.contains("map_saved")) std::fprintf(out, "map saved to %s\n", s["map_saved"].get<std::string>().c_str());
  if (r.live) std::fprintf(out, "%s\n", r.live->traffic_summary().c_str());
  std::fprintf(out, "outputs in %s\n", r.out.c_str());
}

}  // namespace df::app
