// `dfslam synth ...`: the synthetic RGB-D sequence generator (src/synth).
//   dfslam synth --scene S --motion M --frames N --seed K --size WxH --out DIR   one sequence
//   dfslam synth --spec DIR/scene.yaml --out DIR2                                 the same again
//   dfslam synth suite --out DIR                                                  the benchmark suite
//   dfslam synth training --frames N --out DIR                                    training clips
//   dfslam synth sheet DIR --out sheet.png                                        a contact sheet
//   dfslam synth mesh MESH.ply --poses T.txt --calib C.yaml --out DIR             a mesh from poses
// Options come from the configuration's `synth` section (`dfslam config --dump`); --threads
// overrides synth.render.threads. Progress goes to stderr, a summary to stdout.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "apps/commands.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/atomic_folder.h"
#include "io/calibration_file.h"
#include "io/config_file.h"
#include "io/image_file.h"
#include "io/trajectory_file.h"
#include "synth/contact_sheet.h"
#include "synth/furniture_catalog.h"
#include "synth/generator.h"
#include "synth/mesh_renderer.h"
#include "synth/sequence_writer.h"
#include "synth/suite.h"
#include "synth/synthetic_camera.h"
#include "synth/training_set.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string megabytes(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  return buf;
}

/// Progress of long runs on stderr: a line rewritten in place on a terminal, a line per 10%
/// otherwise (logs), nothing with --quiet.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(::isatty(2) != 0) {}

  void start(const std::string& label) {
    label_ = label;
    last_ = Clock::now();
    last_decile_ = -1;
    first_done_ = -1;
  }
  void update(int done, int total) {
    if (quiet_ || total <= 0) return;
    // The rate counts from the first frame done, not from the scene's preparation.
    if (first_done_ < 0) first_done_ = done, start_ = Clock::now();
    const double elapsed = since(start_);
    const int decile = 10 * done / total;
    const bool due = tty_ ? std::chrono::duration<double>(Clock::now() - last_).count() > 0.25 || done == total
                          : decile != last_decile_;
    if (!due) return;
    last_ = Clock::now();
    last_decile_ = decile;
    const double rate = elapsed > 0 ? (done - first_done_) / elapsed : 0;
    const double eta = rate > 0 ? (total - done) / rate : 0;
    char line[256];
    std::snprintf(line, sizeof line, "%s %d/%d frames (%3d%%), %.1f frames/s, %.0f s left", label_.c_str(), done, total,
                  100 * done / total, rate, eta);
    std::cerr << (tty_ ? "\r\033[K" : "") << line << (tty_ ? "" : "\n") << std::flush;
  }
  void end() {
    if (!quiet_ && tty_) std::cerr << "\n";
  }
  void note(const std::string& text) {
    if (!quiet_) std::cerr << text << "\n";
  }

 private:
  bool quiet_, tty_;
  std::string label_;
  Clock::time_point start_, last_;
  int last_decile_ = -1;
  int first_done_ = -1;
};

synth::SynthOptions options_with_threads(const Context& ctx, int threads) {
  synth::SynthOptions o = ctx.config.synth;
  if (threads >= 0) o.render.threads = threads;
  o.validate();
  return o;
}

/// The output folder of a synth command, written all-or-nothing (io/atomic_folder.h): an
/// interrupted run leaves nothing under DIR, and --force replaces DIR, at the end, only when it
/// holds output of dfslam synth (`marker` is the file that every such output has).
std::unique_ptr<AtomicFolder> output_folder(const std::string& dir, bool force, const char* marker) {
  const std::string m = marker;
  return std::make_unique<AtomicFolder>(dir, force ? Overwrite::kYes : Overwrite::kNo,
                                        [m](const fs::path& p) { return fs::exists(p / m); });
}

