// `dfslam report RUN_DIR|MAP --out report.html [--groundtruth GT.txt] [--force]`: one self-contained
// HTML page of a finished run or of a saved map (src/viz/run_report.h) and its PNG plots beside it.
#include <filesystem>
#include <iostream>
#include <string>

#include "apps/commands.h"
#include "apps/map_run_folder.h"
#include "core/error.h"
#include "viz/run_report.h"

namespace df::app {

void register_report_command(CLI::App& root, Context& ctx) {
  struct Args {
    std::string run_dir, out, groundtruth;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand(
      "report", "Write one self-contained HTML report of a run folder (numbers, 3-D view, plots) and PNG plots beside it");
  cmd->add_option("RUN_DIR", args->run_dir, "folder written by `dfslam run --out`, or a map file (`--save-map`)")
      ->required();
  cmd->add_option("--out", args->out, "HTML file to write; plots go beside it as <stem>_*.png")->required();
  cmd->add_option("--groundtruth", args->groundtruth,
                  "TUM ground-truth trajectory (default: groundtruth.txt of summary.json's source folder, if found)");
  cmd->add_flag("--force", args->force, "replace existing files");
  cmd->callback([args, &ctx] {
    ReportOptions options;
    options.groundtruth = args->groundtruth;
    options.viz = ctx.config.viz;
    const BuiltReport report = build_report_of_run_or_map(args->run_dir, ctx.config.slam.output, options);
    if (!report.three_missing.empty())
      std::cerr << "dfslam report: warning: the 3-D view is unavailable: " << report.three_missing << "\n";
    if (!report.groundtruth)
      std::cerr << "dfslam report: no ground truth (give --groundtruth GT.txt); trajectory plotted alone\n";
    for (const auto& path : write_report(report, args->out, args->force)) std::cout << path.string() << "\n";
  });
}

}  // namespace df::app
