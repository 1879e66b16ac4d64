// `dfslam demo`: the main job on an embedded default, with nothing to download or provide.
//
// Until the SLAM system lands this demonstrates what exists end to end:
// 1. the evaluation tools: a handheld-like ground-truth trajectory and a drifting, wrongly scaled
//    monocular "visual odometry" estimate of it (relative motions with noise, as a real front end
//    produces them), written as TUM files and evaluated as a user would (ATE with SE3 and Sim3
//    alignment, RPE, plot);
// 2. the learned depth prior and the factors: a short synthetic sequence is generated, the shipped
//    network predicts codes for a few keyframes, and their poses (perturbed) and codes are optimised
//    jointly with each factor set, as `dfslam sfm` does (the paper's Table I).
// It becomes the SLAM demo on a generated sequence later; the command name stays.
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "apps/commands.h"
#include "core/error.h"
#include "eval/ate.h"
#include "eval/rpe.h"
#include "eval/trajectory_plot.h"
#include "io/atomic_file.h"
#include "io/trajectory_file.h"
#include "synth/generator.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;

/// Marks a folder as made by the demo, so that a later run may replace its files but never a
/// folder the user made.
constexpr const char* kDemoMarker = ".dfslam-demo";

struct DemoSettings {
  int frames = 600;  ///< 20 s at 30 Hz
  double rate = 30;  ///< [Hz]
  unsigned seed = 7;
  double vo_scale = 0.6;       ///< monocular scale of the estimate
  double noise_t = 0.0015;     ///< [m] per-frame translation noise of the estimate
  double noise_r = 0.0015;     ///< [rad] per-frame rotation noise
  double time_offset = 0.004;  ///< [s] estimate timestamps lag the ground truth (paired by association)
  int sequence_frames = 30;    ///< the generated sequence of the depth / factor part
  int sequence_seed = 4242;    ///< its scene (not one of the training scenes' seeds)
  int sfm_keyframes = 3;
  int sfm_stride = 8;          ///< frames between keyframes
};

/// A camera walking round a room while looking at its centre, with hand shake.
Trajectory make_ground_truth(const DemoSettings& s, std::mt19937& rng) {
  std::normal_distribution<double> shake(0.0, 0.002);
  Trajectory gt;
  const double t0 = 1000.0;
  for (int i = 0; i < s.frames; ++i) {
    const double t = i / s.rate;
    const Eigen::Vector3d p(1.6 * std::sin(0.31 * t), 0.25 * std::sin(0.9 * t) - 0.2, 1.2 * std::cos(0.23 * t) - 1.0);
    const Eigen::Vector3d target(0.3 * std::sin(0.1 * t), 0.0, 2.0);
    // Camera axes: z towards the target, y down (world y is up here), x right.
    const Eigen::Vector3d z = (target - p).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d(0, -1, 0).cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d R;
    R << x, y, z;
    const Eigen::Vector3d jitter(shake(rng), shake(rng), shake(rng));
    gt.push_back({t0 + t, SE3d(SO3d::from_matrix(R), p + jitter)});
  }
  return gt;
}

/// Chains the ground truth's relative motions with noise, scaled by vo_scale, from the identity.
Trajectory make_estimate(const Trajectory& gt, const DemoSettings& s, std::mt19937& rng) {
  std::normal_distribution<double> nt(0.0, s.noise_t), nr(0.0, s.noise_r);
  Trajectory est;
  SE3d T_wc;  // the estimate's world is its first camera
  est.push_back({gt[0].timestamp + s.time_offset, T_wc});
  for (std::size_t i = 1; i < gt.size(); ++i) {
    SE3d rel = gt[i - 1].T_wc.inverse() * gt[i].T_wc;
    rel.translation() *= s.vo_scale;
    SE3d::Tangent noise;
    noise << nt(rng), nt(rng), nt(rng), nr(rng), nr(rng), nr(rng);
    T_wc = T_wc * rel * SE3d::exp(noise);
    est.push_back({gt[i].timestamp + s.time_offset, T_wc});
  }
  return est;
}

void prepare_output_folder(const fs::path& out, bool force) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw InputError(out.string(), "exists and is not a folder");
    const bool ours = fs::exists(out / kDemoMarker, ec);
    const bool empty = fs::is_empty(out, ec);
    if (!ours && !empty && !force)
      throw InputError(out.string(),
                       "exists and was not made by `dfslam demo`; not writing into it (choose another --out)");
  } else {
    fs::create_directories(out, ec);
    if (ec) throw InputError(out.string(), "cannot create the folder: " + ec.message());
  }
  write_file_atomic(out / kDemoMarker, "made by dfslam demo; its files are replaced by the next run\n",
                    Overwrite::kYes);
}

}  // namespace