void add_common(CLI::App* cmd, int& threads, bool& force, bool& quiet) {
  cmd->add_option("--threads", threads, "rendering threads (default synth.render.threads; 0: all); output is identical for any count")
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_flag("--force", force, "replace an existing output made by dfslam synth");
  cmd->add_flag("--quiet", quiet, "no progress on stderr");
}

// ---- dfslam synth -----------------------------------------------------------------------------
struct SequenceArgs {
  synth::SequenceSpec spec;
  std::string spec_file, out;
  int threads = -1;
  bool force = false, quiet = false;
};

void run_sequence(Context& ctx, SequenceArgs& a, CLI::App* cmd) {
  if (a.out.empty()) throw UsageError("synth: --out DIR is required (or use a subcommand: suite, training, sheet, mesh)");
  synth::SequenceSpec spec = a.spec;
  synth::SynthOptions options = ctx.config.synth;
  if (!a.spec_file.empty()) {
    // The spec file's sequence and options; flags given on the command line still win.
    synth::SequenceDescription d{spec, options};
    load_options_file(a.spec_file, d);
    options = d.synth;
    const synth::SequenceSpec& f = d.sequence;
    if (!cmd->count("--scene")) spec.scene = f.scene;
    if (!cmd->count("--motion")) spec.motion = f.motion;
    if (!cmd->count("--frames")) spec.frames = f.frames;
    if (!cmd->count("--seed")) spec.seed = f.seed;
    if (!cmd->count("--trajectory-seed")) spec.trajectory_seed = f.trajectory_seed;
    if (!cmd->count("--size")) spec.size = f.size;
  }
  if (a.threads >= 0) options.render.threads = a.threads;
  options.validate();
  spec.validate();
  Progress progress(a.quiet);
  progress.start(spec.scene + "/" + spec.motion);
  const auto start = Clock::now();
  const auto folder = output_folder(a.out, a.force, synth::kDescriptionFile);
  const synth::SequenceStats s = synth::generate_sequence(spec, options, folder->str(), false,
                                                          [&](int done, int total) { progress.update(done, total); });
  folder->commit();
  progress.end();
  std::printf("wrote %s: %d frames %s (%s scene, seed %d; %s motion) in %.1f s (scene %.1f s), %s\n", a.out.c_str(),
              s.frames, spec.size.c_str(), spec.scene.c_str(), spec.seed, spec.motion.c_str(), since(start),
              s.prepare_seconds, megabytes(s.bytes).c_str());
}

// ---- dfslam synth suite -----------------------------------------------------------------------
struct SuiteArgs {
  std::string out, size = "640x480", only;
  int frames = 0, threads = -1;
  bool force = false, quiet = false, list = false;
};

void run_suite(Context& ctx, const SuiteArgs& a) {
  std::vector<synth::SuiteEntry> entries = synth::standard_suite(a.size, a.frames);
  if (a.list) {
    for (const synth::SuiteEntry& e : entries)
      std::printf("%-22s %-14s %-5s %5d frames  %s\n", e.name.c_str(), e.spec.scene.c_str(), e.spec.motion.c_str(),
                  e.spec.frames, e.purpose.c_str());
    return;
  }
  if (a.out.empty()) throw UsageError("synth suite: --out DIR is required");
  if (!a.only.empty()) {
    std::vector<synth::SuiteEntry> picked;
    std::stringstream names(a.only);
    for (std::string n; std::getline(names, n, ',');) {
      bool found = false;
      for (const synth::SuiteEntry& e : entries)
        if (e.name == n) picked.push_back(e), found = true;
      if (!found) throw UsageError("synth suite --only: no sequence named '" + n + "' (see `dfslam synth suite --list`)");
    }
    entries = picked;
  }
  const synth::SynthOptions options = options_with_threads(ctx, a.threads);
  Progress progress(a.quiet);
  const auto start = Clock::now();
  const auto folder = output_folder(a.out, a.force, "suite.txt");
  const std::vector<synth::SequenceStats> stats = synth::generate_suite(
      entries, options, folder->str(), false,
      [&](int i, int n, const synth::SuiteEntry& e) {
        progress.start("[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " + e.name);
      },
      [&](int done, int all) {
        progress.update(done, all);
        if (done == all) progress.end();
      });
  folder->commit();
  std::size_t bytes = 0;
  int frames = 0;
  for (const synth::SequenceStats& s : stats) bytes += s.bytes, frames += s.frames;
  std::printf("wrote the suite to %s: %zu sequences, %d frames in %.1f s, %s (index: suite.txt)\n", a.out.c_str(),
              stats.size(), frames, since(start), megabytes(bytes).c_str());
}

