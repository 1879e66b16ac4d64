// `dfslam track DATASET --out traj.txt [--force]`: frame-to-keyframe dense visual odometry on any
// dataset with depth (src/track/odometry.h), writing a TUM trajectory; then
// `dfslam eval ate GT traj.txt` scores it. Options come from the configuration's `track` section.
// Lost frames have no pose: they are left out of the trajectory (so no evaluation mistakes the
// last good pose for a tracked one) and listed with their reason in OUT.lost.txt. A run that
// tracks no frame beyond its first keyframe fails.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/open_sequence.h"
#include "io/trajectory_file.h"
#include "track/frame_preparer.h"
#include "track/odometry.h"

namespace df::app {
namespace {

struct TrackArgs {
  std::string dataset, out;
  bool force = false, quiet = false;
};

std::string lost_list_path(const std::string& out) { return out + ".lost.txt"; }

void run_track(const TrackArgs& a, const Context& ctx) {
  const Overwrite overwrite = a.force ? Overwrite::kYes : Overwrite::kNo;
  if (a.out.empty()) throw UsageError("--out: the trajectory file name is empty");
  check_output_file(a.out, overwrite);
  check_output_file(lost_list_path(a.out), overwrite);
  const auto seq = open_sequence(a.dataset, ctx.config.io);
  if (!seq->is_indexed()) throw UsageError(a.dataset + ": dfslam track needs a dataset on disk");
  const Calibration& cal = seq->calibration();
  const OdometryOptions& o = ctx.config.track;
  FramePreparer prep(cal.colour, ctx.config.camera.width, ctx.config.camera.height,
                     std::max(o.pyramid_levels, o.tracker.levels), cal.depth);
  Odometry vo(o, prep.camera());
  Trajectory trajectory;
  std::string lost_list = "# frames dfslam track lost: no pose was estimated for them\n# timestamp reason\n";
  int lost = 0, relocalised = 0, no_gradient = 0, with_depth = 0;
  double tracking_s = 0;
  for (std::size_t i = 0; i < seq->size(); ++i) {
    const Frame f = seq->load(i);
    std::optional<ImageF> depth;
    if (f.depth) depth = prep.depth(*f.depth);
    with_depth += depth.has_value();
    if (!vo.started() && !depth) continue;  // odometry starts at the first frame with depth
    const ImageF gray = prep.gray(f.colour);
    const auto t0 = std::chrono::steady_clock::now();
    const Odometry::Step s = vo.add_frame(gray, depth ? &*depth : nullptr);
    tracking_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    relocalised += s.relocalised;
    if (s.track.lost) {
      ++lost;
      no_gradient += s.lost_reason == LostReason::kNoGradient;
      char line[64];
      std::snprintf(line, sizeof line, "%.6f ", f.timestamp);
      lost_list += line + std::string(to_string(s.lost_reason)) + "\n";
    } else {
      trajectory.push_back({f.timestamp, s.track.T_wc});
    }
    if (!a.quiet && (i % 100 == 0 || (s.track.lost && lost <= 3)))
      std::fprintf(stderr, "frame %zu/%zu: inliers %.2f%s%s%s\n", i, seq->size(), s.track.inlier_ratio,
                   s.track.lost ? " (lost: " : "", to_string(s.lost_reason), s.track.lost ? ")" : "");
  }
  if (with_depth == 0) throw InputError(a.dataset, "has no frame with depth: dfslam track needs depth");
  // The first keyframe is the origin, "tracked" by definition; a run needs one frame tracked against it.
  if (trajectory.size() < 2 && seq->size() > 1)
    throw InputError(a.dataset, "tracked no frame: " + std::to_string(lost) + " of " + std::to_string(seq->size()) +
                                    " frames lost (" + std::to_string(no_gradient) + " without image gradient" +
                                    (vo.started() ? "" : "; no frame had enough valid depth and gradient to start") +
                                    "); nothing written");
  write_tum_trajectory(a.out, trajectory, overwrite);
  std::error_code ec;
  if (lost > 0)
    write_file_atomic(lost_list_path(a.out), lost_list, overwrite);
  else if (a.force)
    std::filesystem::remove(lost_list_path(a.out), ec);  // a stale list would describe another run
  if (no_gradient > 0)
    std::fprintf(stderr, "dfslam: warning: %d frames had no usable image gradient (black or blank) and were not tracked\n",
                 no_gradient);
  std::printf("tracked %zu frames, %d keyframes, %d lost (%d without image gradient), %d relocalised; %.1f frames/s "
              "(tracking and keyframes, without loading and rectifying); trajectory written to %s%s%s\n",
              trajectory.size(), vo.num_keyframes(), lost, no_gradient, relocalised,
              (trajectory.size() + lost) / std::max(tracking_s, 1e-9), a.out.c_str(),
              lost > 0 ? " (lost frames left out, listed in " : "", lost > 0 ? (lost_list_path(a.out) + ")").c_str() : "");
}

}  // namespace

void register_track_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("track", "Frame-to-keyframe dense visual odometry on a dataset with depth");
  auto a = std::make_shared<TrackArgs>();
  cmd->add_option("dataset", a->dataset, "the dataset folder")->required();
  cmd->add_option("--out", a->out, "TUM trajectory file to write")->required();
  cmd->add_flag("--force", a->force, "replace an existing output file");
  cmd->add_flag("--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a, &ctx] { run_track(*a, ctx); });
}

}  // namespace df::app
