#include "slam/sfm_experiment.h"

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/error.h"
#include "eval/depth_metrics.h"
#include "factors/geometric_factor.h"
#include "factors/photometric_factor.h"
#include "factors/priors.h"
#include "factors/reprojection_factor.h"
#include "features/keypoints.h"
#include "features/pair_matching.h"
#include "graph/incremental_solver.h"
#include "graph/key.h"
#include "slam/pose_distance.h"

namespace df {

std::string sfm_factor_set_name(unsigned set) {
  std::string s;
  auto add = [&](unsigned bit, const char* name) {
    if (set & bit) s += (s.empty() ? "" : "+") + std::string(name);
  };
  add(kSfmPhotometric, "pho");
  add(kSfmReprojection, "rep");
  add(kSfmGeometric, "geo");
  return s.empty() ? "none" : s;
}

unsigned parse_sfm_factor_set(const std::string& text) {
  if (text == "all") return kSfmPhotometric | kSfmReprojection | kSfmGeometric;
  unsigned set = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('+', start), text.size());
    const std::string part = text.substr(start, end - start);
    if (part == "pho")
      set |= kSfmPhotometric;
    else if (part == "rep")
      set |= kSfmReprojection;
    else if (part == "geo")
      set |= kSfmGeometric;
    else
      throw UsageError("factor set '" + text + "': unknown part '" + part + "' (use pho, rep, geo joined by +, or all)");
    start = end + 1;
  }
  return set;
}

SfmMetrics sfm_metrics(const std::vector<SfmKeyframe>& kfs, const std::vector<SE3d>& T_wc,
                       const std::vector<Eigen::VectorXd>& codes) {
  SfmMetrics m;
  const EvalOptions eval;  // metric depth: no scale alignment, the default depth range
  std::vector<ImageF> depth;  // decoded once, for the metric and the scaled numbers
  std::vector<DepthMetrics> per_image;
  for (std::size_t k = 0; k < kfs.size(); ++k) {
    depth.push_back(kfs[k].keyframe->depth_image(0, codes[k]));
    per_image.push_back(compute_depth_metrics(kfs[k].depth_true, depth.back(), eval));
  }
  const DepthMetricsSummary s = summarize(per_image);
  m.absrel = s.mean.absrel;
  m.pc110 = s.mean.pc110;
  double t2 = 0, r2 = 0, te = 0, ee = 0;
  const SE3d& T0 = T_wc[0];
  const SE3d& T0_true = kfs[0].T_wc_true;
  std::vector<SE3d> rel, rel_true;
  for (std::size_t k = 1; k < kfs.size(); ++k) {
    rel_true.push_back(T0_true.inverse() * kfs[k].T_wc_true);
    rel.push_back(T0.inverse() * T_wc[k]);
    const SE3d err = rel_true.back().inverse() * rel.back();
    t2 += err.translation().squaredNorm();
    const double angle = rotation_deg(err);
    r2 += angle * angle;
    te += rel_true.back().translation().dot(rel.back().translation());
    ee += rel.back().translation().squaredNorm();
  }
  const double n = std::max<std::size_t>(1, kfs.size() - 1);
  m.translation_error = std::sqrt(t2 / n);
  m.rotation_error = std::sqrt(r2 / n);
  m.scale = ee > 0 && te > 0 ? te / ee : 1.0;
  double s2 = 0;
  for (std::size_t k = 0; k < rel.size(); ++k) {
    SE3d scaled = rel[k];
    scaled.translation() *= m.scale;
    s2 += (rel_true[k].inverse() * scaled).translation().squaredNorm();
  }
  m.translation_error_scaled = std::sqrt(s2 / n);
  std::vector<DepthMetrics> scaled_images;
  for (std::size_t k = 0; k < kfs.size(); ++k) {
    ImageF& d = depth[k];
    for (std::size_t p = 0; p < d.size(); ++p) d.data()[p] *= float(m.scale);
    scaled_images.push_back(compute_depth_metrics(kfs[k].depth_true, d, eval));
  }
  m.absrel_scaled = summarize(scaled_images).mean.absrel;
  return m;
}

namespace {

using FactorList = std::vector<std::shared_ptr<const Factor>>;

/// Ordered pairs (i, j), i ≠ j, within the allowed keyframe distance.
std::vector<std::pair<int, int>> keyframe_pairs(int n, int max_distance) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && (max_distance <= 0 || std::abs(i - j) <= max_distance)) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace

