#include "apps/bench/results_tables.h"

#include <cstdio>
#include <optional>

#include "apps/bench/published.h"

namespace df::bench {
namespace {
using nlohmann::json;

std::string fmt(double v, const char* f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

const json* find_run(const json& r, const std::string& seq, const std::string& cfg) {
  for (const json& run : r.at("runs"))
    if (run.at("sequence") == seq && run.at("configuration") == cfg) return &run;
  return nullptr;
}

/// A cell: the run's median value (× scale), "±" half the repeats' spread when there were repeats,
/// or why there is no value.
std::string cell(const json* run, const std::string& metric, const char* f, double scale = 1) {
  if (!run) return "—";
  const std::string status = run->value("status", "");
  if (status == "not present") return "not present";
  if (status != "ok") return "failed";
  const json& v = run->at("value");
  if (!v.contains(metric)) return "—";
  std::string s = fmt(v[metric].get<double>() * scale, f);
  const json& sp = run->at("spread");
  if (run->at("repeats").size() > 1 && sp.contains(metric)) s += " ±" + fmt(0.5 * sp[metric].get<double>() * scale, f);
  return s;
}

std::string paper_label(const json& seq) {
  const std::string p = seq.value("paper", "");
  return p.empty() ? "" : " (" + p + ")";
}

}  // namespace

std::string ablation_table(const json& r) {
  std::string t =
      "## Table I: factor ablation (full system)\n\n"
      "ATE: RMSE after Sim(3) alignment [m]; absrel and pc110 over the keyframes' depth scaled by the ATE scale. "
      "Published: the paper's Table I (ScanNet), where the sequence is one of its scenes.\n\n"
      "| Sequence | Configuration | Factors | ATE RMSE [m] ↓ | absrel ↓ | pc110 [%] ↑ | published ATE | published absrel | published pc110 |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& seq : r.at("sequences"))
    for (const json& cfg : r.at("configurations")) {
      const json* run = find_run(r, seq.at("name"), cfg.at("name"));
      const std::string factors = cfg.value("factors", "");
      const auto pub = find_published_ablation(seq.value("paper", ""), factors);
      t += "| " + seq.at("name").get<std::string>() + paper_label(seq) + " | " + cfg.at("name").get<std::string>() + " | " +
           (factors.empty() ? "default" : factors) + " | " + cell(run, "ate_rmse_m", "%.3f") + " | " +
           cell(run, "depth_absrel", "%.3f") + " | " + cell(run, "depth_pc110", "%.2f", 100) + " | " +
           (pub ? fmt(pub->ate_m, "%.3f") : "—") + " | " + (pub ? fmt(pub->absrel, "%.3f") : "—") + " | " +
           (pub ? fmt(pub->pc110_percent, "%.2f") : "—") + " |\n";
    }
  return t;
}

std::string depth_table(const json& r) {
  const std::string cfg = r.at("tables").at("depth");
  std::string t = "## Table II: keyframe depth within 10 % of the truth (pc110 [%], configuration `" + cfg +
                  "`)\n\nOurs: every keyframe's depth scaled by the trajectory's Sim(3) scale (the paper's protocol). "
                  "Published: the paper's Table II.\n\n"
                  "| Sequence | Ours ↑ | DeepFactors (published) | CNN-SLAM (published) |\n|---|---|---|---|\n";
  for (const json& seq : r.at("sequences")) {
    const auto pub = find_published_depth(seq.value("paper", ""));
    t += "| " + seq.at("name").get<std::string>() + paper_label(seq) + " | " +
         cell(find_run(r, seq.at("name"), cfg), "depth_pc110", "%.2f", 100) + " | " +
         (pub ? fmt(pub->deepfactors, "%.2f") : "—") + " | " + (pub ? fmt(pub->cnn_slam, "%.2f") : "—") + " |\n";
  }
  return t;
}

std::string trajectory_table(const json& r) {
  const std::string cfg = r.at("tables").at("trajectory");
  std::string t = "## Table III: absolute trajectory error (ATE RMSE [m], configuration `" + cfg +
                  "`)\n\nOurs: after Sim(3) alignment. Published: the paper's Table III (DeepTAM and CodeSLAM are not "
                  "real time).\n\n"
                  "| Sequence | Ours ↓ | DeepFactors | CNN-SLAM | DeepTAM | CodeSLAM |\n|---|---|---|---|---|---|\n";
  for (const json& seq : r.at("sequences")) {
    const auto pub = find_published_trajectory(seq.value("paper", ""));
    auto p = [&](double v) { return pub ? fmt(v, "%.3f") : std::string("—"); };
    t += "| " + seq.at("name").get<std::string>() + paper_label(seq) + " | " +
         cell(find_run(r, seq.at("name"), cfg), "ate_rmse_m", "%.3f") + " | " + p(pub ? pub->deepfactors : 0) + " | " +
         p(pub ? pub->cnn_slam : 0) + " | " + p(pub ? pub->deeptam : 0) + " | " + p(pub ? pub->codeslam : 0) + " |\n";
  }
  return t;
}

std::string timing_table(const json& r) {
  const json& m = r.at("machine");
  std::string t = "## Timing\n\nCPU: " + m.value("cpu", std::string("unknown")) + ", " +
                  std::to_string(m.value("threads", 0)) +
                  " hardware threads. Per-stage median / p95 [ms]; real-time factor = frames/s ÷ the source's "
                  "frame rate (≥ 1: keeps up).\n\n"
                  "| Sequence | Configuration | Mode | frames/s | real-time factor | rectify | track | network | "
                  "mapping | features |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const json& seq : r.at("sequences"))
    for (const json& cfg : r.at("configurations")) {
      const json* run = find_run(r, seq.at("name"), cfg.at("name"));
      if (!run || run->value("status", "") != "ok") continue;
      const json& v = run->at("value");
      std::string row = "| " + seq.at("name").get<std::string>() + " | " + cfg.at("name").get<std::string>() + " | " +
                        (cfg.value("realtime", false) ? "realtime" : "offline") + " | " + cell(run, "fps", "%.1f") + " | " +
                        (v.contains("fps") ? fmt(v["fps"].get<double>() / seq.value("hz", 30.0), "%.2f") : "—");
      for (const char* stage : {"rectify", "track", "network", "mapping", "features"}) {
        const std::string k = stage;
        row += " | " + (v.contains(k + "_ms_median") ? fmt(v[k + "_ms_median"].get<double>(), "%.1f") + " / " +
                                                           fmt(v.value(k + "_ms_p95", 0.0), "%.1f")
                                                     : std::string("—"));
      }
      t += row + " |\n";
    }
  return t;
}

std::string bounds_table(const json& r) {
  if (!r.contains("bounds") || r["bounds"].empty()) return "";
  int pass = 0, violated = 0, skipped = 0;
  std::string rows;
  for (const json& c : r["bounds"]) {
    const std::string status = c.value("status", "");
    std::string result = "not present";
    if (c.at("pass") == true) result = "pass", ++pass;
    if (c.at("pass") == false) {
      result = status == "checked"      ? "**violated**"
               : status == "failed run" ? "**violated** (run failed)"
                                        : "**violated** (no value)";
      ++violated;
    }
    if (c.at("pass").is_null()) ++skipped;
    const std::string value = c.at("value").is_number() ? fmt(c["value"].get<double>(), "%.4g") : "—";
    rows += "| " + c.at("sequence").get<std::string>() + " | " + c.at("configuration").get<std::string>() + " | " +
            c.at("metric").get<std::string>() + " | " + (c.at("kind") == "max" ? "≤ " : "≥ ") +
            fmt(c.at("limit").get<double>(), "%.4g") + " | " + value + " | " + result + " |\n";
  }
  return "## Regression bounds\n\nThe suite's `bounds:` against each run's median, in results.json's units (pc110 as a "
         "fraction): " + std::to_string(pass) + " pass, " + std::to_string(violated) + " violated, " +
         std::to_string(skipped) + " not checked (data not present).\n\n"
         "| Sequence | Configuration | Metric | Bound | Value | Result |\n|---|---|---|---|---|---|\n" + rows;
}

std::string results_markdown(const json& r) {
  std::string md = "# Benchmark `" + r.value("suite", std::string("?")) + "`\n\nSuite file `" +
                   r.value("suite_file", std::string("?")) + "`, " + std::to_string(r.value("repeat", 1)) +
                   " repeat(s) per run (values: median; ± half the spread of the repeats), made " +
                   r.value("created", std::string("?")) + ".\n\n";
  std::string missing, failed;
  for (const json& seq : r.at("sequences"))
    if (!seq.value("present", true))
      missing += "- " + seq.at("name").get<std::string>() + ": not present (looked for `" + seq.value("path", "") + "`)\n";
  for (const json& run : r.at("runs"))
    if (run.value("status", "") == "failed")
      failed += "- " + run.at("sequence").get<std::string>() + " × " + run.at("configuration").get<std::string>() +
                ": " + run.value("detail", "") + "\n";
  if (!missing.empty()) md += "## Not present\n\n" + missing + "\nSee docs/bench.md for where the datasets come from.\n\n";
  if (!failed.empty()) md += "## Failed runs\n\n" + failed + "\n";
  if (const std::string b = bounds_table(r); !b.empty()) md += b + "\n";
  md += ablation_table(r) + "\n" + depth_table(r) + "\n" + trajectory_table(r) + "\n" + timing_table(r) + "\n";
  md += "## Plots\n\n![ATE per sequence](plots/ate.png)\n\n";
  for (const json& seq : r.at("sequences"))
    if (seq.value("present", true)) {
      const std::string n = seq.at("name");
      const json* run = find_run(r, n, r.at("tables").at("trajectory"));
      if (run && run->value("status", "") == "ok") md += "![" + n + "](plots/trajectory_" + n + ".png)\n";
    }
  return md;
}

}  // namespace df::bench
