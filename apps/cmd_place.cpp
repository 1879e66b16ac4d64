// `dfslam vocab INPUTS... --out FILE`: trains a place-recognition vocabulary (a k-majority tree or
// hash words with idf) on BRISK descriptors of images and datasets, seeded and deterministic.
// `dfslam place-eval DATASETS...`: measures place recognition on sequences with depth and ground
// truth: recall and precision of each query's best candidate among earlier keyframes outside the
// active window, a precision-recall plot and the query time (docs/place.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image_ops.h"
#include "core/rectifier.h"
#include "features/keypoints.h"
#include "io/atomic_file.h"
#include "io/image_file.h"
#include "io/open_sequence.h"
#include "place/hash_vocabulary.h"
#include "place/keyframe_database.h"
#include "place/precision_recall.h"
#include "place/same_place.h"
#include "place/vocabulary_tree.h"

namespace df::app {
namespace {

bool is_image_file(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return std::filesystem::is_regular_file(p) && (e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp");
}

/// An image file on the network camera: scaled to cover it and centre-cropped, gray in [0, 1].
ImageF load_image_on_network_camera(const std::string& path, const RectifierOptions& net) {
  const ImageRgb8 rgb = read_colour_image(path);
  CameraModel m;
  const double w = rgb.width(), h = rgb.height();
  m.pinhole = PinholeCamera{w, w, (w - 1) / 2, (h - 1) / 2, rgb.width(), rgb.height()};
  const Rectifier rect(m, fit_target_camera(m, net.width, net.height));
  return rect.rectify(to_gray_float(rgb));
}

// ---------------------------------------------------------------------------------------------
// dfslam vocab

struct VocabArgs {
  std::vector<std::string> inputs;
  std::string out, kind = "tree";
  int stride = 5;
  bool force = false, quiet = false;
};

void vocab_command(Context& ctx, const VocabArgs& a, PlaceOptions place) {
  if (a.kind != "tree" && a.kind != "hash") throw UsageError("--kind: tree or hash, got " + a.kind);
  if (a.kind == "tree") validate(place.tree);
  else validate(place.hash);
  if (!a.force && std::filesystem::exists(a.out))
    throw InputError(a.out, "exists; pass --force to replace it");
  BriskDetector detector(ctx.config.features.keypoints);
  std::vector<Descriptors> images;
  long descriptors = 0;
  const auto add = [&](const ImageF& gray) {
    FrameFeatures f = detector.detect(gray);
    descriptors += f.size();
    images.push_back(std::move(f.descriptors));
    if (!a.quiet && images.size() % 10 == 0)
      std::fprintf(stderr, "\rvocab: %zu images, %ld descriptors", images.size(), descriptors);
  };
  for (const std::string& in : a.inputs) {
    if (is_image_file(in)) {
      add(load_image_on_network_camera(in, ctx.config.camera));
      continue;
    }
    const auto seq = open_sequence(in, ctx.config.io);
    if (!seq->is_indexed()) throw InputError(in, "dfslam vocab needs images or datasets, not a live stream");
    const CameraModel& colour = seq->calibration().colour;
    const Rectifier rect(colour, fit_target_camera(colour, ctx.config.camera.width, ctx.config.camera.height));
    for (std::size_t i = 0; i < seq->size(); i += static_cast<std::size_t>(a.stride))
      add(rect.rectify(to_gray_float(seq->load(i).colour)));
  }
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (descriptors == 0) throw InputError(a.inputs.front(), "no BRISK keypoints found in the inputs");
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Vocabulary> v;
  if (a.kind == "tree") {
    v = std::make_unique<VocabularyTree>(VocabularyTree::train(images, place.tree, [&](int level, int depth) {
      if (!a.quiet) std::fprintf(stderr, "\rvocab: clustering level %d of %d", level, depth);
    }));
    if (!a.quiet) std::fprintf(stderr, "\n");
  } else {
    v = std::make_unique<HashVocabulary>(HashVocabulary::train(images, place.hash));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  save_vocabulary(*v, a.out, a.force);
  std::printf("%s: %s (from %ld descriptors, %.1f s)\n", a.out.c_str(), v->description().c_str(), descriptors, seconds);
}

// ---------------------------------------------------------------------------------------------
// dfslam place-eval

struct EvalArgs {
  std::vector<std::string> datasets, vocabularies, distractors;
  std::string plot, json, title = "place recognition";
  int stride = 5, min_gap = 10;
  bool force = false, normalise = false;
};

struct Keyframes {
  std::string name;
  std::vector<FrameFeatures> features;
  std::vector<std::vector<char>> same;  ///< same[q][j], j < q
  std::vector<int> frames;              ///< frame index of each keyframe
};

Keyframes load_keyframes(Context& ctx, const std::string& path, int stride, BriskDetector& detector,
                         const SamePlaceOptions& same) {
  const auto seq = open_sequence(path, ctx.config.io);
  if (!seq->is_indexed()) throw InputError(path, "dfslam place-eval needs a dataset, not a live stream");
  const Calibration& calib = seq->calibration();
  const Rectifier rect(calib.colour, fit_target_camera(calib.colour, ctx.config.camera.width, ctx.config.camera.height));
  Keyframes k;
  k.name = path;
  std::vector<PlaceView> views;
  int usable = 0;
  for (std::size_t i = 0; i < seq->size(); ++i) {
    if (!seq->info(i).has_depth() || !seq->info(i).has_ground_truth()) continue;
    if (usable++ % stride != 0) continue;
    const Frame f = seq->load(i);
    k.features.push_back(detector.detect(rect.rectify(to_gray_float(f.colour))));
    views.push_back({rect.target(), *f.T_wc, rect.rectify_depth(*f.depth, calib.depth_camera())});
    k.frames.push_back(static_cast<int>(i));
  }
  if (k.features.empty()) throw InputError(path, "has no frames with both depth and ground truth");
  k.same.resize(views.size());
  for (std::size_t q = 0; q < views.size(); ++q)
    for (std::size_t j = 0; j < q; ++j) k.same[q].push_back(same_place(views[q], views[j], same) ? 1 : 0);
  return k;
}

struct VocabularyResult {
  std::string label;
  std::vector<QueryOutcome> outcomes;
  int queries = 0, positives = 0;
  double query_seconds = 0;
  int max_keyframes = 0;
};

/// Each keyframe of `k` in turn queries the database of the earlier ones outside the active
/// window (and the distractors, ids < 0, never the same place), then joins it.
/// With `normalise`, scores are divided by the query's score against the previous keyframe (DBoW2's
/// normalised similarity), which makes one threshold fit scenes of more and less texture.
void evaluate(const Keyframes& k, const std::vector<FrameFeatures>& distractors,
              const std::shared_ptr<const Vocabulary>& v, const PlaceOptions& place, int min_gap, bool normalise,
              VocabularyResult& r) {
  KeyframeDatabase db(v, place.database);
  for (std::size_t d = 0; d < distractors.size(); ++d) db.add(-1 - static_cast<int>(d), distractors[d]);
  for (int q = 0; q < static_cast<int>(k.features.size()); ++q) {
    bool positive = false;
    for (int j = 0; j + min_gap <= q; ++j) positive = positive || k.same[static_cast<std::size_t>(q)][static_cast<std::size_t>(j)];
    if (q >= min_gap) {
      ++r.queries;
      r.positives += positive;
      const auto t0 = std::chrono::steady_clock::now();
      const ImageWords words = db.transform(k.features[static_cast<std::size_t>(q)].descriptors);
      const auto c = db.query(words, 1, KeyframeDatabase::exclude_near(q, min_gap));
      r.query_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double ref = normalise ? l1_score(words.bow, db.words(q - 1).bow) : 1.0;
      if (!c.empty())
        r.outcomes.push_back({ref > 0 ? c[0].score / ref : 0.0, c[0].keyframe_id >= 0 &&
                                              k.same[static_cast<std::size_t>(q)][static_cast<std::size_t>(c[0].keyframe_id)] != 0});
    }
    db.add(q, k.features[static_cast<std::size_t>(q)]);
  }
  r.max_keyframes = std::max(r.max_keyframes, db.size());
}

void place_eval_command(Context& ctx, const EvalArgs& a, const PlaceOptions& place) {
  validate(place.same_place);
  validate(place.database);
  std::vector<std::string> vocab_paths = a.vocabularies;
  if (vocab_paths.empty()) vocab_paths.push_back(place.vocabulary.empty() ? default_vocabulary_path() : place.vocabulary);
  std::vector<std::shared_ptr<const Vocabulary>> vocabularies;
  for (const std::string& p : vocab_paths) vocabularies.push_back(load_vocabulary(p));
  BriskDetector detector(ctx.config.features.keypoints);
  std::vector<VocabularyResult> results(vocabularies.size());
  for (std::size_t i = 0; i < vocabularies.size(); ++i)
    results[i].label = std::filesystem::path(vocab_paths[i]).filename().string() + " (" + to_string(vocabularies[i]->kind()) + ")";
  std::vector<FrameFeatures> distractors;
  for (const std::string& d : a.distractors) {
    const auto seq = open_sequence(d, ctx.config.io);
    if (!seq->is_indexed()) throw InputError(d, "distractors must be a dataset, not a live stream");
    const CameraModel& colour = seq->calibration().colour;
    const Rectifier rect(colour, fit_target_camera(colour, ctx.config.camera.width, ctx.config.camera.height));
    for (std::size_t i = 0; i < seq->size(); i += static_cast<std::size_t>(a.stride))
      distractors.push_back(detector.detect(rect.rectify(to_gray_float(seq->load(i).colour))));
  }
  if (!distractors.empty()) std::fprintf(stderr, "%zu distractor keyframes\n", distractors.size());
  nlohmann::json datasets = nlohmann::json::array();
  for (const std::string& d : a.datasets) {
    const Keyframes k = load_keyframes(ctx, d, a.stride, detector, place.same_place);
    int pairs = 0;
    for (const auto& row : k.same)
      for (char s : row) pairs += s;
    std::fprintf(stderr, "%s: %zu keyframes, %d same-place pairs\n", d.c_str(), k.features.size(), pairs);
    datasets.push_back({{"path", d}, {"keyframes", k.features.size()}, {"same_place_pairs", pairs}});
    for (std::size_t i = 0; i < vocabularies.size(); ++i) evaluate(k, distractors, vocabularies[i], place, a.min_gap, a.normalise, results[i]);
  }
  std::printf("| vocabulary | queries | with a true place | recall @ P=1 | recall @ P>=0.9 | top-1 recall | top-1 precision | AP | query [ms] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<PrCurve> curves;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const VocabularyResult& r = results[i];
    const std::vector<PrPoint> curve = precision_recall_curve(r.outcomes, r.positives);
    // Accepting every best candidate: the share of the queries with a true place that find one
    // first, and the share of all best candidates that are right.
    const double p_all = curve.empty() ? 0 : curve.back().precision, r_all = curve.empty() ? 0 : curve.back().recall;
    const double ms = r.queries > 0 ? 1e3 * r.query_seconds / r.queries : 0;
    const double r1 = recall_at_precision(curve, 1.0), r09 = recall_at_precision(curve, 0.9), ap = average_precision(curve);
    std::printf("| %s | %d | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", r.label.c_str(), r.queries, r.positives, r1,
                r09, r_all, p_all, ap, ms);
    curves.push_back({r.label, curve});
    nlohmann::json pts = nlohmann::json::array();
    for (const PrPoint& p : curve) pts.push_back({p.threshold, p.precision, p.recall});
    runs.push_back({{"vocabulary", vocab_paths[i]}, {"description", vocabularies[i]->description()},
                    {"queries", r.queries}, {"positives", r.positives}, {"recall_at_precision_1", r1},
                    {"recall_at_precision_0.9", r09}, {"top1_recall", r_all}, {"top1_precision", p_all}, {"average_precision", ap}, {"query_ms", ms},
                    {"curve_threshold_precision_recall", pts}});
  }
  const Overwrite ow = a.force ? Overwrite::kYes : Overwrite::kNo;
  if (!a.plot.empty()) write_file_atomic(a.plot, render_precision_recall_png(curves, a.title), ow);
  if (!a.json.empty()) {
    const nlohmann::json j{{"datasets", datasets}, {"distractors", a.distractors}, {"distractor_keyframes", distractors.size()},
                           {"stride", a.stride}, {"min_gap", a.min_gap}, {"normalised", a.normalise}, {"runs", runs}};
    write_file_atomic(a.json, j.dump(2) + "\n", ow);
  }
}

}  // namespace

void register_place_commands(CLI::App& root, Context& ctx) {
  auto place = std::make_shared<PlaceOptions>();
  auto* v = root.add_subcommand("vocab", "Train a place-recognition vocabulary (BRISK bag of words) on images and datasets");
  auto va = std::make_shared<VocabArgs>();
  v->add_option("INPUTS", va->inputs, "image files and dataset folders (dfslam synth output, TUM, ...)")->required();
  v->add_option("--out", va->out, "the vocabulary file to write")->required();
  v->add_flag("--force", va->force, "replace an existing --out file");
  v->add_option("--kind", va->kind, "tree (k-majority vocabulary tree) or hash (fixed random bits, idf only)")
      ->capture_default_str();
  v->add_option("--stride", va->stride, "use every N-th frame of a dataset")->check(CLI::PositiveNumber)->capture_default_str();
  v->add_option("--branching", place->tree.branching, "tree: children per node")->capture_default_str();
  v->add_option("--depth", place->tree.depth, "tree: levels below the root")->capture_default_str();
  v->add_option("--iterations", place->tree.iterations, "tree: most k-majority iterations per node")->capture_default_str();
  v->add_option("--seed", place->tree.seed, "tree: seed of the clustering; hash: of the bit choice")->capture_default_str();
  v->add_option("--bits", place->hash.bits, "hash: bits per word")->capture_default_str();
  v->add_option("--tables", place->hash.tables, "hash: words per feature")->capture_default_str();
  v->add_flag("--quiet", va->quiet, "no progress on stderr");
  v->callback([&ctx, va, place] {
    PlaceOptions p = *place;
    p.hash.seed = p.tree.seed;
    vocab_command(ctx, *va, p);
  });

  auto* e = root.add_subcommand("place-eval", "Recall and precision of place recognition on sequences with depth and ground truth");
  auto ea = std::make_shared<EvalArgs>();
  e->add_option("DATASETS", ea->datasets, "sequences with depth and ground truth (dfslam synth --motion loop, TUM, ...)")
      ->required();
  e->add_option("--vocab", ea->vocabularies, "vocabulary files to compare (default: the shipped models/vocabulary.bin)");
  e->add_option("--distractors", ea->distractors,
                "datasets of other places whose keyframes (every --stride-th frame) join every database first");
  e->add_option("--stride", ea->stride, "frames (with depth and ground truth) between keyframes")
      ->check(CLI::PositiveNumber)->capture_default_str();
  e->add_option("--min-gap", ea->min_gap, "queries skip the last N keyframes (the active window)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  e->add_option("--max-distance", place->same_place.max_distance, "same place: largest camera distance [m]")->capture_default_str();
  e->add_option("--min-overlap", place->same_place.min_overlap, "same place: smallest mutual view overlap")->capture_default_str();
  e->add_option("--plot", ea->plot, "write the precision-recall curves here (PNG)");
  e->add_option("--title", ea->title, "the plot's title")->capture_default_str();
  e->add_option("--json", ea->json, "write the results as JSON here");
  e->add_flag("--normalise", ea->normalise, "score relative to the query's score against the previous keyframe (DBoW2)");
  e->add_flag("--force", ea->force, "replace existing --plot / --json files");
  e->callback([&ctx, ea, place] { place_eval_command(ctx, *ea, *place); });
}

}  // namespace df::app
