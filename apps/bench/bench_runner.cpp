#include "apps/bench/bench_runner.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include "apps/bench/bar_plot.h"
#include "apps/bench/bounds.h"
#include "apps/bench/metrics.h"
#include "apps/bench/results_tables.h"
#include "core/error.h"
#include "eval/ate.h"
#include "eval/trajectory_plot.h"
#include "io/atomic_file.h"
#include "io/config_file.h"
#include "io/open_sequence.h"
#include "io/trajectory_file.h"
#include "synth/generator.h"

namespace df::bench {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kMarker = ".dfslam-bench";

void prepare_output(const BenchOptions& o) {
  if (o.out.empty()) throw UsageError("bench: --out DIR is required");
  const fs::path dir(o.out);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!o.force) throw UsageError("bench --out: " + o.out + " exists (use --force to replace its results)");
    if (!fs::exists(dir / kMarker, ec))
      throw UsageError("bench --out: " + o.out + " exists and is not a dfslam bench output; not replacing it even with --force");
    // Keep the generated sequences: they are reused when their spec is unchanged.
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().filename() != "sequences" && entry.path().filename() != kMarker) fs::remove_all(entry.path());
  } else {
    fs::create_directories(dir);
  }
  write_file_atomic(dir / kMarker, "made by dfslam bench\n", Overwrite::kYes);
  fs::create_directories(dir / "sequences");
  fs::create_directories(dir / "runs");
  fs::create_directories(dir / "plots");
}

std::string spec_text(const synth::SequenceSpec& spec, const synth::SynthOptions& options) {
  synth::SequenceSpec s = spec;
  synth::SynthOptions so = options;
  synth::SequenceDescription d{s, so};
  return dump_options_yaml(d);
}

/// The generated sequence's folder, rendered unless an identical one is there already.
std::string prepare_generated(const SuiteSequence& q, const BenchOptions& o) {
  const fs::path folder = fs::path(o.out) / "sequences" / q.name;
  const fs::path spec_file = fs::path(o.out) / "sequences" / (q.name + ".spec.yaml");
  const std::string want = spec_text(q.spec, o.synth);
  std::error_code ec;
  if (fs::exists(folder / "groundtruth.txt", ec) && fs::exists(spec_file, ec) && read_file(spec_file) == want) {
    if (!o.quiet) spdlog::info("bench: reusing {} (same spec)", folder.string());
    return folder.string();
  }
  if (!o.quiet) spdlog::info("bench: generating {} ({} / {}, {} frames {})", q.name, q.spec.scene, q.spec.motion, q.spec.frames, q.spec.size);
  fs::remove(spec_file, ec);  // the spec is written only once the sequence is complete
  synth::generate_sequence(q.spec, o.synth, folder.string(), true);
  write_file_atomic(spec_file, want, Overwrite::kYes);
  return folder.string();
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

/// The ground truth of every frame that has it.
Trajectory ground_truth_of(const std::string& source, const std::string& kind, const IoOptions& io) {
  std::optional<DatasetKind> k;
  if (!kind.empty()) k = dataset_kind_from_string(kind);
  const auto seq = open_sequence(source, io, k, std::nullopt);
  Trajectory gt;
  for (std::size_t i = 0; i < seq->size(); ++i)
    if (seq->info(i).T_wc) gt.push_back({seq->info(i).timestamp, *seq->info(i).T_wc});
  return gt;
}

void write_plots(const Suite& suite, const json& results, const std::vector<std::string>& sources, const BenchOptions& o) {
  std::vector<Bar> bars;
  EvalOptions eo = o.eval;
  eo.alignment = "sim3";  // as `dfslam run --eval`: a monocular trajectory has no metric scale
  for (std::size_t i = 0; i < suite.sequences.size(); ++i) {
    const SuiteSequence& q = suite.sequences[i];
    double ate = std::nan("");
    for (const json& run : results["runs"]) {
      if (run["sequence"] != q.name || run["configuration"] != suite.trajectory_configuration || run["status"] != "ok")
        continue;
      if (run["value"].contains("ate_rmse_m")) ate = run["value"]["ate_rmse_m"].get<double>();
      const fs::path png = fs::path(o.out) / "plots" / ("trajectory_" + q.name + ".png");
      if (fs::exists(png)) continue;
      try {
        const Trajectory est = read_tum_trajectory(fs::path(run["outputs"][0].get<std::string>()) / "trajectory.txt");
        const AteResult r = evaluate_ate(ground_truth_of(sources[i], q.kind, o.io), est, eo);
        write_trajectory_plot(png, r, q.name + " (" + suite.trajectory_configuration + ")", eo, Overwrite::kYes);
      } catch (const std::exception& e) {
        spdlog::warn("bench: no trajectory plot for {}: {}", q.name, e.what());
      }
    }
    bars.push_back({q.name, ate});
  }
  write_file_atomic(fs::path(o.out) / "plots" / "ate.png",
                    render_bar_plot_png(bars, "ATE RMSE per sequence (" + suite.trajectory_configuration + ")",
                                        "ATE RMSE after Sim(3) alignment [m]"),
                    Overwrite::kYes);
}

void write_results(const json& results, const BenchOptions& o) {
  write_file_atomic(fs::path(o.out) / "results.json", results.dump(2) + "\n", Overwrite::kYes);
  write_file_atomic(fs::path(o.out) / "results.md", results_markdown(results), Overwrite::kYes);
}

}  // namespace

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