// ---- dfslam synth training ----------------------------------------------------------------------
struct TrainingArgs {
  synth::TrainingOptions t;
  std::string out;
  int threads = -1;
  bool force = false, quiet = false;
};

void run_training(Context& ctx, const TrainingArgs& a) {
  if (a.out.empty()) throw UsageError("synth training: --out DIR is required");
  a.t.validate();
  const synth::SynthOptions options = options_with_threads(ctx, a.threads);
  Progress progress(a.quiet);
  progress.start("training");
  const auto start = Clock::now();
  const auto folder = output_folder(a.out, a.force, "clips.txt");
  const synth::TrainingStats s = synth::generate_training_set(
      a.t, options, folder->str(), false, {}, [&](int done, int total) { progress.update(done, total); });
  folder->commit();
  progress.end();
  std::printf("wrote the training set to %s: %d clips over %d scenes, %d frames %s in %.1f s, %s (index: clips.txt)\n",
              a.out.c_str(), s.clips, s.scenes, s.frames, a.t.size.c_str(), since(start), megabytes(s.bytes).c_str());
  if (s.failed > 0) std::printf("  %d clips took another motion family (no valid path for the first one)\n", s.failed);
}

// ---- dfslam synth sheet ---------------------------------------------------------------------------
struct SheetArgs {
  std::string folder, out;
  synth::ContactSheetOptions o;
  bool no_depth = false, force = false;
};

void run_sheet(Context& ctx, SheetArgs& a) {
  a.o.depth = !a.no_depth;
  check_output_file(a.out, a.force ? Overwrite::kYes : Overwrite::kNo);
  const std::vector<std::string> seqs = synth::find_sequences(a.folder);
  const ImageRgb8 sheet = synth::make_contact_sheet(seqs, a.o, ctx.config.io);
  write_png(a.out, sheet, a.force ? Overwrite::kYes : Overwrite::kNo);
  std::printf("wrote %s: %dx%d, %zu of %zu sequences, %d frames each\n", a.out.c_str(), sheet.width(), sheet.height(),
              std::min<std::size_t>(seqs.size(), static_cast<std::size_t>(a.o.max_rows)), seqs.size(), a.o.samples);
}

// ---- dfslam synth mesh ------------------------------------------------------------------------------
struct MeshArgs {
  std::string mesh, poses, calib, out;
  int threads = -1;
  bool force = false, quiet = false;
};

