// `dfslam eval ate|rpe|depth GT EST ...`: trajectory and depth evaluation, computed as the TUM
// benchmark scripts compute it (src/eval). Options given here override the configuration's
// `eval` section; --json prints one JSON object instead of a table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "eval/ate.h"
#include "eval/depth_metrics.h"
#include "eval/rpe.h"
#include "eval/trajectory_plot.h"
#include "io/atomic_file.h"
#include "io/depth_png.h"
#include "io/trajectory_file.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the order written, for people reading it

/// Command-line values; each overrides the configuration only when given.
struct EvalArgs {
  std::string gt, est;
  std::string format = "tum";
  bool json = false;
  bool force = false;
  std::string plot;
  double max_diff = 0, offset = 0, scale = 0, delta = 0, depth_scale = 0, min_depth = 0, max_depth = 0;
  std::string align, delta_unit, scale_align;
};

/// Options given on the command line, by name, to know which ones to apply.
class Overrides {
 public:
  void add(CLI::Option* o) { options_[o->get_name()] = o; }
  bool given(const std::string& name) const { return options_.at(name)->count() > 0; }

 private:
  std::map<std::string, CLI::Option*> options_;
};

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw UsageError(option + ": " + what);
}

std::string fixed(double v, int decimals = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Trajectory read_trajectory(const std::string& path, const std::string& format) {
  std::vector<std::string> warnings;
  Trajectory t = format == "kitti" ? read_kitti_trajectory(path) : read_tum_trajectory(path, &warnings);
  // To stderr, so that --json output on stdout stays one JSON object.
  for (const std::string& w : warnings) std::cerr << "dfslam: warning: " << w << "\n";
  if (t.empty()) throw InputError(path, "holds no poses");
  return t;
}

json statistics_json(const ErrorStatistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.stddev}, {"min", s.min}, {"max", s.max}};
}

void print_statistics(const ErrorStatistics& s, const char* unit) {
  const std::pair<const char*, double> rows[] = {{"rmse", s.rmse},  {"mean", s.mean}, {"median", s.median},
                                                 {"std", s.stddev}, {"min", s.min},   {"max", s.max}};
  for (const auto& [name, value] : rows) std::printf("  %-8s %12s %s\n", name, fixed(value).c_str(), unit);
}

/// Runs an evaluation; an error that names no file is about the pairing of the two files, so it
/// is given the estimate's name.
template <typename F>
auto naming_estimate(const EvalArgs& a, F&& evaluate) {
  try {
    return evaluate();
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(a.est, std::string(e.what()) + " (ground truth " + a.gt + ")");
  }
}

/// The trajectory options shared by ate and rpe, with the configuration as defaults.
void add_trajectory_options(CLI::App* cmd, EvalArgs& a, Overrides& given) {
  cmd->add_option("GT", a.gt, "ground-truth trajectory file")->required();
  cmd->add_option("EST", a.est, "estimated trajectory file")->required();
  cmd->add_option("--format", a.format, "trajectory file format of both files: tum or kitti (poses only)")
      ->capture_default_str();
  given.add(cmd->add_option("--offset", a.offset, "[s] added to the estimate's timestamps (config eval.time_offset)"));
  given.add(
      cmd->add_option("--scale", a.scale, "factor on the estimate's positions, > 0 (config eval.estimate_scale)"));
  cmd->add_flag("--json", a.json, "print one JSON object instead of a table");
}

EvalOptions merged_trajectory_options(const EvalOptions& config, const EvalArgs& a, const Overrides& given) {
  require(a.format == "tum" || a.format == "kitti", "--format", "unknown format '" + a.format + "' (tum or kitti)");
  EvalOptions o = config;
  if (given.given("--offset")) {
    require(std::isfinite(a.offset), "--offset", "must be a finite number of seconds");
    o.time_offset = a.offset;
  }
  if (given.given("--scale")) {
    require(std::isfinite(a.scale) && a.scale > 0, "--scale", "must be > 0");
    o.estimate_scale = a.scale;
  }
  return o;
}

json transform_json(const Sim3d& T) {
  const Eigen::Quaterniond& q = T.so3().quaternion();
  const Eigen::Matrix4d m = T.matrix();
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return {{"scale", T.scale()},
          {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"translation", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"matrix", rows}};
}