json run_bench(const Suite& suite, const BenchOptions& o, const RunFn& run) {
  if (o.repeat < 1) throw UsageError("bench --repeat: must be >= 1");
  prepare_output(o);
  json results;
  results["format"] = "dfslam-bench-results 1";
  results["suite"] = suite.name;
  results["suite_file"] = suite.file;
  results["created"] = now_utc();
  results["repeat"] = o.repeat;
  results["machine"] = {{"cpu", cpu_model()}, {"threads", static_cast<int>(std::thread::hardware_concurrency())}};
  results["tables"] = {{"depth", suite.depth_configuration}, {"trajectory", suite.trajectory_configuration}};
  results["configurations"] = json::array();
  for (const SuiteConfiguration& c : suite.configurations) {
    json j = {{"name", c.name}, {"factors", c.factors}, {"realtime", c.realtime}, {"options", c.options_yaml}};
    if (c.connections) j["connections"] = *c.connections;
    results["configurations"].push_back(j);
  }
  // Sequences first: generating them is not part of any run's time.
  std::vector<std::string> sources;
  results["sequences"] = json::array();
  for (const SuiteSequence& q : suite.sequences) {
    json j = {{"name", q.name}, {"source", q.generated ? "synth" : "dataset"}, {"paper", q.paper}, {"hz", q.hz}};
    std::string source, failure;
    if (q.generated) {
      try {
        source = prepare_generated(q, o);
      } catch (const UsageError&) {
        throw;
      } catch (const std::exception& e) {
        // A scene and motion with no valid camera path must not cost the rest of the suite.
        spdlog::warn("bench: cannot generate {}: {}", q.name, e.what());
        failure = std::string("generation failed: ") + e.what();
        source = (fs::path(o.out) / "sequences" / q.name).string();
      }
      j["spec"] = {{"scene", q.spec.scene}, {"motion", q.spec.motion}, {"frames", q.spec.frames},
                   {"seed", q.spec.seed}, {"size", q.spec.size}};
    } else {
      source = q.path;
    }
    std::error_code ec;
    j["path"] = source;
    j["present"] = fs::exists(source, ec) || !failure.empty();
    if (!failure.empty()) j["failure"] = failure;
    sources.push_back(source);
    results["sequences"].push_back(j);
  }
  // One entry per pair; repeats fill it.
  results["runs"] = json::array();
  for (std::size_t i = 0; i < suite.sequences.size(); ++i)
    for (const SuiteConfiguration& c : suite.configurations) {
      json r = {{"sequence", suite.sequences[i].name}, {"configuration", c.name}, {"status", "ok"}, {"detail", ""},
                {"outputs", json::array()}, {"repeats", json::array()}, {"value", json::object()}, {"spread", json::object()}};
      if (!results["sequences"][i]["present"].get<bool>()) r["status"] = "not present", r["detail"] = sources[i];
      if (results["sequences"][i].contains("failure")) r["status"] = "failed", r["detail"] = results["sequences"][i]["failure"];
      results["runs"].push_back(r);
    }
  int todo = 0;
  for (const json& r : results["runs"]) todo += r["status"] == "ok" ? o.repeat : 0;
  int done = 0;
  const auto start = std::chrono::steady_clock::now();
  // Repeats are the outer loop, so that a change in the machine's load spreads over every pair.
  for (int rep = 1; rep <= o.repeat; ++rep) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < suite.sequences.size(); ++i)
      for (const SuiteConfiguration& c : suite.configurations) {
        json& r = results["runs"][k++];
        if (r["status"] != "ok") continue;
        const fs::path out = fs::path(o.out) / "runs" / suite.sequences[i].name / c.name / ("r" + std::to_string(rep));
        fs::create_directories(out.parent_path());
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!o.quiet)
          std::fprintf(stderr, "bench [%d/%d] %s × %s (repeat %d/%d), %.0f s so far\n", done + 1, todo,
                       suite.sequences[i].name.c_str(), c.name.c_str(), rep, o.repeat, elapsed);
        ++done;
        try {
          const json summary = run(RunRequest{suite.sequences[i], c, sources[i], out.string()});
          const Metrics m = metrics_from_summary(summary);
          r["repeats"].push_back(m);
          r["outputs"].push_back(out.string());
          std::vector<Metrics> all;
          for (const json& x : r["repeats"]) all.push_back(x.get<Metrics>());
          r["value"] = median_over_repeats(all);
          r["spread"] = spread_over_repeats(all);
        } catch (const UsageError&) {
          throw;  // a mistake in the suite or the command line: every run would fail the same way
        } catch (const std::exception& e) {
          // One sequence the system cannot handle must not cost the rest of the suite.
          spdlog::warn("bench: {} × {} failed: {}", suite.sequences[i].name, c.name, e.what());
          r["status"] = "failed";
          r["detail"] = e.what();
        }
        write_results(results, o);
      }
  }
  results["bounds"] = check_bounds(suite.bounds, results);
  write_plots(suite, results, sources, o);
  write_results(results, o);
  return results;
}

}  // namespace df::bench
