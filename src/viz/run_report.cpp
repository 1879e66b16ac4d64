#include "viz/run_report.h"

#include "core/error.h"
#include "eval/ate.h"
#include "eval/rpe.h"
#include "io/atomic_file.h"
#include "io/trajectory_file.h"
#include "viz/groundtruth_source.h"
#include "viz/keyframe_sheet.h"
#include "viz/report_data.h"
#include "viz/report_page.h"
#include "viz/report_plots.h"
#include "viz/run_folder.h"

namespace df {

BuiltReport build_report(const std::filesystem::path& run_dir, const ReportOptions& options) {
  return build_report(read_run_folder(run_dir),
                      "dfslam run " + std::filesystem::absolute(run_dir).lexically_normal().filename().string(), options);
}

BuiltReport build_report(const RunFolder& run, const std::string& title, const ReportOptions& options) {
  BuiltReport report;
  report.groundtruth = find_groundtruth(run, options.groundtruth);

  std::optional<AteResult> ate;
  Trajectory gt;
  if (report.groundtruth) {
    std::vector<std::string> warnings;
    gt = read_tum_trajectory(*report.groundtruth, &warnings);
    EvalOptions eval;
    eval.alignment = "sim3";  // monocular: the estimate's scale is arbitrary
    try {
      ate = evaluate_ate(gt, run.trajectory, eval);
    } catch (const InputError& e) {
      throw InputError(report.groundtruth->string(), "cannot be aligned with the trajectory of " + title + ": " + e.what());
    }
  }

  report.data = report_data(run, ate, options.viz);
  report.plots.push_back({"trajectory.png", "Trajectory, top and side views",
                          render_trajectory_views_png(run.trajectory, ate ? &*ate : nullptr, options.viz)});
  if (ate) {
    report.plots.push_back({"ate.png", "ATE over time", render_ate_over_time_png(*ate, options.viz)});
    // Relative pose error at the Sim(3) scale, as summary.json's rpe_* (slam/run_evaluation.cpp).
    EvalOptions eval;
    eval.estimate_scale = ate->scale;
    try {
      const RpeResult rpe = evaluate_rpe(gt, run.trajectory, eval);
      report.plots.push_back({"rpe.png", "RPE over time", render_rpe_over_time_png(rpe, options.viz)});
    } catch (const InputError&) {
      // too few pairs a second apart (a very short run): no RPE plot
    }
  }
  report.plots.push_back({"timings.png", "Per-stage timings",
                          render_stage_timings_png(run.summary.value("timing_ms", nlohmann::json::object()), options.viz)});
  const std::string sheet = render_keyframe_sheet_png(run.keyframe_images, options.viz);
  if (!sheet.empty()) report.plots.push_back({"keyframes.png", "Keyframes: colour, depth and depth sigma", sheet});

  const ThreeSources three = read_three_sources(options.three_dir);
  report.three_missing = three.missing;
  std::vector<PagePlot> page_plots;
  for (const ReportPlot& plot : report.plots) page_plots.push_back({plot.caption, plot.png});
  report.html = render_report_page(title, report.data, three, page_plots);
  return report;
}

std::vector<std::filesystem::path> write_report(const BuiltReport& report, const std::filesystem::path& html_path,
                                                bool force) {
  std::vector<std::pair<std::filesystem::path, const std::string*>> files{{html_path, &report.html}};
  for (const ReportPlot& plot : report.plots) {
    std::filesystem::path png = html_path;
    png.replace_filename(html_path.stem().string() + "_" + plot.name);
    files.push_back({png, &plot.png});
  }
  if (!force)
    for (const auto& [path, bytes] : files)
      if (std::filesystem::exists(path)) throw InputError(path.string(), "exists (use --force to replace it)");
  std::vector<std::filesystem::path> written;
  for (const auto& [path, bytes] : files) {
    write_file_atomic(path, *bytes, force ? Overwrite::kYes : Overwrite::kNo);
    written.push_back(path);
  }
  return written;
}

}  // namespace df