void run_ate(const EvalOptions& config, const EvalArgs& a, const Overrides& given) {
  EvalOptions o = merged_trajectory_options(config, a, given);
  if (given.given("--align")) {
    parse_alignment(a.align, "--align");
    o.alignment = a.align;
  }
  if (given.given("--max-diff")) {
    require(std::isfinite(a.max_diff) && a.max_diff > 0, "--max-diff", "must be > 0 seconds");
    o.max_time_difference = a.max_diff;
  }
  validate(o);
  if (given.given("--plot")) check_output_file(a.plot, a.force ? Overwrite::kYes : Overwrite::kNo);

  const Trajectory gt = read_trajectory(a.gt, a.format);
  const Trajectory est = read_trajectory(a.est, a.format);
  const AteResult r = naming_estimate(a, [&] { return evaluate_ate(gt, est, o); });
  if (!a.plot.empty()) {
    const std::string title =
        "ATE: " + fs::path(a.est).filename().string() + " vs " + fs::path(a.gt).filename().string();
    write_trajectory_plot(a.plot, r, title, o, a.force ? Overwrite::kYes : Overwrite::kNo);
  }

  if (a.json) {
    json j = {{"command", "ate"}, {"ground_truth", a.gt}, {"estimate", a.est}};
    j["ground_truth_poses"] = gt.size();
    j["estimate_poses"] = est.size();
    j["pairs"] = r.error.count;
    j.update(statistics_json(r.error));
    j["alignment"] = to_string(r.alignment);
    j["scale"] = r.scale;
    j["transform"] = transform_json(r.transform);
    j["max_time_difference"] = o.max_time_difference;
    j["time_offset"] = o.time_offset;
    j["estimate_scale"] = o.estimate_scale;
    if (!a.plot.empty()) j["plot"] = a.plot;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("ATE of %s against %s\n", a.est.c_str(), a.gt.c_str());
  std::printf("  %zu pairs (%zu estimated, %zu ground-truth poses; max difference %s s, offset %s s)\n", r.error.count,
              est.size(), gt.size(), fixed(o.max_time_difference, 3).c_str(), fixed(o.time_offset, 3).c_str());
  std::printf("  alignment %s", to_string(r.alignment));
  if (r.alignment == Alignment::kSim3) std::printf(", scale %s", fixed(r.scale).c_str());
  std::printf("\n  translational error:\n");
  print_statistics(r.error, "m");
  if (!a.plot.empty()) std::printf("  plot: %s\n", a.plot.c_str());
}

void run_rpe(const EvalOptions& config, const EvalArgs& a, const Overrides& given) {
  EvalOptions o = merged_trajectory_options(config, a, given);
  if (given.given("--delta")) {
    require(std::isfinite(a.delta) && a.delta > 0, "--delta", "must be > 0");
    o.rpe_delta = a.delta;
  }
  if (given.given("--delta-unit")) {
    parse_delta_unit(a.delta_unit, "--delta-unit");
    o.rpe_delta_unit = a.delta_unit;
  }
  validate(o);
  const Trajectory gt = read_trajectory(a.gt, a.format);
  const Trajectory est = read_trajectory(a.est, a.format);
  const RpeResult r = naming_estimate(a, [&] { return evaluate_rpe(gt, est, o); });
  // No pair is no measurement, not a zero error.
  if (r.translational.count == 0) {
    const double span = o.rpe_delta_unit == "f" ? static_cast<double>(est.size() - 1)
                                                : est.back().timestamp - est.front().timestamp;
    throw InputError(a.est, "no pose pair is " + fixed(o.rpe_delta, 3) + " " + o.rpe_delta_unit +
                                " apart (the estimate spans " + fixed(span, 3) + " " + o.rpe_delta_unit +
                                "); nothing to evaluate: use a smaller --delta");
  }

  if (a.json) {
    json j = {{"command", "rpe"}, {"ground_truth", a.gt}, {"estimate", a.est}};
    j["pairs"] = r.translational.count;
    j["delta"] = o.rpe_delta;
    j["delta_unit"] = o.rpe_delta_unit;
    j["time_offset"] = o.time_offset;
    j["estimate_scale"] = o.estimate_scale;
    j["gt_max_time_difference"] = r.gt_max_time_difference;
    j["translational_m"] = statistics_json(r.translational);
    j["rotational_deg"] = statistics_json(r.rotational);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("RPE of %s against %s\n", a.est.c_str(), a.gt.c_str());
  std::printf("  %zu pairs, fixed delta %s %s\n", r.translational.count, fixed(o.rpe_delta, 3).c_str(),
              o.rpe_delta_unit.c_str());
  std::printf("  translational error:\n");
  print_statistics(r.translational, "m");
  std::printf("  rotational error:\n");
  print_statistics(r.rotational, "deg");
}

struct DepthPair {
  std::string name, gt, est;
};

/// One file pair, or the files of two folders matched by name (.png only). Names in only one
/// folder are left out and counted.
std::vector<DepthPair> depth_pairs(const std::string& gt, const std::string& est, std::size_t& unmatched) {
  unmatched = 0;
  const bool gt_dir = fs::is_directory(gt), est_dir = fs::is_directory(est);
  if (gt_dir != est_dir)
    throw UsageError("eval depth: GT and EST must both be PNG files or both be folders ('" + (gt_dir ? gt : est) +
                     "' is a folder, the other is not)");
  if (!gt_dir) return {{fs::path(est).filename().string(), gt, est}};
  std::vector<DepthPair> pairs;
  for (const fs::directory_entry& e : fs::directory_iterator(gt)) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    const fs::path match = fs::path(est) / e.path().filename();
    if (fs::is_regular_file(match))
      pairs.push_back({e.path().filename().string(), e.path().string(), match.string()});
    else
      ++unmatched;
  }
  std::sort(pairs.begin(), pairs.end(), [](const DepthPair& x, const DepthPair& y) { return x.name < y.name; });
  if (pairs.empty()) throw InputError(est, "holds no PNG file with the name of one in '" + gt + "'");
  return pairs;
}

json depth_json(const DepthMetrics& m) {
  return {{"pixels", m.pixels},
          {"total_pixels", m.total_pixels},
          {"invalid_ground_truth", m.invalid_ground_truth},
          {"missing_estimate", m.missing_estimate},
          {"scale", m.scale},
          {"absrel", m.absrel},
          {"sqrel", m.sqrel},
          {"rmse", m.rmse},
          {"log_rmse", m.log_rmse},
          {"delta1", m.delta1},
          {"delta2", m.delta2},
          {"delta3", m.delta3},
          {"pc110", m.pc110}};
}

void run_depth(const EvalOptions& config, const EvalArgs& a, const Overrides& given) {
  EvalOptions o = config;
  if (given.given("--scale-align")) {
    parse_depth_scale_alignment(a.scale_align, "--scale-align");
    o.depth_scale_alignment = a.scale_align;
  }
  if (given.given("--scale")) {
    require(std::isfinite(a.depth_scale) && a.depth_scale > 0, "--scale", "must be > 0");
    o.depth_scale = a.depth_scale;
  }
  if (given.given("--min-depth")) {
    require(std::isfinite(a.min_depth) && a.min_depth >= 0, "--min-depth", "must be >= 0 metres");
    o.depth_min = a.min_depth;
  }
  if (given.given("--max-depth")) {
    require(std::isfinite(a.max_depth) && a.max_depth >= 0, "--max-depth", "must be >= 0 metres (0: no limit)");
    require(a.max_depth == 0 || a.max_depth > o.depth_min, "--max-depth", "must be greater than the minimum depth");
    o.depth_max = a.max_depth;
  }
  validate(o);

  std::size_t unmatched = 0;
  const std::vector<DepthPair> pairs = depth_pairs(a.gt, a.est, unmatched);
  std::vector<DepthMetrics> per_image;
  for (const DepthPair& p : pairs) {
    const ImageF gt = read_depth_png(p.gt, o.depth_units_per_metre);
    const ImageF est = read_depth_png(p.est, o.depth_units_per_metre);
    if (gt.width() != est.width() || gt.height() != est.height())
      throw InputError(p.est, "is " + std::to_string(est.width()) + "x" + std::to_string(est.height()) +
                                  " pixels but the ground truth '" + p.gt + "' is " + std::to_string(gt.width()) + "x" +
                                  std::to_string(gt.height()));
    per_image.push_back(compute_depth_metrics(gt, est, o));
  }
  const DepthMetricsSummary s = summarize(per_image);
  if (s.images == 0)
    throw InputError(a.est, "no image could be evaluated: none of the " + std::to_string(pairs.size()) +
                                " pairs has a pixel with valid ground truth (within the depth limits) and an estimate");

  if (a.json) {
    json j = {{"command", "depth"}, {"ground_truth", a.gt}, {"estimate", a.est}};
    j.update(depth_json(s.mean));
    j["images"] = s.images;
    j["empty_images"] = s.empty_images;
    j["unmatched_ground_truth_files"] = unmatched;
    j["scale_alignment"] = o.depth_scale_alignment;
    j["depth_scale"] = o.depth_scale;
    j["min_depth"] = o.depth_min;
    j["max_depth"] = o.depth_max;
    json images = json::array();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      json m = depth_json(per_image[k]);
      m["file"] = pairs[k].name;
      images.push_back(m);
    }
    j["per_image"] = images;
    std::cout << j.dump(2) << "\n";
    return;
  }
  const DepthMetrics& m = s.mean;
  std::printf("Depth of %s against %s\n", a.est.c_str(), a.gt.c_str());
  std::printf("  %zu images evaluated", s.images);
  if (s.empty_images > 0) std::printf(", %zu without any valid pixel", s.empty_images);
  if (unmatched > 0) std::printf(", %zu ground-truth files without an estimate (left out)", unmatched);
  std::printf("\n  pixels: %zu evaluated of %zu (%zu without valid ground truth, %zu without an estimate)\n", m.pixels,
              m.total_pixels, m.invalid_ground_truth, m.missing_estimate);
  std::printf("  scale alignment %s, scale %s%s\n", o.depth_scale_alignment.c_str(), fixed(m.scale).c_str(),
              s.images > 1 ? " (mean over images)" : "");
  std::printf("  %s:\n", s.images > 1 ? "mean of the per-image metrics" : "metrics");
  const std::pair<const char*, double> rows[] = {{"absrel", m.absrel},     {"sqrel", m.sqrel},   {"rmse [m]", m.rmse},
                                                 {"log_rmse", m.log_rmse}, {"d<1.25", m.delta1}, {"d<1.25^2", m.delta2},
                                                 {"d<1.25^3", m.delta3},   {"pc110", m.pc110}};
  for (const auto& [name, value] : rows) std::printf("  %-10s %10s\n", name, fixed(value).c_str());
}

}  // namespace

