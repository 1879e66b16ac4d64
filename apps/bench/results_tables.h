#pragma once
// DIR/results.md from DIR/results.json: the paper's Tables I–III with our numbers beside the
// published ones, the timing table, the sequences that were not present and links to the plots.
// It reads only results.json, so tables can be rewritten from old results (and tested on fixed ones).
//
// results.json (format "dfslam-bench-results 1"):
//   suite, suite_file, created, repeat, machine {cpu, threads}, tables {depth, trajectory},
//   sequences [{name, source: synth|dataset, path, paper, hz, present}],
//   configurations [{name, factors, connections, realtime, options}],
//   runs [{sequence, configuration, status: ok|failed|not present, detail, outputs [dir],
//          repeats [metrics], value {metric: median}, spread {metric: max-min}}],
//   bounds [regression bound checks, apps/bench/bounds.h; absent until the runs are done]
// (metrics: apps/bench/metrics.h).
#include <nlohmann/json.hpp>
#include <string>

namespace df::bench {

std::string ablation_table(const nlohmann::json& results);    ///< Table I
std::string depth_table(const nlohmann::json& results);       ///< Table II
std::string trajectory_table(const nlohmann::json& results);  ///< Table III
std::string timing_table(const nlohmann::json& results);
/// "Regression bounds": every check of results["bounds"] ("" when there are none).
std::string bounds_table(const nlohmann::json& results);
/// The whole results.md.
std::string results_markdown(const nlohmann::json& results);

}  // namespace df::bench