SfmRun run_sfm(const std::vector<SfmKeyframe>& kfs, unsigned factors, const SfmOptions& o,
               const FactorOptions& fo, const FeatureOptions& feature_options, GraphOptions graph) {
  if (kfs.size() < 2) throw std::invalid_argument("run_sfm: needs at least two keyframes");
  const int n = static_cast<int>(kfs.size());
  const auto t0 = std::chrono::steady_clock::now();
  SfmRun run;
  run.factors = factors;

  // The perturbed start, identical for every factor set of one seed.
  std::mt19937_64 rng(static_cast<std::uint64_t>(o.seed));
  std::normal_distribution<double> nt(0.0, o.perturb_translation), nr(0.0, o.perturb_rotation);
  std::vector<SE3d> start(n);
  std::vector<Eigen::VectorXd> codes(n);
  Values values;
  for (int k = 0; k < n; ++k) {
    SE3d::Tangent xi;
    xi << nt(rng), nt(rng), nt(rng), nr(rng), nr(rng), nr(rng);
    start[k] = k == 0 ? kfs[k].T_wc_true : kfs[k].T_wc_true * SE3d::exp(xi);
    codes[k] = kfs[k].initial_code;
    values.insert(Key::keyframe_pose(k), start[k]);
    values.insert(Key::keyframe_code(k), codes[k]);
  }
  run.before = sfm_metrics(kfs, start, codes);

  FactorList fixed;  // priors, reprojection and geometric factors: the same at every level
  fixed.push_back(make_pose_prior(Key::keyframe_pose(0), kfs[0].T_wc_true, fo.pose_prior));
  for (int k = 0; k < n; ++k) {
    const int size = kfs[k].keyframe->code_size();
    fixed.push_back(o.prior_on_prediction && kfs[k].prior_mean.size() == size
                        ? make_code_prior(Key::keyframe_code(k), kfs[k].prior_mean, fo.code_prior)
                        : make_code_prior(Key::keyframe_code(k), size, fo.code_prior));
  }
  const auto pairs = keyframe_pairs(n, o.max_pair_distance);
  if (factors & kSfmReprojection) {
    BriskDetector detector(feature_options.keypoints);
    std::vector<FrameFeatures> features;
    for (const SfmKeyframe& k : kfs) {
      FrameFeatures detected = detector.detect(k.keyframe->level(0).image), subset;
      features.push_back(features_for_pairs(detected, feature_options.keypoints, subset));
    }
    for (auto [i, j] : pairs) {
      if (j < i) continue;  // one matching per unordered pair, used in both directions
      const PairMatches pm = match_pair(features[i], features[j], kfs[i].keyframe->level(0).camera, feature_options);
      if (pm.pairs.empty()) continue;
      std::vector<Correspondence> ij, ji;
      for (const PixelPair& p : pm.pairs) {
        ij.push_back({p.x_i.cast<double>(), p.x_j.cast<double>(), 1.0});
        ji.push_back({p.x_j.cast<double>(), p.x_i.cast<double>(), 1.0});
      }
      run.matches += static_cast<int>(pm.pairs.size());
      fixed.push_back(std::make_shared<ReprojectionFactor>(Key::keyframe_pose(i), Key::keyframe_code(i),
                                                           Key::keyframe_pose(j), kfs[i].keyframe,
                                                           kfs[j].keyframe->level(0).camera, ij, fo.reprojection));
      fixed.push_back(std::make_shared<ReprojectionFactor>(Key::keyframe_pose(j), Key::keyframe_code(j),
                                                           Key::keyframe_pose(i), kfs[j].keyframe,
                                                           kfs[i].keyframe->level(0).camera, ji, fo.reprojection));
    }
  }
  if (factors & kSfmGeometric) {
    for (auto [i, j] : pairs)
      fixed.push_back(std::make_shared<GeometricFactor>(Key::keyframe_pose(i), Key::keyframe_code(i),
                                                        Key::keyframe_pose(j), Key::keyframe_code(j), kfs[i].keyframe,
                                                        kfs[j].keyframe, 0, fo.geometric));
  }

  graph.relinearize_threshold_pose = 0;
  graph.relinearize_threshold_vector = 0;
  graph.max_iterations_per_update = std::max(1, o.iterations_per_level);
  IncrementalSolver solver(graph);
  const int coarsest = std::min(o.coarsest_level, kfs[0].keyframe->num_levels() - 1);
  if (factors & kSfmPhotometric) {
    std::vector<FactorId> previous;
    for (int level = coarsest; level >= 0; --level) {
      FactorList add = level == coarsest ? fixed : FactorList{};
      // Occlusions are masked at the estimate each level starts from.
      const bool mask = fo.photometric.mask_occlusions;
      const Values now = mask && level != coarsest ? solver.estimate() : Values{};
      const Values& at = level == coarsest ? values : now;
      for (auto [i, j] : pairs) {
        auto f = std::make_shared<PhotometricFactor>(Key::keyframe_pose(i), Key::keyframe_code(i),
                                                     Key::keyframe_pose(j), kfs[i].keyframe, kfs[j].keyframe, level,
                                                     fo.photometric);
        if (mask) {
          auto masked = f->without_occluded(at, at.vector(Key::keyframe_code(j)));
          run.occluded_pixels += masked->occluded_pixels();
          f = std::move(masked);
        }
        add.push_back(std::move(f));
      }
      const UpdateStats s = solver.update(add, level == coarsest ? values : Values{}, previous);
      run.iterations += s.iterations;
      // The photometric factors of this level are the last |pairs| ids added.
      previous.assign(s.new_factor_ids.end() - static_cast<std::ptrdiff_t>(pairs.size()), s.new_factor_ids.end());
    }
  } else {
    const UpdateStats s = solver.update(fixed, values);
    run.iterations += s.iterations;
    const UpdateStats more = solver.optimize(o.iterations_per_level * coarsest);
    run.iterations += more.iterations;
  }

  std::vector<SE3d> T(n);
  for (int k = 0; k < n; ++k) {
    T[k] = solver.pose(Key::keyframe_pose(k));
    codes[k] = solver.vector(Key::keyframe_code(k));
  }
  run.after = sfm_metrics(kfs, T, codes);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace df