void register_eval_command(CLI::App& root, Context& ctx) {
  auto* eval = root.add_subcommand("eval", "Evaluate a trajectory (ATE, RPE) or depth maps against ground truth");
  eval->require_subcommand(1);

  {
    auto a = std::make_shared<EvalArgs>();
    auto given = std::make_shared<Overrides>();
    auto* cmd = eval->add_subcommand("ate", "Absolute trajectory error, as TUM's evaluate_ate.py");
    add_trajectory_options(cmd, *a, *given);
    given->add(
        cmd->add_option("--align", a->align, "se3 (Horn, as TUM), sim3 (with scale) or none (config eval.alignment)"));
    given->add(cmd->add_option("--max-diff", a->max_diff,
                               "[s] largest time difference paired, > 0 (config eval.max_time_difference)"));
    given->add(cmd->add_option("--plot", a->plot, "write a PNG plot of the aligned trajectories and the error over time"));
    cmd->add_flag("--force", a->force, "replace an existing plot file");
    cmd->callback([&ctx, a, given] { run_ate(ctx.config.eval, *a, *given); });
  }
  {
    auto a = std::make_shared<EvalArgs>();
    auto given = std::make_shared<Overrides>();
    auto* cmd = eval->add_subcommand("rpe", "Relative pose error, as TUM's evaluate_rpe.py --fixed_delta");
    add_trajectory_options(cmd, *a, *given);
    given->add(cmd->add_option("--delta", a->delta, "pose pair spacing, > 0, in --delta-unit (config eval.rpe_delta)"));
    given->add(
        cmd->add_option("--delta-unit", a->delta_unit, "s (seconds) or f (frames) (config eval.rpe_delta_unit)"));
    cmd->callback([&ctx, a, given] { run_rpe(ctx.config.eval, *a, *given); });
  }
  {
    auto a = std::make_shared<EvalArgs>();
    auto given = std::make_shared<Overrides>();
    auto* cmd = eval->add_subcommand(
        "depth",
        "Depth map metrics (absrel, sqrel, RMSE, log RMSE, delta<1.25^n, pc110) of 16-bit PNGs or folders of them");
    cmd->add_option("GT", a->gt, "ground-truth depth PNG, or a folder of them")->required();
    cmd->add_option("EST", a->est, "estimated depth PNG, or a folder with PNGs of the same names")->required();
    given->add(cmd->add_option("--scale-align", a->scale_align,
                               "per-image scale: none, lsq or median (config eval.depth_scale_alignment)"));
    given->add(cmd->add_option("--scale", a->depth_scale,
                               "factor on estimated depths before --scale-align, > 0, e.g. the Sim3 scale of "
                               "`eval ate` (config eval.depth_scale)"));
    given->add(cmd->add_option("--min-depth", a->min_depth, "[m] ignore ground truth below (config eval.depth_min)"));
    given->add(cmd->add_option("--max-depth", a->max_depth,
                               "[m] ignore ground truth above, 0: no limit (config eval.depth_max)"));
    cmd->add_flag("--json", a->json, "print one JSON object instead of a table");
    cmd->callback([&ctx, a, given] { run_depth(ctx.config.eval, *a, *given); });
  }
}

}  // namespace df::app