void register_demo_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("demo", "Run the embedded demo (no data needed)");
  auto out = std::make_shared<std::string>("demo_output");
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--out", *out, "output folder (created; only a folder made by the demo is reused)")
      ->capture_default_str();
  cmd->add_flag("--force", *force, "write into an existing folder that the demo did not make");
  cmd->callback([&ctx, out, force] {
    const fs::path dir(*out);
    prepare_output_folder(dir, *force);
    const DemoSettings s;
    std::mt19937 rng(s.seed);
    const Trajectory gt = make_ground_truth(s, rng);
    const Trajectory est = make_estimate(gt, s, rng);
    write_tum_trajectory(dir / "groundtruth.txt", gt, Overwrite::kYes);
    write_tum_trajectory(dir / "estimate.txt", est, Overwrite::kYes);

    // Evaluate from the files, exactly as `dfslam eval` would.
    const Trajectory gt_read = read_tum_trajectory(dir / "groundtruth.txt");
    const Trajectory est_read = read_tum_trajectory(dir / "estimate.txt");
    EvalOptions opt = ctx.config.eval;
    opt.alignment = "se3";
    const AteResult ate_se3 = evaluate_ate(gt_read, est_read, opt);
    opt.alignment = "sim3";
    const AteResult ate_sim3 = evaluate_ate(gt_read, est_read, opt);
    opt.rpe_delta_unit = "f";
    opt.rpe_delta = 30;
    opt.estimate_scale = ate_sim3.scale;  // RPE in metres needs the estimate in metres
    const RpeResult rpe = evaluate_rpe(gt_read, est_read, opt);
    write_trajectory_plot(dir / "ate_sim3.png", ate_sim3, "dfslam demo: simulated monocular VO", ctx.config.eval,
                          Overwrite::kYes);

    nlohmann::json j;
    j["frames"] = gt.size();
    j["ate_se3"] = {{"pairs", ate_se3.error.count}, {"rmse", ate_se3.error.rmse}};
    j["ate_sim3"] = {{"pairs", ate_sim3.error.count}, {"rmse", ate_sim3.error.rmse}, {"scale", ate_sim3.scale}};
    j["rpe_30_frames"] = {{"pairs", rpe.translational.count},
                          {"translational_rmse", rpe.translational.rmse},
                          {"rotational_rmse_deg", rpe.rotational.rmse}};
    write_file_atomic(dir / "results.json", j.dump(2) + "\n", Overwrite::kYes);

    std::cout << "dfslam demo: a simulated monocular visual-odometry estimate (" << gt.size()
              << " frames, drifting, scale " << s.vo_scale << ") against its ground truth\n"
              << "  ATE, SE3 alignment:  " << ate_se3.error.rmse << " m RMSE over " << ate_se3.error.count
              << " pairs (scale left wrong: large)\n"
              << "  ATE, Sim3 alignment: " << ate_sim3.error.rmse << " m RMSE, scale " << ate_sim3.scale << " (true 1/"
              << s.vo_scale << " = " << 1.0 / s.vo_scale << ")\n"
              << "  RPE over 30 frames:  " << rpe.translational.rmse << " m, " << rpe.rotational.rmse << " deg RMSE ("
              << rpe.translational.count << " pairs)\n"
              << "Wrote " << (dir / "groundtruth.txt").string() << ", " << (dir / "estimate.txt").string() << ", "
              << (dir / "ate_sim3.png").string() << ", " << (dir / "results.json").string() << "\n\n";

    synth::SequenceSpec spec;
    spec.scene = "office";
    spec.motion = "desk";
    spec.frames = s.sequence_frames;
    spec.seed = s.sequence_seed;
    spec.size = std::to_string(ctx.config.camera.width) + "x" + std::to_string(ctx.config.camera.height);
    const std::string seq = (dir / "sequence").string();
    std::cout << "Generating a " << spec.frames << "-frame synthetic sequence (" << spec.scene << ") into " << seq
              << " ...\n";
    synth::generate_sequence(spec, ctx.config.synth, seq, true);
    std::cout << "Multi-view optimisation of poses and network codes on " << s.sfm_keyframes
              << " keyframes (dfslam sfm):\n";
    run_sfm_table(ctx, seq, s.sfm_keyframes, s.sfm_stride, (dir / "sfm.json").string(), stdout);
    std::cout << "Wrote " << (dir / "sfm.json").string() << "\n";
  });
}

}  // namespace df::app
