// `dfslam demo`: the main job on an embedded default, with nothing to download or provide: a short
// synthetic loop sequence is generated (an office, a closed camera path), the SLAM system runs on it
// monocularly with the shipped network weights (`dfslam run --eval`), and the evaluation against
// the generator's exact ground truth is printed; the run's outputs (trajectory, keyframe depth and
// uncertainty, point cloud, summary) are left in OUT/run, and its report (a self-contained HTML page
// and PNG plots) in OUT/report.html, whose path is printed last.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "apps/commands.h"
#include "apps/run_job.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "synth/generator.h"
#include "viz/run_report.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;

/// Marks a folder as made by the demo, so that a later run may replace its files but never a
/// folder the user made.
constexpr const char* kDemoMarker = ".dfslam-demo";

struct DemoSettings {
  int frames = 300;  ///< 10 s at 30 Hz
  /// The scene. Seed 4242 (240 frames), the demo's first choice, makes the map diverge (ATE 6.9 cm,
  /// depth absrel 3.1): a robustness bug left open in the system issue; 11 is the measured loop of
  /// docs/slam.md.
  int seed = 11;
  std::string scene = "office";
  std::string motion = "loop";
  std::string size = "320x240";  ///< the network camera's field of view, rendered at 320×240
};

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
  auto* cmd = root.add_subcommand("demo", "Run the embedded demo: generate a sequence, run the SLAM system on it");
  auto out = std::make_shared<std::string>("demo_output");
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--out", *out, "output folder (created; only a folder made by the demo is reused)")
      ->capture_default_str();
  cmd->add_flag("--force", *force, "write into an existing folder that the demo did not make");
  cmd->callback([&ctx, out, force] {
    const fs::path dir(*out);
    prepare_output_folder(dir, *force);
    const DemoSettings s;
    synth::SequenceSpec spec;
    spec.scene = s.scene;
    spec.motion = s.motion;
    spec.frames = s.frames;
    spec.seed = s.seed;
    spec.size = s.size;
    const std::string seq = (dir / "sequence").string();
    std::cout << "dfslam demo: generating a " << spec.frames << "-frame " << spec.scene << " " << spec.motion
              << " sequence (" << spec.size << ", exact depth and poses) into " << seq << " ...\n";
    synth::generate_sequence(spec, ctx.config.synth, seq, true);

    RunArgs a;
    a.source = seq;
    a.out = (dir / "run").string();
    a.eval = true;
    a.force = true;  // the demo's own previous run
    std::cout << "Running the SLAM system (monocular, shipped weights, factors " << ctx.config.slam.mapping.factors
              << ", offline mode) on it:\n";
    std::cout.flush();
    const RunResult r = run_slam(ctx, a);
    print_run_result(r, stdout);
    // The run's report (src/viz/run_report.h): one self-contained page and its plots beside it.
    const fs::path report_path = dir / "report.html";
    ReportOptions report_options;
    report_options.viz = ctx.config.viz;
    const BuiltReport report = build_report(a.out, report_options);
    if (!report.three_missing.empty())
      std::cerr << "dfslam demo: warning: the report has no 3-D view: " << report.three_missing << "\n";
    write_report(report, report_path, true);  // the demo's own folder: the previous report is replaced
    std::cout << "Look at " << a.out << "/map.ply (MeshLab, Open3D), " << a.out << "/keyframes/ (depth and sigma, mm), "
              << a.out << "/summary.json\n";
    std::cout << "Report: " << fs::absolute(report_path).lexically_normal().string() << " (open it in a browser)\n";
  });
}

}  // namespace df::app
