// `dfslam run SOURCE --out DIR`: the SLAM system on any source io opens (TUM, ICL-NUIM, EuRoC,
// ScanNet, image folder + calibration, video, camera), monocular: the dataset's depth is read only
// by --eval. Writes the outputs of slam/run_outputs.h into DIR, staged in a sibling folder and
// renamed into place at the end, so DIR is either complete or absent; SIGINT / SIGTERM end the run
// early and the outputs of the frames so far are written. --save-map FILE writes the map at the end
// (slam/map_file.h); --load-map FILE starts from one, to continue mapping or, with --localize, to
// track and relocalise in it without changing it.
#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "apps/run_job.h"

namespace df::app {
namespace {

void run_command(Context& ctx, const RunArgs& a) {
  const RunResult r = run_slam(ctx, a);
  print_run_result(r, stdout);
  std::fflush(stdout);
  if (r.live) r.live->serve_until_interrupted(a.view_linger_s, *r.stop_serving);
}

}  // namespace

void register_run_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("run", "The SLAM system on a dataset, video or camera (monocular)");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("SOURCE", a->source, "dataset folder, image folder, video file or camera:N")->required();
  cmd->add_option("--out", a->out, "output folder (must not exist unless --force)")->required();
  cmd->add_option("--kind", a->kind, "source kind: tum, icl, euroc, scannet, images, video, camera (default: detected)");
  cmd->add_option("--calib", a->calib, "calibration YAML (images, video, camera; replaces a dataset's own)");
  cmd->add_option("--model", a->model, "network model folder (default net.model, the shipped weights)");
  cmd->add_option("--factors", a->factors, "factors between keyframes: pho, pho+rep, pho+geo, all (default slam.mapping.factors)");
  cmd->add_flag("--realtime", a->realtime, "frames at their timestamps, mapping on its own thread, late frames dropped");
  cmd->add_flag("--eval", a->eval, "evaluate against the dataset's ground truth (ATE Sim3, RPE, keyframe depth)");
  cmd->add_option("--first", a->first, "first frame index")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-frames", a->max_frames, "stop after this many frames (0: all)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--save-map", a->save_map, "write the whole map to this file at the end (must not exist unless --force)");
  cmd->add_option("--load-map", a->load_map, "start from a map saved by --save-map: new keyframes join it");
  cmd->add_flag("--localize", a->localize, "with --load-map: only track and relocalise in the map, never change it");
  cmd->add_flag("--force", a->force, "replace an existing output folder (and --save-map file)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  CLI::Option* view = cmd->add_flag("--view", a->view, "serve the live viewer (browser) while the system runs; after it, until Ctrl-C");
  cmd->add_option("--port", a->view_settings.port, "--view: TCP port (0: any free one; refused when in use)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535))
      ->needs(view);
  cmd->add_option("--bind", a->view_settings.bind,
                  "--view: address to listen on; anything but loopback exposes the run to the network")
      ->capture_default_str()
      ->needs(view);
  cmd->add_flag("--view-wait", a->view_wait, "--view: process the first frame only once a browser has the viewer open")
      ->needs(view);
  cmd->add_option("--view-linger", a->view_linger_s,
                  "--view: after the run, serve the final map this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber)
      ->needs(view);
  cmd->callback([&ctx, a] { run_command(ctx, *a); });
}

}  // namespace df::app
