#include "apps/run_job.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "io/atomic_folder.h"
#include "io/interrupt_cleanup.h"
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

/// A folder that `dfslam run` wrote (it may be replaced with --force); anything else is the user's.
bool is_run_output(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p / "summary.json", ec) && fs::exists(p / "trajectory.txt", ec);
}

}  // namespace

RunResult run_slam(Context& ctx, const RunArgs& a) {
  if (a.out.empty()) throw UsageError("--out: an empty path");
  AtomicFolder staged(a.out, a.force ? Overwrite::kYes : Overwrite::kNo, is_run_output);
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
  sc.place = ctx.config.place;
  System system(sc, network, a.realtime ? RunMode::kRealtime : RunMode::kOffline);
  const FramePipeline pipeline(seq->calibration().colour, system.camera(), system.frame_levels(),
                               seq->calibration().source.empty() ? a.source : seq->calibration().source);

  RunSettings rs;
  rs.realtime = a.realtime || seq->is_live();
  rs.first_frame = a.first;
  rs.max_frames = a.max_frames;
  std::atomic<bool> stop{false};
  rs.stop = &stop;
  const GracefulStop graceful(stop);  // SIGINT / SIGTERM: stop, then write the outputs so far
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
               "skipped %d, local loops %d, global loops %d (%d candidates, %d rejected)\n",
               s["frames"].get<int>(), s["tracked"].get<int>(), s["keyframes"].get<int>(),
               s["one_way_frames"].get<int>(), s["lost"].get<int>(), s["relocalised"].get<int>(),
               s["dropped"].get<int>(), s["skipped"].get<int>(), s["loops_local"].get<int>(),
               s["loops_global"].get<int>(), s["loop_candidates"].get<int>(), s["loops_rejected"].get<int>());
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
