// `dfslam map info FILE`: what a saved map holds (slam/map_file.h): keyframes, frames, the graph's
// pairs, factors and priors, file size, format version, the network's hash and the camera.
// `dfslam map export FILE --ply OUT`: the map's fused coloured point cloud, as `dfslam run` writes
// it into map.ply, without re-running (the saved depth, code covariance and poses).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "core/error.h"
#include "io/ply_file.h"
#include "slam/map_file.h"
#include "slam/map_state.h"

namespace df::app {
namespace {

struct MapArgs {
  std::string file, ply;
  bool force = false;
};

void map_info_command(const MapArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const MapState m = load_map_file(a.file);
  const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const MapInfo i = map_info(m);
  const auto bytes = std::filesystem::file_size(a.file);
  std::printf("map:          %s\n", a.file.c_str());
  std::printf("format:       version %u, %.1f MB (%llu bytes), loaded in %.0f ms\n", kMapFileVersion, bytes / 1e6,
              static_cast<unsigned long long>(bytes), load_ms);
  std::printf("network:      model hash %s, code size %d, %d levels, a = %g m\n", hash_hex(m.model_hash).c_str(),
              m.code_size, m.network_levels, m.avg_depth);
  std::printf("camera:       %dx%d  fx %g  fy %g  cx %g  cy %g [pixels]\n", m.camera.width, m.camera.height, m.camera.fx,
              m.camera.fy, m.camera.cx, m.camera.cy);
  std::printf("keyframes:    %d (%d BRISK keypoints)\n", i.keyframes, i.keypoints);
  std::printf("frames:       %d (%d tracked)\n", i.frames, i.tracked);
  std::printf("graph:        factors %s; %d keyframe pairs (%d with reprojection, %d with geometric factors, %d loops), "
              "%d linear priors, %d factors in all\n",
              m.factors.c_str(), i.pairs, i.reprojection_pairs, i.geometric_pairs, i.loop_pairs, i.priors, i.factors);
}

void map_export_command(Context& ctx, const MapArgs& a) {
  if (a.ply.empty()) throw UsageError("map export: --ply OUT is required");
  check_output_file(a.ply, a.force ? Overwrite::kYes : Overwrite::kNo);
  const MapState m = load_map_file(a.file);
  const PointCloud cloud = map_point_cloud(m, ctx.config.slam.output);
  write_ply(a.ply, cloud, a.force ? Overwrite::kYes : Overwrite::kNo);
  std::printf("%zu points of %zu keyframes in %s\n", cloud.size(), m.keyframes.size(), a.ply.c_str());
}

}  // namespace

void register_map_commands(CLI::App& root, Context& ctx) {
  auto* map = root.add_subcommand("map", "Saved maps (dfslam run --save-map): info, export");
  map->require_subcommand(1);
  {
    auto a = std::make_shared<MapArgs>();
    auto* cmd = map->add_subcommand("info", "What a saved map holds");
    cmd->add_option("FILE", a->file, "map file")->required();
    cmd->callback([a] { map_info_command(*a); });
  }
  {
    auto a = std::make_shared<MapArgs>();
    auto* cmd = map->add_subcommand("export", "The fused point cloud of a saved map (as run's map.ply)");
    cmd->add_option("FILE", a->file, "map file")->required();
    cmd->add_option("--ply", a->ply, "output PLY file (must not exist unless --force)")->required();
    cmd->add_flag("--force", a->force, "replace an existing output file");
    cmd->callback([&ctx, a] { map_export_command(ctx, *a); });
  }
}

}  // namespace df::app
