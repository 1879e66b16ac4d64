#include "apps/bench/bounds.h"

#include <cstdio>

namespace df::bench {
namespace {
using nlohmann::json;

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

json check_bounds(const std::vector<SuiteBound>& bounds, const json& results) {
  json out = json::array();
  for (const SuiteBound& b : bounds)
    for (const json& run : results.at("runs")) {
      const std::string seq = run.at("sequence"), cfg = run.at("configuration");
      if ((!b.sequence.empty() && b.sequence != seq) || (!b.configuration.empty() && b.configuration != cfg)) continue;
      json c = {{"metric", b.metric}, {"kind", b.is_max ? "max" : "min"}, {"limit", b.limit}, {"sequence", seq},
                {"configuration", cfg}, {"line", b.line}, {"value", nullptr}};
      const std::string status = run.value("status", "");
      const json& value = run.contains("value") ? run["value"] : json::object();
      if (status == "not present") {
        c["status"] = "not present", c["pass"] = nullptr;
      } else if (status != "ok") {
        c["status"] = "failed run", c["pass"] = false;
      } else if (!value.contains(b.metric) || !value[b.metric].is_number()) {
        c["status"] = "no value", c["pass"] = false;
      } else {
        const double v = value[b.metric].get<double>();
        c["status"] = "checked", c["value"] = v;
        c["pass"] = b.is_max ? v <= b.limit : v >= b.limit;  // false for NaN too
      }
      out.push_back(c);
    }
  return out;
}

int violated_bounds(const json& checks) {
  int n = 0;
  for (const json& c : checks) n += c.at("pass") == false;
  return n;
}

std::string violation_line(const json& c, const std::string& suite_file) {
  std::string s = "bound violated (" + suite_file + ":" + std::to_string(c.value("line", 0)) + "): " +
                  c.at("sequence").get<std::string>() + " × " + c.at("configuration").get<std::string>() + ": " +
                  c.at("metric").get<std::string>();
  const std::string status = c.value("status", "");
  const std::string limit = c.at("kind").get<std::string>() + " " + number(c.at("limit").get<double>());
  if (status == "checked") return s + " = " + number(c.at("value").get<double>()) + ", " + limit;
  return s + ": " + (status == "failed run" ? "the run failed" : "the run has no value") + ", " + limit;
}

}  // namespace df::bench
