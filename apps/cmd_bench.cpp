// `dfslam bench SUITE.yaml --out DIR [--force] [--repeat N] [--data-root DIR]`: the evaluation
// suite (apps/bench/): every sequence × configuration through `dfslam run --eval`, then the
// paper's tables in DIR/results.md and the numbers in DIR/results.json (docs/bench.md). Exits
// with status 1 when a run failed or one of the suite's regression bounds is violated.
// `dfslam bench compare OLD/results.json NEW/results.json`: what got better or worse beyond noise.
#include <cstdio>
#include <memory>

#include "apps/bench/bench_runner.h"
#include "apps/bench/bounds.h"
#include "apps/bench/compare.h"
#include "apps/bench/suite.h"
#include "apps/commands.h"
#include "apps/run_job.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/config_file.h"

namespace df::app {
namespace {

struct BenchArgs {
  std::string suite, out, data_root;
  int repeat = 1;
  bool force = false, quiet = false;
};

struct CompareArgs {
  std::string old_file, new_file;
  double floor = bench::CompareOptions{}.relative_floor;
  bool timing = false;
};

/// The configuration of one suite entry: the loaded configuration with the entry's overrides.
Config configured(const Config& base, const bench::Suite& suite, const bench::SuiteConfiguration& c) {
  Config config = base;
  if (!c.options_yaml.empty()) {
    try {
      load_options_yaml(c.options_yaml, "options", config);
    } catch (const InputError& e) {
      // The overrides were re-emitted from the suite file, so their own line numbers mean nothing
      // to the user: report the suite file and the line of the configuration's `options:`.
      const std::string prefix = e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " +
                                 (e.field().empty() ? "" : e.field() + ": ");
      const std::string what = e.what();
      const std::string message = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
      throw InputError(suite.file, c.options_line, "configuration '" + c.name + "' options: " + e.field(), message);
    }
  }
  if (c.connections) config.slam.mapping.connections = *c.connections;
  return config;
}

void run_bench_command(Context& ctx, const BenchArgs& a) {
  const bench::Suite suite = bench::read_suite_file(a.suite, a.data_root);
  // Every configuration's overrides are checked before the first run, not an hour into the suite.
  for (const auto& c : suite.configurations) (void)configured(ctx.config, suite, c);
  bench::BenchOptions o;
  o.out = a.out;
  o.force = a.force;
  o.repeat = a.repeat;
  o.quiet = a.quiet;
  o.synth = ctx.config.synth;
  o.io = ctx.config.io;
  o.eval = ctx.config.eval;
  const nlohmann::json results = bench::run_bench(suite, o, [&](const bench::RunRequest& r) {
    Context run_ctx{configured(ctx.config, suite, r.configuration)};
    RunArgs ra;
    ra.source = r.source;
    ra.out = r.out;
    ra.kind = r.sequence.kind;
    ra.factors = r.configuration.factors;
    ra.realtime = r.configuration.realtime;
    ra.eval = true;
    ra.quiet = true;
    ra.first = r.sequence.first;
    ra.max_frames = r.sequence.max_frames;
    return run_slam(run_ctx, ra).summary;
  });
  int ok = 0, failed = 0, absent = 0;
  for (const auto& r : results["runs"]) {
    const std::string s = r["status"];
    (s == "ok" ? ok : s == "failed" ? failed : absent)++;
  }
  std::printf("wrote %s/results.md and results.json: %d runs ok, %d failed, %d not present (data absent)\n",
              a.out.c_str(), ok, failed, absent);
  const int violated = bench::violated_bounds(results["bounds"]);
  if (!results["bounds"].empty())
    std::printf("regression bounds: %zu checks, %d violated\n", results["bounds"].size(), violated);
  for (const auto& c : results["bounds"])
    if (c["pass"] == false) std::printf("%s\n", bench::violation_line(c, a.suite).c_str());
  // A failed run or a violated bound is a failure of the system, not of the command: status 1.
  if (failed > 0 || violated > 0) {
    std::string what;
    if (failed > 0) what = std::to_string(failed) + " run(s) failed";
    if (violated > 0) what += (what.empty() ? "" : ", ") + std::to_string(violated) + " regression bound(s) violated";
    throw InputError(a.suite, what + "; see " + a.out + "/results.md");
  }
}

void run_compare_command(const CompareArgs& a) {
  auto load = [](const std::string& path) {
    try {
      return nlohmann::json::parse(read_file(path));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path, std::string("not a results.json: ") + e.what());
    }
  };
  const nlohmann::json old_r = load(a.old_file), new_r = load(a.new_file);
  for (const auto* r : {&old_r, &new_r})
    if (!r->contains("runs")) throw InputError(r == &old_r ? a.old_file : a.new_file, "not a dfslam bench results.json (no runs)");
  bench::CompareOptions o;
  o.relative_floor = a.floor;
  if (a.timing)
    for (const char* m : {"fps", "track_ms_median", "network_ms_median", "mapping_ms_median"}) o.metrics.push_back(m);
  std::fputs(bench::format_comparison(bench::compare_results(old_r, new_r, o)).c_str(), stdout);
}

}  // namespace

void register_bench_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("bench", "The evaluation suite: the paper's tables from a suite file (docs/bench.md)");
  cmd->require_subcommand(0, 1);
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("SUITE", a->suite, "suite file (bench/suites/*.yaml)");
  cmd->add_option("--out", a->out, "output folder (must not exist unless --force)");
  cmd->add_option("--repeat", a->repeat, "runs of every pair; their spread is the noise band of `bench compare`")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--data-root", a->data_root, "folder the suite's datasets are under (replaces its data_root)");
  cmd->add_flag("--force", a->force, "replace an earlier bench output (its generated sequences are reused)");
  cmd->add_flag("--quiet", a->quiet, "no progress lines");
  cmd->callback([&ctx, a, cmd] {
    if (!cmd->get_subcommands().empty()) return;  // compare ran instead
    if (a->suite.empty()) throw UsageError("bench: a SUITE file is required (or: bench compare OLD NEW)");
    if (a->out.empty()) throw UsageError("bench: --out DIR is required");
    run_bench_command(ctx, *a);
  });
  auto c = std::make_shared<CompareArgs>();
  auto* cmp = cmd->add_subcommand("compare", "What got better or worse beyond noise between two results.json");
  cmp->add_option("OLD", c->old_file, "the earlier results.json")->required();
  cmp->add_option("NEW", c->new_file, "the later results.json")->required();
  cmp->add_option("--relative-floor", c->floor, "smallest noise band as a share of the old value")->capture_default_str();
  cmp->add_flag("--timing", c->timing, "compare frames/s and stage medians too (they follow the machine's load)");
  cmp->callback([c] { run_compare_command(*c); });
}

}  // namespace df::app
