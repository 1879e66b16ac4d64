#pragma once
// Runs a suite: prepares DIR (DIR/sequences for generated sequences, DIR/runs/SEQ/CONFIG/rK for
// each run's `dfslam run` outputs), runs every sequence × configuration `repeat` times one after
// the other, and writes DIR/results.json, DIR/results.md and DIR/plots/ after every run, so an
// interrupted suite leaves the results so far. The suite's regression bounds are checked once
// the runs are done (results.json "bounds", bounds.h).
//
// DIR must not exist, or (with force) must be an earlier bench output (it holds .dfslam-bench):
// then everything but DIR/sequences is removed, and generated sequences whose spec and generator
// options are unchanged are reused rather than rendered again.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/bench/suite.h"
#include "eval/eval_options.h"
#include "io/io_options.h"
#include "synth/synth_options.h"

namespace df::bench {

struct RunRequest {
  const SuiteSequence& sequence;
  const SuiteConfiguration& configuration;
  std::string source;  ///< the sequence's folder
  std::string out;     ///< the run's output folder (absent; its parent exists)
};
/// Runs `dfslam run --eval` for one request and returns its summary.json; throws on failure.
using RunFn = std::function<nlohmann::json(const RunRequest&)>;

struct BenchOptions {
  std::string out;
  bool force = false;
  int repeat = 1;
  bool quiet = false;
  synth::SynthOptions synth;  ///< generator options for generated sequences
  IoOptions io;               ///< for reading ground truth for the plots
  EvalOptions eval;           ///< plot size; the alignment is Sim(3) as in `dfslam run --eval`
};

/// Returns results.json (results_tables.h describes it).
nlohmann::json run_bench(const Suite& suite, const BenchOptions& options, const RunFn& run);

/// "model name" of /proc/cpuinfo ("unknown" where there is none).
std::string cpu_model();

}  // namespace df::bench
