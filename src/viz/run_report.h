#pragma once
// The report of one run: its page (report_page.h) and its plots, built in memory (for the viewer)
// or written next to each other (`dfslam report`).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "viz/three_sources.h"
#include "viz/viz_options.h"

namespace df {

struct RunFolder;

struct ReportOptions {
  std::filesystem::path groundtruth;  ///< empty: the source folder's groundtruth.txt when found
  std::filesystem::path three_dir = default_three_dir();
  VizOptions viz;
};

struct ReportPlot {
  std::string name;     ///< file name suffix, e.g. "trajectory.png"
  std::string caption;
  std::string png;
};


struct BuiltReport {
  std::string html;
  nlohmann::json data;                       ///< report_data.h
  std::vector<ReportPlot> plots;
  std::optional<std::filesystem::path> groundtruth;  ///< the file used, if any
  std::string three_missing;                 ///< empty when the 3-D view is included
};

/// Reads the run folder and ground truth and renders everything. InputError naming the file for a
/// bad run folder, a missing or malformed ground-truth file, or one that does not pair up.
BuiltReport build_report(const std::filesystem::path& run_dir, const ReportOptions& options);
/// The same for a run already read (or built from a saved map, apps/map_run_folder.h), with the
/// page's title.
BuiltReport build_report(const RunFolder& run, const std::string& title, const ReportOptions& options);

/// Writes `html_path` and, beside it, <stem>_<plot name> for each plot; with `force` existing
/// files are replaced, otherwise InputError naming the first one that exists (nothing is written).
/// Returns the paths written, the page first.
std::vector<std::filesystem::path> write_report(const BuiltReport& report, const std::filesystem::path& html_path,
                                                bool force);

}  // namespace df
