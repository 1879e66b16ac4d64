#include "slam/run_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/depth_png.h"
#include "io/image_file.h"
#include "io/ply_file.h"
#include "io/trajectory_file.h"
#include "slam/keyframe_cloud.h"

namespace df {
namespace {

/// Depth maps are written in millimetres (as ScanNet's), so σ maps read naturally too.
constexpr double kMillimetresPerMetre = 1000.0;

}  // namespace

StageSummary summarize_stage(std::vector<double> v) {
  StageSummary s;
  s.count = int(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size()))) - 1)];
  return s;
}

nlohmann::json run_summary(System& system, const RunReport& report, const std::optional<RunEvaluation>& ev) {
  const MapperStats& m = system.mapper_stats();
  nlohmann::json j;
  int tracked = 0;
  for (const FrameRecord& r : system.records()) tracked += !r.lost;
  j["frames"] = report.processed;
  j["frames_read"] = report.read;
  j["tracked"] = tracked;
  j["keyframes"] = int(system.keyframes().size());
  j["initialisation"] = system.initialisation();
  j["initial_keyframes"] = system.initial_keyframes();
  j["one_way_frames"] = m.one_way_frames;
  j["one_way_marginalised"] = m.marginalised;
  j["lost"] = system.lost();
  j["relocalised"] = system.relocalised();
  j["retracked"] = system.retracked();
  // Each relocalisation: the frame, how many frames just before it were lost, and which path found it.
  nlohmann::json relocalisations = nlohmann::json::array();
  int lost_run = 0;
  for (const FrameRecord& r : system.records()) {
    if (r.relocalised)
      relocalisations.push_back({{"frame", r.id},
                                 {"lost_frames_before", lost_run},
                                 {"by", to_string(r.relocalised_by)},
                                 {"keyframe", r.keyframe}});
    lost_run = r.lost ? lost_run + 1 : 0;
  }
  j["relocalisations"] = relocalisations;
  j["dropped"] = report.dropped;
  j["skipped"] = report.skipped;
  j["interrupted"] = report.interrupted;
  j["loops_local"] = m.loops_local;
  j["loop_candidates_local"] = m.loop_attempts;
  j["loops_global"] = m.global_loops.closed;
  j["loop_candidates"] = m.global_loops.candidates;
  j["loops_rejected"] = m.global_loops.rejected;
  nlohmann::json loops = nlohmann::json::array();
  for (const LoopRecord& l : m.global_loops.loops)
    loops.push_back({{"frame", l.frame},
                     {"keyframe", l.keyframe},
                     {"candidate", l.candidate},
                     {"score", l.score},
                     {"matches", l.matches},
                     {"pnp_inliers", l.pnp_inliers},
                     {"inlier_ratio", l.inlier_ratio},
                     {"correction_cm", 100 * l.correction_m},
                     {"correction_deg", l.correction_deg}});
  j["loops"] = loops;
  j["loop_rejections"] = m.global_loops.rejections;
  j["reprojection_matches"] = m.matches;
  j["mapping_steps"] = m.steps;
  j["solver_iterations"] = m.iterations;
  j["solver_rejected_steps"] = m.rejected_steps;
  j["solver_linearisations"] = m.factors_relinearized;
  j["solver_failed"] = m.failed;
  j["wall_s"] = report.wall_s;
  j["fps"] = report.processed / std::max(1e-9, report.wall_s);
  const StageTimings& t = system.timings();
  auto stage = [](const std::vector<double>& v) {
    const StageSummary s = summarize_stage(v);
    return nlohmann::json{{"median", s.median}, {"p95", s.p95}, {"count", s.count}};
  };
  j["timing_ms"] = {{"rectify", stage(report.rectify_ms)}, {"track", stage(t.track)},
                    {"network", stage(t.network)},         {"mapping", stage(t.mapping)},
                    {"features", stage(t.features)},       {"snapshot", stage(t.snapshot)},
                    {"retrack", stage(t.retrack)}};
  j["mapping_breakdown_ms"] = {{"linearize", m.solver.linearize},   {"assemble", m.solver.assemble},
                                {"factorize", m.solver.factorize},   {"solve", m.solver.solve},
                                {"evaluate", m.solver.evaluate},     {"structure", m.solver.structure},
                                {"publish_snapshots", m.publish_ms}, {"marginalise", m.marginalise_ms},
                                {"local_loops", m.loops_ms},         {"matching", m.matching_ms},
                                {"global_loops", m.global_loops.ms}};
  if (!report.warnings.empty()) j["warnings"] = report.warnings;
  if (ev) {
    nlohmann::json e{{"ate_sim3_rmse_m", ev->ate_sim3_rmse_m}, {"ate_scale", ev->ate_scale},
                     {"ate_pairs", ev->ate_pairs},             {"rpe_trans_rmse_m", ev->rpe_trans_rmse_m},
                     {"rpe_rot_rmse_deg", ev->rpe_rot_rmse_deg}, {"rpe_pairs", ev->rpe_pairs},
                     {"path_length_m", ev->path_length_m}};
    if (ev->depth_absrel) {
      e["depth_absrel"] = *ev->depth_absrel;
      e["depth_pc110"] = *ev->depth_pc110;
      e["depth_keyframes"] = ev->depth_keyframes;
    }
    if (ev->depth_scale) e["depth_scale"] = *ev->depth_scale;
    j["eval"] = e;
  }
  return j;
}

void write_run_outputs(const std::string& dir, System& system, const nlohmann::json& summary,
                       const OutputOptions& o) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  write_tum_trajectory(root / "trajectory.txt", system.trajectory());
  write_tum_trajectory(root / "keyframes.txt", system.keyframe_trajectory());
  std::string lost = "# frames that were not tracked: index timestamp reason\n";
  for (const FrameRecord& r : system.records())
    if (r.lost) {
      char line[96];
      std::snprintf(line, sizeof line, "%d %.6f %s\n", r.id, r.timestamp, r.textureless ? "textureless" : "lost");
      lost += line;
    }
  write_file_atomic(root / "lost_frames.txt", lost);

  fs::create_directories(root / "keyframes");
  const MapEstimate e = system.estimate();
  PointCloud cloud;
  for (const auto& kf : system.keyframes()) {
    if (kf->id() >= int(e.codes.size())) continue;
    char name[32];
    std::snprintf(name, sizeof name, "%06d", kf->id());
    const ImageF depth = kf->network()->depth_image(0, e.codes[kf->id()]);
    const ImageF sigma = system.depth_sigma(kf->id());
    write_png((root / "keyframes" / (std::string(name) + "_rgb.png")).string(), kf->frame().colour);
    write_depth_png((root / "keyframes" / (std::string(name) + "_depth.png")).string(), depth, kMillimetresPerMetre);
    write_depth_png((root / "keyframes" / (std::string(name) + "_sigma.png")).string(), sigma, kMillimetresPerMetre);
    add_keyframe_points(cloud, kf->network()->level(0).camera, depth, sigma, kf->frame().colour, e.T_wk[kf->id()], o);
  }
  write_ply((root / "map.ply").string(), cloud);
  write_file_atomic(root / "summary.json", summary.dump(2) + "\n");
}

}  // namespace df