void run_mesh(Context& ctx, const MeshArgs& a) {
  if (a.out.empty()) throw UsageError("synth mesh: --out: the folder name is empty");
  const synth::TriangleMesh mesh = synth::read_ply_mesh(a.mesh);
  const CameraModel camera = read_calibration_file(a.calib);
  if (!camera.distortion.is_identity())
    throw InputError(a.calib, "synth mesh renders an undistorted pinhole camera; the calibration has distortion");
  const Trajectory poses = read_tum_trajectory(a.poses);
  if (poses.empty()) throw InputError(a.poses, "holds no poses");
  const int threads = a.threads >= 0 ? a.threads : ctx.config.synth.render.threads;
  const synth::MeshRenderer renderer(mesh);
  const auto folder = output_folder(a.out, a.force, synth::kDescriptionFile);
  synth::prepare_output_folder(folder->str(), false);
  synth::SequenceWriter writer(folder->str(), "dfslam synth mesh: " + fs::path(a.mesh).filename().string());
  Progress progress(a.quiet);
  progress.start("mesh");
  const auto start = Clock::now();
  ImageRgb8 colour;
  ImageF depth;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    renderer.render(camera.pinhole, poses[i].T_wc, threads, &colour, &depth);
    writer.write_frame(poses[i].timestamp, colour, depth);
    progress.update(static_cast<int>(i + 1), static_cast<int>(poses.size()));
  }
  progress.end();
  const std::string description = std::string(synth::kDescriptionMarker) + ", made by `dfslam synth mesh`.\n# mesh: " +
                                  a.mesh + " (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                                  std::to_string(mesh.triangles.size()) + " triangles)\n# poses: " + a.poses +
                                  "\n# calibration: " + a.calib + "\n";
  writer.finish(poses, camera, description);
  folder->commit();
  std::printf("wrote %s: %zu frames %dx%d rendered from %s in %.1f s, %s\n", a.out.c_str(), poses.size(),
              camera.pinhole.width, camera.pinhole.height, a.mesh.c_str(), since(start),
              megabytes(writer.bytes_written()).c_str());
}
}  // namespace

