// `dfslam sfm DATASET`: the CodeSLAM-style multi-view experiment (paper section VI-A, Table I) on a
// few keyframes of a sequence with depth and ground-truth poses: codes from the network's
// prediction (and, as an upper bound, the best code for the true depth), poses perturbed, then
// optimised jointly with each factor set; depth and pose errors before and after.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image_ops.h"
#include "core/rectifier.h"
#include "factors/keyframe.h"
#include "io/atomic_file.h"
#include "io/open_sequence.h"
#include "net/code_fit.h"
#include "net/depth_net.h"
#include "slam/sfm_experiment.h"

namespace df::app {
namespace {

struct SfmArgs {
  std::string dataset, model, json;
  int keyframes = 4, stride = 6, first = 0;
  std::vector<std::string> sets = {"pho", "pho+rep", "pho+geo", "all"};
  double lambda = 1e-2;
  bool force = false, json_given = false;
};

/// The keyframes of the experiment, rectified onto the network camera; `best` selects the
/// initial code: the prediction's, or the best code for the true depth.
struct LoadedKeyframes {
  std::vector<SfmKeyframe> predicted, best;
  std::vector<int> indices;
};

LoadedKeyframes load_keyframes(Context& ctx, const SfmArgs& a, const net::DepthNet& dn) {
  const auto seq = open_sequence(a.dataset, ctx.config.io);
  if (!seq->is_indexed()) throw InputError(a.dataset, "dfslam sfm needs a dataset, not a live stream");
  const net::NetConfig& c = dn.config();
  const Calibration& calib = seq->calibration();
  const Rectifier rect(calib.colour, c.camera(0));
  const Rectifier rect_depth(calib.depth_camera(), c.camera(0));
  std::vector<int> usable;
  for (std::size_t i = 0; i < seq->size(); ++i)
    if (seq->info(i).has_depth() && seq->info(i).has_ground_truth()) usable.push_back(static_cast<int>(i));
  LoadedKeyframes out;
  for (int k = 0; k < a.keyframes; ++k) {
    const std::size_t pos = static_cast<std::size_t>(a.first + k * a.stride);
    if (pos >= usable.size())
      throw InputError(a.dataset, "has " + std::to_string(usable.size()) + " frames with depth and ground truth; " +
                                      std::to_string(a.keyframes) + " keyframes " + std::to_string(a.stride) +
                                      " apart from " + std::to_string(a.first) + " need more (see --stride, --first)");
    const Frame f = seq->load(usable[pos]);
    const ImageF gray = rect.rectify(to_gray_float(f.colour));
    const ImageF depth = rect_depth.rectify_depth(*f.depth);
    const net::Prediction p = dn.predict(gray);
    std::vector<ProximityLevel> levels;
    for (const net::LevelPrediction& L : p.levels) levels.push_back({L.p0, L.J, L.log_b});
    auto kf = std::make_shared<const Keyframe>(
        make_keyframe(gray, c.camera(0), std::move(levels), c.avg_depth, c.code_size));
    SfmKeyframe s{kf, p.code.cast<double>(), p.code.cast<double>(), *f.T_wc, depth};
    out.predicted.push_back(s);
    // The upper bound: a perfect code predictor, i.e. initial code and prior both at the best code.
    s.initial_code = net::fit_code(p, net::depth_to_proximity(c, depth), 0, a.lambda).cast<double>();
    s.prior_mean = s.initial_code;
    out.best.push_back(s);
    out.indices.push_back(usable[pos]);
  }
  return out;
}

void sfm_command(Context& ctx, const SfmArgs& a, std::FILE* out) {
  std::vector<unsigned> sets;
  for (const std::string& s : a.sets) sets.push_back(parse_sfm_factor_set(s));
  if (!a.json.empty() || a.json_given) check_output_file(a.json, a.force ? Overwrite::kYes : Overwrite::kNo);
  net::NetOptions no = ctx.config.net;
  if (!a.model.empty()) no.model = a.model;
  const net::DepthNet dn = net::DepthNet::load(no.model, no);
  const LoadedKeyframes kfs = load_keyframes(ctx, a, dn);
  std::string frames;
  for (int i : kfs.indices) frames += (frames.empty() ? "" : ", ") + std::to_string(i);
  std::fprintf(out, "%s: keyframes %s; poses perturbed by sigma %.3f m, %.3f rad (seed %d)\n", a.dataset.c_str(),
              frames.c_str(), ctx.config.sfm.perturb_translation, ctx.config.sfm.perturb_rotation, ctx.config.sfm.seed);
  std::fprintf(out, "| init | factors | absrel before | absrel after | pc110 before | pc110 after | trans. err before [cm] | "
              "after [cm] | rot. err before [deg] | after [deg] | scale after | trans. err after, scaled [cm] | matches | occluded px | "
              "time [s] |\n");
  std::fprintf(out, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  nlohmann::json runs = nlohmann::json::array();
  for (int init = 0; init < 2; ++init) {
    const auto& k = init == 0 ? kfs.predicted : kfs.best;
    const char* name = init == 0 ? "prediction" : "best code";
    for (unsigned set : sets) {
      const SfmRun r = run_sfm(k, set, ctx.config.sfm, ctx.config.factors, ctx.config.features, ctx.config.graph);
      std::fprintf(out, "| %s | %s | %.4f | %.4f | %.3f | %.3f | %.2f | %.2f | %.2f | %.2f | %.3f | %.2f | %d | %ld | %.1f |\n", name,
                  sfm_factor_set_name(set).c_str(), r.before.absrel, r.after.absrel, r.before.pc110, r.after.pc110,
                  100 * r.before.translation_error, 100 * r.after.translation_error, r.before.rotation_error,
                  r.after.rotation_error, r.after.scale, 100 * r.after.translation_error_scaled, r.matches, r.occluded_pixels,
                  r.seconds);
      std::fflush(out);
      auto metrics = [](const SfmMetrics& m) {
        return nlohmann::json{{"absrel", m.absrel},
                              {"pc110", m.pc110},
                              {"translation_error_m", m.translation_error},
                              {"rotation_error_deg", m.rotation_error},
                              {"scale", m.scale},
                              {"translation_error_scaled_m", m.translation_error_scaled},
                              {"absrel_scaled", m.absrel_scaled}};
      };
      runs.push_back({{"init", name}, {"factors", sfm_factor_set_name(set)}, {"before", metrics(r.before)},
                      {"after", metrics(r.after)}, {"iterations", r.iterations}, {"matches", r.matches},
                      {"occluded_pixels", r.occluded_pixels}, {"seconds", r.seconds}});
    }
  }
  if (!a.json.empty()) {
    const nlohmann::json j{{"dataset", a.dataset}, {"keyframes", kfs.indices}, {"runs", runs}};
    write_file_atomic(a.json, j.dump(2) + "\n", a.force ? Overwrite::kYes : Overwrite::kNo);
  }
}

}  // namespace

void register_sfm_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("sfm", "Multi-view optimisation of poses and codes on a few keyframes (paper Table I)");
  auto a = std::make_shared<SfmArgs>();
  cmd->add_option("DATASET", a->dataset, "a sequence with depth and ground truth (TUM, ICL-NUIM, dfslam synth, ...)")
      ->required();
  cmd->add_option("--model", a->model, "network model folder (default net.model)");
  cmd->add_option("--keyframes", a->keyframes, "number of keyframes")->check(CLI::Range(2, 64));
  cmd->add_option("--stride", a->stride, "frames (with depth and ground truth) between keyframes")->check(CLI::Range(1, 1000000));
  cmd->add_option("--first", a->first, "first keyframe's position among those frames")->check(CLI::Range(0, 100000000));
  cmd->add_option("--factors", a->sets, "factor sets to run: pho, rep, geo joined by +, or all")->delimiter(',');
  cmd->add_option("--lambda", a->lambda, "code regulariser of the best-code fit");
  cmd->add_option("--json", a->json, "also write the results as JSON here");
  cmd->add_flag("--force", a->force, "replace an existing --json file");
  cmd->callback([&ctx, a, cmd] {
    a->json_given = cmd->count("--json") > 0;
    sfm_command(ctx, *a, stdout);
  });
}

}  // namespace df::app
