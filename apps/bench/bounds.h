#pragma once
// Regression bounds (a suite's `bounds:`, suite.h), checked after the runs: each bound against the
// median of every run it matches. A run whose data is not present is skipped and listed as such; a
// run that failed, or that has no value of the metric, violates its bounds: a broken system must
// not pass by producing no numbers. `dfslam bench` exits with status 1 when a bound is violated.
//
// results.json "bounds", one entry per bound × matching run, in the suite's order of bounds:
//   [{metric, kind: max|min, limit, sequence, configuration, line (in the suite file),
//     status: checked|not present|failed run|no value, value (the median; null without one),
//     pass (true or false; null when not present)}]
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/bench/suite.h"

namespace df::bench {

/// The "bounds" array of results.json for `results` (its "runs", results_tables.h).
nlohmann::json check_bounds(const std::vector<SuiteBound>& bounds, const nlohmann::json& results);

/// How many entries of a "bounds" array have pass == false.
int violated_bounds(const nlohmann::json& checks);

/// One console line for a violated entry, e.g.
/// "bound violated (quick.yaml:31): office_loop × all: ate_rmse_m = 0.0712, max 0.05".
std::string violation_line(const nlohmann::json& check, const std::string& suite_file);

}  // namespace df::bench
