#include "apps/bench/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "apps/bench/metrics.h"

namespace df::bench {
namespace {
using nlohmann::json;

const json* find_run(const json& r, const std::string& seq, const std::string& cfg) {
  for (const json& run : r.at("runs"))
    if (run.at("sequence") == seq && run.at("configuration") == cfg) return &run;
  return nullptr;
}

double spread_of(const json& run, const std::string& metric) {
  return run.contains("spread") && run["spread"].contains(metric) ? run["spread"][metric].get<double>() : 0.0;
}

std::string line(const MetricChange& c) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %-24s %-16s %-18s %10.4g -> %10.4g  (%+.4g, noise ±%.3g)", c.sequence.c_str(),
                c.configuration.c_str(), c.metric.c_str(), c.old_value, c.new_value, c.new_value - c.old_value, c.noise);
  return buf;
}

}  // namespace

int Comparison::better() const {
  return static_cast<int>(std::count_if(changes.begin(), changes.end(), [](auto& c) { return c.verdict == Verdict::kBetter; }));
}
int Comparison::worse() const {
  return static_cast<int>(std::count_if(changes.begin(), changes.end(), [](auto& c) { return c.verdict == Verdict::kWorse; }));
}

Comparison compare_results(const json& old_r, const json& new_r, const CompareOptions& o) {
  Comparison out;
  for (const json& nr : new_r.at("runs")) {
    const std::string seq = nr.at("sequence"), cfg = nr.at("configuration");
    const json* orun = find_run(old_r, seq, cfg);
    const std::string label = seq + " × " + cfg;
    if (!orun) {
      out.notes.push_back(label + ": only in NEW");
      continue;
    }
    const std::string os = orun->value("status", ""), ns = nr.value("status", "");
    if (os != "ok" || ns != "ok") {
      if (os != ns) out.notes.push_back(label + ": " + (os.empty() ? "?" : os) + " -> " + (ns.empty() ? "?" : ns));
      continue;
    }
    for (const std::string& m : o.metrics) {
      if (!orun->at("value").contains(m) || !nr.at("value").contains(m)) continue;
      MetricChange c{seq, cfg, m, orun->at("value")[m].get<double>(), nr.at("value")[m].get<double>()};
      c.noise = std::max({spread_of(*orun, m), spread_of(nr, m), o.relative_floor * std::abs(c.old_value)});
      const double d = c.new_value - c.old_value;
      if (std::abs(d) > c.noise) c.verdict = (d < 0) == lower_is_better(m) ? Verdict::kBetter : Verdict::kWorse;
      out.changes.push_back(c);
    }
  }
  for (const json& orun : old_r.at("runs"))
    if (!find_run(new_r, orun.at("sequence"), orun.at("configuration")))
      out.notes.push_back(orun.at("sequence").get<std::string>() + " × " + orun.at("configuration").get<std::string>() +
                          ": only in OLD");
  return out;
}

std::string format_comparison(const Comparison& c) {
  std::string s;
  const int same = static_cast<int>(c.changes.size()) - c.better() - c.worse();
  s += "worse beyond noise: " + std::to_string(c.worse()) + "\n";
  for (const auto& m : c.changes)
    if (m.verdict == Verdict::kWorse) s += line(m) + "\n";
  s += "better beyond noise: " + std::to_string(c.better()) + "\n";
  for (const auto& m : c.changes)
    if (m.verdict == Verdict::kBetter) s += line(m) + "\n";
  s += "within noise: " + std::to_string(same) + "\n";
  for (const auto& n : c.notes) s += "note: " + n + "\n";
  return s;
}

}  // namespace df::bench