void register_synth_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("synth", "Generate synthetic RGB-D sequences (TUM layout) with exact depth and poses");
  cmd->require_subcommand(0, 1);
  auto seq = std::make_shared<SequenceArgs>();
  cmd->add_option("--scene", seq->spec.scene, "office, living_room, corridor, tabletop, textured_wall or low_texture")
      ->capture_default_str();
  cmd->add_option("--motion", seq->spec.motion, "xyz, rpy, 360, desk, loop, fast or tour")->capture_default_str();
  cmd->add_option("--frames", seq->spec.frames, "number of frames")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", seq->spec.seed, "scene seed (>= 0)")->capture_default_str();
  cmd->add_option("--trajectory-seed", seq->spec.trajectory_seed, "trajectory seed (default: the scene seed)");
  cmd->add_option("--size", seq->spec.size, "image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--spec", seq->spec_file, "a sequence's scene.yaml: make that sequence again (flags override it)");
  cmd->add_option("--out", seq->out, "output folder (TUM layout)");
  add_common(cmd, seq->threads, seq->force, seq->quiet);
  cmd->callback([&ctx, seq, cmd] {
    if (!cmd->get_subcommands().empty()) return;  // a subcommand ran instead
    run_sequence(ctx, *seq, cmd);
  });

  auto suite = std::make_shared<SuiteArgs>();
  auto* s = cmd->add_subcommand("suite", "The standard benchmark suite (every scene and motion family, 450-1000 frames each)");
  s->add_option("--out", suite->out, "output folder; one sub-folder per sequence and suite.txt");
  s->add_option("--size", suite->size, "image size WIDTHxHEIGHT")->capture_default_str();
  s->add_option("--frames", suite->frames, "frames per sequence instead of each one's own length (a quick preview)");
  s->add_option("--only", suite->only, "comma-separated names of the sequences to make");
  s->add_flag("--list", suite->list, "list the suite's sequences and exit");
  add_common(s, suite->threads, suite->force, suite->quiet);
  s->callback([&ctx, suite] { run_suite(ctx, *suite); });

  auto train = std::make_shared<TrainingArgs>();
  auto* t = cmd->add_subcommand("training", "Training data: many short clips over many seeded scenes");
  t->add_option("--frames", train->t.frames, "frames in all")->required();
  t->add_option("--out", train->out, "output folder; one sub-folder per clip and clips.txt");
  t->add_option("--size", train->t.size, "image size WIDTHxHEIGHT")->capture_default_str();
  t->add_option("--clip-frames", train->t.clip_frames, "frames per clip")->capture_default_str();
  t->add_option("--clips-per-scene", train->t.clips_per_scene, "clips that share one scene")->capture_default_str();
  t->add_option("--seed", train->t.seed, "seed of the whole set")->capture_default_str();
  t->add_option("--texture-size", train->t.texture_size, "texels per side of periodic textures")->capture_default_str();
  add_common(t, train->threads, train->force, train->quiet);
  t->callback([&ctx, train] { run_training(ctx, *train); });

  auto sheet = std::make_shared<SheetArgs>();
  auto* sh = cmd->add_subcommand("sheet", "A contact sheet of sample frames and depth maps of one or many sequences");
  sh->add_option("FOLDER", sheet->folder, "a sequence, or a folder of sequences (a suite, a training set)")->required();
  sh->add_option("--out", sheet->out, "the PNG to write")->required();
  sh->add_option("--samples", sheet->o.samples, "frames per sequence")->capture_default_str();
  sh->add_option("--tile-width", sheet->o.tile_width, "[px] width of each image")->capture_default_str();
  sh->add_option("--max-rows", sheet->o.max_rows, "sequences shown at most")->capture_default_str();
  sh->add_flag("--no-depth", sheet->no_depth, "colour only");
  sh->add_flag("--force", sheet->force, "replace an existing PNG");
  sh->callback([&ctx, sheet] { run_sheet(ctx, *sheet); });

  auto* fu = cmd->add_subcommand("furniture", "The furniture catalogue synth.scene.furniture_folder names (\"auto\" here "
                                              "when unset): models per kind, per archive, and every model with its "
                                              "creator and licence (--list)");
  auto list = std::make_shared<bool>(false);
  fu->add_flag("--list", *list, "one line per model: kind, size [m], id, name, creator, licence");
  fu->callback([&ctx, list] {
    const std::string setting = ctx.config.synth.scene.furniture_folder.empty() ? "auto" : ctx.config.synth.scene.furniture_folder;
    synth::FurnitureCatalogOptions fo;
    fo.max_obj_bytes = static_cast<std::size_t>(ctx.config.synth.scene.furniture_max_obj_kb) * 1000;
    const synth::FurnitureCatalog c = synth::FurnitureCatalog::open(setting, fo);
    std::map<std::string, int> kinds, archives;
    for (const auto& m : c.models()) ++kinds[synth::to_string(m.kind)], ++archives[fs::path(m.archive).filename().string()];
    std::printf("%zu usable models in %s (OBJ <= %d kB; doors, windows, vehicles, people, exteriors left out)\n",
                c.models().size(), setting.c_str(), ctx.config.synth.scene.furniture_max_obj_kb);
    for (const auto& [k, n] : kinds) std::printf("  %-9s %d\n", k.c_str(), n);
    for (const auto& [a, n] : archives) std::printf("  %s: %d\n", a.c_str(), n);
    if (*list)
      for (const auto& m : c.models())
        std::printf("%s\t%.2fx%.2fx%.2f\t%s\t%s\t%s\t%s\n", synth::to_string(m.kind), m.size.x(), m.size.y(), m.size.z(),
                    m.id.c_str(), m.name.c_str(), m.creator.c_str(), m.licence.c_str());
  });

  auto mesh = std::make_shared<MeshArgs>();
  auto* m = cmd->add_subcommand("mesh", "Render a PLY triangle mesh along a trajectory: colour and exact depth, TUM layout");
  m->add_option("MESH", mesh->mesh, "PLY mesh (vertex x y z [red green blue], face vertex_indices)")->required();
  m->add_option("--poses", mesh->poses, "TUM trajectory of T_wc poses to render from")->required();
  m->add_option("--calib", mesh->calib, "calibration YAML of the (undistorted) camera")->required();
  m->add_option("--out", mesh->out, "output folder (TUM layout)")->required();
  add_common(m, mesh->threads, mesh->force, mesh->quiet);
  m->callback([&ctx, mesh] { run_mesh(ctx, *mesh); });
}

}  // namespace df::app
