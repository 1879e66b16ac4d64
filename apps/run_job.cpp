#include "apps/run_job.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "io/open_sequence.h"
#include "net/depth_net.h"
#include "slam/frame.h"
#include "slam/run_evaluation.h"
#include "slam/run_outputs.h"
#include "slam/sequence_runner.h"
#include "slam/system.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;

// The one process-wide flag: a signal handler can only reach a global, and it only asks the run
// loop to stop; everything else stays in the run's own objects.
std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested.store(true); }

/// Installs SIGINT / SIGTERM handlers for the lifetime of a run, restoring the old ones after.
class StopOnSignal {
 public:
  StopOnSignal() {
    g_stop_requested.store(false);
    old_int_ = std::signal(SIGINT, request_stop);
    old_term_ = std::signal(SIGTERM, request_stop);
  }
  ~StopOnSignal() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

/// A folder that `dfslam run` wrote (it may be replaced with --force); anything else is the user's.
bool is_run_output(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && (fs::exists(p / "summary.json", ec) || fs::is_empty(p, ec));
}

/// The output folder is built in a sibling staging folder and renamed into place at the end.
class StagedFolder {
 public:
  StagedFolder(const std::string& out, bool force) : target_(out) {
    if (out.empty()) throw UsageError("--out: an empty path");
    std::error_code ec;
    if (fs::exists(target_, ec)) {
      if (!force) throw UsageError("--out: " + out + " exists (use --force to replace it)");
      if (!is_run_output(target_))
        throw UsageError("--out: " + out + " exists and is not the output of dfslam run; not replacing it even with --force");
    }
    fs::path parent = target_.parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec)) throw InputError(out, "its folder " + parent.string() + " does not exist");
    staging_ = parent / (target_.filename().string() + ".partial-" + std::to_string(::getpid()));
    fs::remove_all(staging_, ec);
    if (!fs::create_directory(staging_, ec))
      throw InputError(out, "cannot create the staging folder " + staging_.string() + ": " + ec.message());
  }
  ~StagedFolder() {
    std::error_code ec;
    if (!committed_) fs::remove_all(staging_, ec);
  }
  const fs::path& path() const { return staging_; }
  void commit() {
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_, ec)) {
      old = target_.string() + ".old-" + std::to_string(::getpid());
      fs::rename(target_, old, ec);
      if (ec) throw InputError(target_.string(), "cannot move the previous output aside: " + ec.message());
    }
    fs::rename(staging_, target_, ec);
    if (ec) {
      if (!old.empty()) fs::rename(old, target_);
      throw InputError(target_.string(), "cannot rename the finished output into place: " + ec.message());
    }
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
  }

 private:
  fs::path target_, staging_;
  bool committed_ = false;
};

}  // namespace

RunResult run_slam(Context& ctx, const RunArgs& a) {
  StagedFolder staged(a.out, a.force);
  std::optional<DatasetKind> kind;
  if (!a.kind.empty()) kind = dataset_kind_from_string(a.kind);
  std::optional<std::string> calib;
  if (!a.calib.empty()) calib = a.calib;
  const auto seq = open_sequence(a.source, ctx.config.io, kind, calib);
  if (a.eval && !seq->is_indexed()) throw UsageError("--eval needs a dataset with ground truth, not a stream");

  net::NetOptions no = ctx.config.net;
  if (!a.model.empty()) no.model = a.model;
  const net::DepthNet network = net::DepthNet::load(no.model.empty() ? net::default_model_path() : no.model, no);

  SystemConfig sc;
  sc.slam = ctx.config.slam;
  if (!a.factors.empty()) sc.slam.mapping.factors = a.factors;
  sc.tracker = ctx.config.track.tracker;
  sc.factors = ctx.config.factors;
  sc.features = ctx.config.features;
  sc.graph = ctx.config.graph;
  System system(sc, network, a.realtime ? RunMode::kRealtime : RunMode::kOffline);
  const FramePipeline pipeline(seq->calibration().colour, system.camera(), system.frame_levels(),
                               seq->calibration().source.empty() ? a.source : seq->calibration().source);

  RunSettings rs;
  rs.realtime = a.realtime || seq->is_live();
  rs.first_frame = a.first;
  rs.max_frames = a.max_frames;
  rs.stop = &g_stop_requested;
  StopOnSignal signals;
  const bool tty = ::isatty(STDERR_FILENO);
  auto progress = [&](const RunProgress& p) {
    if (a.quiet) return;
    if (p.total > 0)
      std::fprintf(stderr, "%sframe %d/%d  %.1f fps  keyframes %d  lost %d  dropped %d%s", tty ? "\r" : "", p.frame,
                   p.total, p.fps, p.keyframes, p.lost, p.dropped, tty ? "   " : "\n");
    else
      std::fprintf(stderr, "%sframe %d  %.1f fps  keyframes %d  lost %d  dropped %d%s", tty ? "\r" : "", p.frame,
                   p.fps, p.keyframes, p.lost, p.dropped, tty ? "   " : "\n");
    std::fflush(stderr);
  };
  const RunReport report = run_sequence(*seq, pipeline, system, rs, progress);
  if (!a.quiet && tty) std::fprintf(stderr, "\n");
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
  write_run_outputs(staged.path().string(), system, result.summary, ctx.config.slam.output);
  staged.commit();
  result.out = a.out;
  return result;
}

void print_run_result(const RunResult& r, std::FILE* out) {
  const nlohmann::json& s = r.summary;
  std::fprintf(out, "frames %d (tracked %d), keyframes %d, one-way frames %d, lost %d, relocalised %d, dropped %d, "
               "skipped %d, local loops %d\n",
               s["frames"].get<int>(), s["tracked"].get<int>(), s["keyframes"].get<int>(),
               s["one_way_frames"].get<int>(), s["lost"].get<int>(), s["relocalised"].get<int>(),
               s["dropped"].get<int>(), s["skipped"].get<int>(), s["loops_local"].get<int>());
  std::fprintf(out, "wall %.2f s, %.1f frames/s; median / p95 [ms]:", s["wall_s"].get<double>(), s["fps"].get<double>());
  for (const char* stage : {"rectify", "track", "network", "features", "mapping"}) {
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
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "outputs in %s\n", r.out.c_str());
}

}  // namespace df::app
